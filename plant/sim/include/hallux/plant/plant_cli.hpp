#pragma once
// The plant's numerical and foot-contact command-line options, the same in
// every program that builds a plant (hallux-plant, hallux-walk,
// hallux-walk-trace, hallux-bench-plant).

#include <CLI/CLI.hpp>

#include <map>
#include <string>

#include "hallux/cli/number_checks.hpp"
#include "hallux/plant/plant_options.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace hallux::plant {

inline void add_plant_options(CLI::App& app, PlantOptions& p) {
  namespace cli = hallux::cli;
  ContactOptions& c = p.contact;
  app.add_option("--toe-stiffness", p.toe_stiffness,
                 "toe spring, N m/rad (published in ROBOT_STATE: the controller plans with it)")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--toe-damping", p.toe_damping, "toe damper, N m s/rad (published in ROBOT_STATE)")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--integrator-step", p.integrator_step,
                 "plant step, s; 0 = automatic (one tick; a third of it with --explicit-stiffness; 0.25 ms with "
                 "--explicit-toe or stribeck); at most the 1 ms tick, at least 10 us")
      ->capture_default_str()
      ->check(cli::ZeroOrInRange(kMinIntegratorStep, 1e-3));
  app.add_flag("!--explicit-toe", p.implicit_toe,
               "step the toe joints' damper and toe-contact damping explicitly like the rest (the default steps "
               "them linearly implicitly: explicitly the 0.3 kg toe link chattered on its loaded contact)");
  app.add_flag("--implicit-contact", p.implicit_contact,
               "step the feet's contact damping (Hunt-Crossley, stiction damper) linearly implicitly too (~46 us a "
               "tick; lets the toe model stand at 0.5 ms, see PlantOptions::implicit_contact)");
  app.add_flag("--implicit-stiffness,!--explicit-stiffness", p.implicit_stiffness,
               "the default: the contact springs, toe springs and limit stops stepped linearly implicitly, one 1 ms "
               "step a tick; --explicit-stiffness: the reference step, those springs explicit at a third of the tick");
  static const std::map<std::string, FrictionModel> models{{"stiction", FrictionModel::Stiction},
                                                           {"stribeck", FrictionModel::Stribeck}};
  app.add_option("--friction-model", c.friction,
                 "stiction (elastic stiction, holds a loaded foot) or stribeck (Simbody's velocity-regularised "
                 "friction, creeps under load)")
      ->transform(CLI::CheckedTransformer(models, CLI::ignore_case));
  app.add_option("--friction", c.static_friction, "static friction coefficient")
      ->capture_default_str()
      ->check(cli::InRange(0.0, 10.0));
  app.add_option("--dynamic-friction", c.dynamic_friction,
                 "sliding friction coefficient (at most --friction: a larger value is lowered to it)")
      ->capture_default_str()
      ->check(cli::InRange(0.0, 10.0));
  app.add_option("--tangential-stiffness", c.tangential_stiffness, "stiction spring per sphere, N/m")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--tangential-damping", c.tangential_damping, "stiction damper per sphere, N s/m")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--transition-velocity", c.transition_velocity, "stribeck: regularisation, m/s")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--contact-dissipation", c.dissipation, "Hunt-Crossley dissipation, s/m")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option_function<std::string>(
      "--terrain",
      [&p](const std::string& spec) {
        try {
          p.terrain = terrain::parse_terrain(spec);
        } catch (const terrain::TerrainError& e) {
          throw CLI::ValidationError("--terrain", e.what());
        }
      },
      "the ground: flat (default), step:X:H (a block of height H m, negative: a drop, from x = X m on) or a "
      "file of boxes 'x0 x1 y0 y1 z_top' per line ('#' comments)");
}

}  // namespace hallux::plant
