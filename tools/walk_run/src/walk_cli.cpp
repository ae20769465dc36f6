#include "hallux/walk/walk_cli.hpp"

#include <stdexcept>

#include "hallux/cli/number_checks.hpp"
#include "hallux/planner/config_file.hpp"
#include "hallux/plant/plant_cli.hpp"
#include "hallux/plant/push_spec.hpp"

namespace hallux::walk {

void add_walk_options(CLI::App& app, WalkCli& cli) {
  namespace checks = hallux::cli;
  WalkOptions& o = cli.options;
  app.add_option("--model", o.model, "flat, toe, or a URDF path")->capture_default_str();
  app.add_option("--config", cli.config, "gait parameters, 'key = value' lines as hallux-planner --config takes them");
  app.add_option("--gait", cli.gait,
                 "one gait parameter KEY=VALUE (keys of the config file, e.g. steps=3, "
                 "start_delay=2); after --config; may be repeated");
  app.add_option("--duration", o.duration, "simulated s; 0 = the plan's end + --settle-time")
      ->capture_default_str()
      ->check(checks::ZeroOrInRange(1e-3, 86400.0));
  app.add_option("--settle-time", o.settle_time, "s of standing after the plan's end")
      ->capture_default_str()
      ->check(checks::InRange(0.0, 3600.0));
  app.add_option("--fall-height", o.fall_height, "m, pelvis below it: fell")
      ->capture_default_str()
      ->check(checks::InRange(0.0, 1.5));
  app.add_option("--slide-limit", o.slide_limit, "m a foot in planned support may slide: else fell (0 = off)")
      ->capture_default_str()
      ->check(checks::NonNegative);
  app.add_option("--push", cli.pushes, "T:FX,FY,FZ:DURATION[:BODY] (s, N, s; default body the pelvis); repeatable");
  plant::add_plant_options(app, o.plant);
  controller::add_controller_options(app, cli.controller);
  app.add_option("--peer-timeout", o.peer_timeout, "wall s a node may stay silent")
      ->capture_default_str()
      ->check(checks::InRange(0.01, 3600.0));
}

bool finish_walk_options(WalkCli& cli) {
  cli.controller.parameters = cli.options.controller;
  const bool listed = controller::finish_controller_options(cli.controller);
  cli.options.controller = cli.controller.parameters;
  planner::GaitParameters& g = cli.options.gait;
  if (!cli.config.empty()) planner::read_config_file(cli.config, g);
  for (const std::string& kv : cli.gait) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--gait '" + kv + "': expected KEY=VALUE, e.g. steps=3");
    planner::set_parameter(g, kv.substr(0, eq), kv.substr(eq + 1));
  }
  g.validate();
  for (const std::string& p : cli.pushes) cli.options.pushes.push_back(plant::parse_push(p));
  return listed;
}

}  // namespace hallux::walk
