#include "hallux/controller/controller_cli.hpp"

#include <iostream>

#include "hallux/controller/parameter_table.hpp"

namespace hallux::controller {

void add_controller_options(CLI::App& app, ControllerCli& cli) {
  app.add_option("--controller-config", cli.config,
                 "controller parameters, 'key = value' lines with [section] headers (--controller-params lists "
                 "them)");
  app.add_option("--controller-param", cli.assignments,
                 "one controller parameter KEY=VALUE (e.g. walking.k_icp=2.6), after --controller-config; "
                 "repeatable");
  app.add_flag("--controller-params", cli.list, "print every controller parameter, its value and unit, and exit");
}

bool finish_controller_options(ControllerCli& cli) {
  ParameterTable table(cli.parameters);
  if (!cli.config.empty()) table.read_file(cli.config);
  for (const std::string& a : cli.assignments) table.set_assignment(a);
  if (cli.list) table.write(std::cout);
  return cli.list;
}

}  // namespace hallux::controller
