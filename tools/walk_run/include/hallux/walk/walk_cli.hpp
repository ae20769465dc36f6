#pragma once
// The command-line options of a walk, shared by hallux-walk and
// hallux-bench-walk: model, toe spring, gait (config file and key=value
// overrides, the keys of hallux-planner's --config files), duration, falls.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "hallux/controller/controller_cli.hpp"
#include "hallux/walk/walk_options.hpp"

namespace hallux::walk {

struct WalkCli {
  WalkOptions options;
  std::string config;               // gait config file
  std::vector<std::string> gait;    // KEY=VALUE
  std::vector<std::string> pushes;  // T:FX,FY,FZ:DURATION[:BODY]
  controller::ControllerCli controller;
};

void add_walk_options(CLI::App& app, WalkCli& cli);
// Applies config files, overrides and pushes to cli.options; throws
// std::exception naming the bad input.  True when --controller-params asked
// for the parameter list (printed): the program should exit 0.
bool finish_walk_options(WalkCli& cli);

}  // namespace hallux::walk
