#pragma once
// Physical and numerical settings of the simulated world.  Defaults are the
// values that held Atlas standing and walking in this simulator
// (docs/RESULTS.md); each is a command-line option of hallux-plant
// (plant_cli.hpp).

#include <string>

#include "hallux/terrain/terrain.hpp"

namespace hallux::plant {

// How the foot spheres' friction is modelled (see sphere_ground_contact.hpp).
enum class FrictionModel {
  Stiction,  // elastic stiction: a spring-damper to a ground anchor, capped at mu N
  Stribeck,  // Simbody's CompliantContactSubsystem: velocity-regularised, creeps under load
};

struct ContactOptions {
  FrictionModel friction = FrictionModel::Stiction;
  double stiffness = 1e8;    // Pa, plane-strain modulus (Hertz sphere on plane)
  double dissipation = 1.0;  // s/m, Hunt-Crossley
  double static_friction = 0.9;
  double dynamic_friction = 0.8;  // the plant uses at most static_friction
  double viscous_friction = 0.0;
  double transition_velocity = 0.1;  // m/s, Stribeck regularisation; lower = stiffer, slower
  // Stiction law, per sphere.  Guesses: 0.5 mm of elastic pre-slide at 250 N
  // tangential; the damper stays inside explicit Euler's limit for the 0.3 kg
  // toe link at 0.25 ms (d h / m_eff < 2 with m_eff ~ 0.8 kg at its spheres).
  double tangential_stiffness = 5e5;   // N/m
  double tangential_damping = 1000.0;  // N s/m
  double contact_threshold = 5.0;      // N, vertical force above which a contact flag is set
};

struct PlantOptions {
  std::string model_path;  // URDF
  double gravity = 9.81;   // m/s^2
  // s, fixed-step semi-explicit Euler; 0 = automatic: one tick with the
  // implicit stiffness, toe step and stiction friction; a third of a tick
  // with the springs explicit (they resolve the impacts there: at 0.5 ms
  // their peaks grew 1.7x and a toe touchdown diverged, docs/RESULTS.md);
  // else 0.25 ms.  Shortened if need be to divide the tick, so each tick
  // ends on its boundary.
  double integrator_step = 0.0;
  // Step the toe joints' velocity-dependent forces linearly implicitly
  // (Plant::implicit_damping_correction): the toe damper, the limit stop and
  // the toe-link contact's damping.  The 0.3 kg toe link's loaded contact
  // damping passes explicit Euler's limit (d h / I < 2) at toe-off loads:
  // stepped explicitly its force alternated 0 / 4-8 kN tick by tick.
  bool implicit_toe = true;
  // Step the feet's contact damping (Hunt-Crossley normal term, stiction
  // damper) linearly implicitly too, as one 6x6 spatial damping per foot
  // body (stiction contact only).  implicit_stiffness includes it; alone,
  // with the springs explicit, it keeps the feet from chattering at 0.5 ms
  // (~46 us a tick).
  bool implicit_contact = false;
  // Step the stiffness linearly implicitly too, so that one step a tick
  // holds: the feet's and toe links' contact (Hertz normal law and
  // Hunt-Crossley damping, stiction spring and damper, each link as one
  // 6x6 spatial stiffness and damping) and the toe springs and limit stops
  // (stiction contact only; it includes implicit_contact).  The default:
  // the paper's walk's numbers within 10 % of the explicit springs at a
  // third of a tick (the reference, implicit_stiffness = false) but the
  // raw force peak and the toe model's fore-aft peaks, where the reference
  // itself has not converged: those are within 10-15 % of 0.25 ms
  // (test PlantStep, docs/RESULTS.md).
  bool implicit_stiffness = true;
  double tick = 1e-3;  // s, one control tick
  // The toe springs, tau = -k q - b qd, published in ROBOT_STATE (the
  // controller plans with them).
  // The stiffness is people's MTP quasi-stiffness scaled to Atlas' 147.7 kg:
  // 0.15-0.37 N m/rad/kg (Kim et al. 2012, peak MTP moment 0.13 N m/kg at
  // pre-swing; Bojsen-Moller 1979, toe dorsiflexion at push-off), i.e.
  // 22-56 N m/rad; the top of that range (docs/RESULTS.md).
  double toe_stiffness = 56.0;          // N m/rad
  double toe_damping = 0.5;             // N m s/rad (a guess)
  double limit_stiffness = 2000.0;      // N m/rad, joint-limit stop
  double limit_dissipation = 1.0;       // s/rad, joint-limit stop (Hunt-Crossley)
  bool joint_damping_from_urdf = true;  // viscous damping of the URDF <dynamics> tags
  ContactOptions contact;
  // The ground the feet touch (flat: the plane z = 0); boxes need the
  // stiction contact (Simbody's Stribeck contact has only the half-space).
  terrain::Terrain terrain;
};

// The shortest integrator step taken: below it a tick costs more than a
// hundred substeps (1e-9 s made a run that never ends).
constexpr double kMinIntegratorStep = 1e-5;  // s

// Throws std::invalid_argument naming the first option out of its range
// (non-finite, negative, or zero where zero means nothing); the Plant
// constructor calls it.
void validate(const PlantOptions& options);

}  // namespace hallux::plant
