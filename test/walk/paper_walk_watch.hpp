#pragma once
// The paper's walk in one process with a controller setting and one tick
// observer: the set-up the stance tests share.
#include <string>
#include <utility>

#include "hallux/walk/walk_runner.hpp"

namespace hallux::test {

// True when the walk completed.  `toe_stiffness`: N m/rad, the plant's default unless given.
inline bool watch_paper_walk(const std::string& model, const controller::ControllerParameters& controller,
                             walk::TickObserver observer, double toe_stiffness = plant::PlantOptions{}.toe_stiffness) {
  walk::WalkOptions o;
  o.model = model;
  o.plant.toe_stiffness = toe_stiffness;
  o.record_ticks = false;
  o.controller = controller;
  o.observers.push_back(std::move(observer));
  return walk::run_walk(o).end == walk::WalkEnd::Completed;
}

}  // namespace hallux::test
