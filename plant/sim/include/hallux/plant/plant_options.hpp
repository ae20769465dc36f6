#pragma once
// Physical and numerical settings of the simulated world.  Defaults are the
// values that held Atlas standing in our trials (see ../shared/NOTES-stack.md
// in the team repo and README.md); each is a command-line option of hallux-plant.

#include <string>

namespace hallux::plant {

struct ContactOptions {
  double stiffness = 1e8;              // Pa, plane-strain modulus (Hertz sphere on plane)
  double dissipation = 1.0;            // s/m, Hunt-Crossley
  double static_friction = 0.9;
  double dynamic_friction = 0.8;
  double viscous_friction = 0.0;
  double transition_velocity = 0.1;    // m/s, Stribeck regularisation; lower = stiffer, slower
  double contact_threshold = 5.0;      // N, vertical force above which a contact flag is set
};

struct PlantOptions {
  std::string model_path;              // URDF
  double gravity = 9.81;               // m/s^2
  // s, fixed-step semi-explicit Euler; 0 = automatic: 0.25 ms (standing holds
  // at 0.5 ms and 1 ms goes unstable, but a walking flat foot's touchdown
  // diverged at 0.5 ms).  With toes 0.5 ms needs implicit_toe: stepped explicitly at
  // 0.5 ms the 0.3 kg toe link chatters on the friction regularisation and the
  // toe damper (standing, the feet slipped 13-440 mm in 3-5 s, the test allows
  // 5 mm, for transition velocities 0.1-0.5 m/s, toe damping 0-0.5, contact
  // dissipation 0.3-1 or stiffness 3e7-1e8), so without it the automatic step
  // is 0.25 ms; hallux-bench-plant --model toe --explicit-toe
  // --integrator-step 5e-4 shows it.
  // Shortened if need be to divide the tick, so each tick ends on its boundary.
  double integrator_step = 0.0;
  // Step the toe joints' damper and toe-contact friction semi-implicitly
  // (linearly implicit Euler in the toe rates, Plant::implicit_toe_correction),
  // which lets the toe model run at 0.5 ms (~8x real time under a joint hold
  // instead of ~3x).  Off by default: under the whole-body controller the toe
  // model then slipped 10.5 mm in its 10 s standing test (limit 5 mm) and the
  // commanded and realised accelerations parted (RMS 2.9 rad/s^2), so the
  // controller's toe model and this step must be reconciled first.
  bool implicit_toe = false;
  double tick = 1e-3;                  // s, one control tick
  double toe_stiffness = 300.0;        // N m/rad; a guess until hallux-fit-toe fits it
  double toe_damping = 0.5;            // N m s/rad; a guess
  double limit_stiffness = 2000.0;     // N m/rad, joint-limit stop
  double limit_dissipation = 1.0;      // s/rad, joint-limit stop (Hunt-Crossley)
  bool joint_damping_from_urdf = true; // viscous damping of the URDF <dynamics> tags
  ContactOptions contact;
};

}  // namespace hallux::plant
