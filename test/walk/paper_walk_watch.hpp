#pragma once
// The paper's walk in one process with a controller setting and one tick
// observer: the set-up the stance tests share.
#include <string>
#include <utility>

#include "hallux/walk/walk_runner.hpp"

namespace hallux::test {

// True when the walk completed.
inline bool watch_paper_walk(const std::string& model, const controller::ControllerParameters& controller,
                             walk::TickObserver observer) {
  walk::WalkOptions o;
  o.model = model;
  o.record_ticks = false;
  o.controller = controller;
  o.observers.push_back(std::move(observer));
  return walk::run_walk(o).end == walk::WalkEnd::Completed;
}

}  // namespace hallux::test
