#pragma once
// The controller's options on a command line, the same in every program that
// runs it (hallux-controller, hallux-walk, hallux-walk-trace, the benchmarks):
//   --controller-config FILE     parameters from a file (parameter_table.hpp)
//   --controller-param KEY=VALUE one parameter, after the file; repeatable
//   --controller-params          print every parameter with its value and exit

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "hallux/controller/controller_parameters.hpp"

namespace hallux::controller {

struct ControllerCli {
  ControllerParameters parameters;
  std::string config;
  std::vector<std::string> assignments;  // KEY=VALUE
  bool list = false;
};

void add_controller_options(CLI::App& app, ControllerCli& cli);
// Applies the file and the assignments to cli.parameters; throws
// ParameterError naming the bad input.  True when --controller-params asked
// for the list (printed on stdout): the program should exit 0.
bool finish_controller_options(ControllerCli& cli);

}  // namespace hallux::controller
