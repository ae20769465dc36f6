#pragma once
// Every gain and weight of the controller, in one place.  The defaults below
// are the only source; parameter_table.hpp names each one (units, meaning)
// for config files and the command line.  Values marked "guess" were tuned by
// hand on standing, pushes and the paper's walk in this simulator; "IHMC"
// values come from IHMC's Atlas walking controller, the paper's code base.
// The toe spring is not here: it belongs to the robot, and the controller
// takes it from ROBOT_STATE (robot_state_input.hpp).

#include <string>

#include "hallux/controller/foot_modes.hpp"
#include "hallux/controller/knee_state_machine.hpp"
#include "hallux/controller/whole_body_core.hpp"

namespace hallux::controller {

// A motion task's PD law and its weight in the QP.
struct TaskGains {
  double weight = 0.0;
  double kp = 0.0;  // 1/s^2
  double kd = 0.0;  // 1/s
};

// One named set of balance parameters: the controller uses `standing`
// without a walking plan and `walking` while it follows one.
struct BalanceSet {
  double k_icp = 2.0;          // 1: the ICP error decays at omega (1 + k_icp)
  double w_momentum_xy = 0.1;  // N^-2: weight of the horizontal linear momentum rows
  double w_momentum_z = 0.1;   // N^-2: weight of the vertical linear momentum row
  bool hold_height = true;     // PD to the reference CoM height; false: the knees set it, vertical velocity only damped
  double kp_height = 100.0;    // 1/s^2, with hold_height
  double kd_height = 20.0;     // 1/s
  // How far past its hinge a toe link's sole point in full support counts
  // for the CMP, as a share of its distance from the hinge (0: at the
  // hinge; standing on the tips bent the toes up and the feet slid).
  double toe_cmp_share = 0.0;
};

struct BalanceParameters {
  BalanceSet standing;  // guess, tuned on pushes
  // IHMC's parallel ICP gain (2.0 lost the ICP after touchdowns with stiff
  // toes); the paper leaves the height free, and a light damping of the
  // vertical velocity keeps a toe-off from asking 2.7 m g (guess).  The
  // horizontal rows outweigh the pelvis, chest and swing-foot tasks: at 0.1
  // the QP's own CMP sat 8-10 cm ahead of the desired one in late single
  // support, the ICP fell behind and the leading foot was loaded late; 3
  // and a vertical 0.03 are where the paper's walk, 0.8 m steps and the
  // 0.15 m drop all hold (docs/RESULTS.md; a sweep, not a derivation).
  // Walking lets the CMP onto the toe links, their sole points where they
  // are (1): at the hinge the toe model could not brake past 0.8 m/s (0.3
  // still fell), and at 0.6 a toe spring softer than 300 N m/rad could not
  // stop the 1.1 m/s walk (its last stance ends with the ICP past the hinge).
  BalanceSet walking{2.5, 3.0, 0.03, false, 0.0, 10.0, 1.0};
  // (N m)^-2: the angular momentum rows (guess).
  double w_angular_momentum = 0.01;
  double k_angular = 5.0;    // 1/s, angular momentum rate = -k L (guess)
  double cmp_margin = 0.01;  // m kept inside the support polygon
};

struct FootParameters {
  FootModeParameters modes;
  // Feet in contact: zero spatial acceleration; kp pulls a creeping foot
  // back, kd damps a foot rocking on its toe link (without it the toe model
  // rocked heel-up at ~14 Hz on the stiction contact and fell; guess).
  TaskGains contact{1e4, 100.0, 20.0};
  TaskGains swing{50.0, 400.0, 40.0};  // swing foot pose (guess)
  // The swing starts where the foot is (rolled onto its toes, not flat as
  // planned) and blends onto the plan over this fraction of the swing.
  double swing_blend_phase = 0.3;
  // Towards touchdown the swing foot is held to its plan harder, so the
  // pelvis's descent over the straight stance leg does not carry it into
  // the ground (guess).
  double landing_weight_scale = 30.0;
  double landing_phase = 0.7;
};

struct KneeParameters {
  KneeStateParameters states;  // the paper's states, fractions and angles
  double limit_margin = 0.05;  // rad above the knee's lower limit (the stop is not in the QP's model)
  double weight = 2.0;         // privileged row weight while walking (20 outweighed the momentum task)
  double kp_straight = 150.0, kd_straight = 20.0;  // Straighten, Straight (guess)
  double kp_bent = 100.0, kd_bent = 15.0;          // Collapse, Bent (guess)
  // rad/s: the privileged target moves towards its state's angle at most this
  // fast (IHMC ramps its straightening at 1 rad/s); a step to Bent's 1.5 rad
  // on a pivoting foot flung the heel up and the walk diverged (guess).
  double target_rate = 4.0;
  double coupling = -0.5;  // hip and ankle pitch follow this times the knee's acceleration (IHMC)
};

struct ToeOffParameters {
  bool enabled = true;  // roll onto the toe link / the sole's front edge when the plan hints it
  // ... once the desired CMP is within this of the pivot line (toe axis or
  // front edge) in the foot's x (guess; IHMC used 0.05 m for the CoP) ...
  double cmp_distance = 0.03;  // m
  // ... and the other foot carries at least this share of the weight
  // (rolling before the leading foot took load put 3 kN on one toe; guess).
  double min_other_load = 0.3;
  // rad: past this toe-off angle the knee stops bending further (IHMC caps
  // toe-off at 45 deg); also capped where k |theta| equals the whole weight
  // pressing at the toe link's sole centre.
  double max_angle = 0.6;
  // The toe link stays flat only while the foot's ground force N holds the
  // spring, N lever >= k |theta|; past this share of that bound the toe angle
  // is pulled back by a one-sided joint task (`limit`), which the QP meets by
  // pitching the foot.  A feasibility bound, not a toe trajectory (guess).
  double load_share = 0.7;
  // Light (10): at 100 the task, switching on, outweighed the momentum rows,
  // the trailing foot's force halved in one tick and chattered, and the CoM
  // sank through double support; without it the trailing toe left the
  // ground carrying 0.07 BW (guess).
  TaskGains limit{10.0, 400.0, 40.0};
  // The bound's weight fades out as an unloading toe link nears its tip
  // pivot (load.toe_tip_margin), from this share of the pivot's threshold on
  // (1: no fade).  Without it the task, at ~4e4 the QP's largest cost, went
  // in one tick as the pivot started, and the leading foot took 0.6 BW in
  // that tick (guess).
  double limit_fade = 0.6;
  // The bound's weight rises from 0 as the toe angle comes within this much
  // of the bound, the task damping the bending's rate on the way (0: the
  // task starts at the bound at full weight).  Starting at full weight the
  // task's -kd qd demand cut both feet's commanded force by 0.6 BW in one
  // tick, ~55 ms after each touchdown (guess; 0.005-0.04 all smooth it).
  double limit_onset = 0.02;  // rad
  // Below this toe stiffness the bound's weight falls in proportion to the
  // stiffness (0: the same weight at every stiffness).  A softer toe bends
  // faster under the same load, and at the full weight the bound's -kd qd
  // demand outweighed the momentum rows: at 56 N m/rad it took 0.8 BW off
  // the leading foot within 8 ms, and the plant's force reached 1.68 BW when
  // it came back.  Linear is a guess: with the square the trailing foot left
  // the ground at 100-150 N m/rad carrying 0.052-0.054 BW.
  double limit_reference_stiffness = 300.0;  // N m/rad
  // Toe model: the heel part's front row of sole points (just behind the toe
  // hinge, where a person's metatarsal heads are) may still push in toe-off,
  // as much as the plant measures on the heel part and less as the toe bends
  // to this angle (0: the toe link alone).  On the toe link alone the switch
  // to toe-off turned the trailing foot's push into a pull (152 to -33 N)
  // while the toe bent far enough to hold the load (guess; 0.1-0.3 alike).
  double front_row_release = 0.2;  // rad
};

// How the load passes between the feet.  The desired CMP splits the net
// contact force between the feet in contact (the share that puts their
// combined CoP at the CMP), each foot's force aimed from its CoP at the CoM,
// as objectives of the QP; in a transfer the foot about to swing is unloaded
// by a bound on its force that falls to zero, and a foot that has just landed
// is ramped in (IHMC and TSID hand the load over the same way).
struct LoadParameters {
  bool enabled = true;  // hand the load over between the feet in double support
  // Transfer phase where the unloading bound starts to fall.  A soft toe
  // needs the longer ramp: at 0.45 a 30 N m/rad toe, straightening as its
  // load fell, left the ground at phase 0.93 still carrying 0.2 BW (guess).
  double unload_start = 0.35;
  double unload_end = 0.95;  // ... and where it reaches zero: the foot leaves unloaded (guess)
  // When the ICP lags its reference, the unloading waits for the balance: it
  // is held at the desired CMP's progress from the trailing foot's CoP
  // towards the leading foot's (plus cmp_lead), so the trailing foot keeps
  // the load the CMP needs.  Blended in as the lag along the step grows from
  // lag_start to lag_full (the paper's gait lags 2-4 cm, 0.7 m steps 8-12).
  bool follow_cmp = true;
  double cmp_lead = 0.1;       // (guess)
  double lag_start = 0.05;     // m (guess)
  double lag_full = 0.08;      // m (guess)
  double ramp_in_time = 0.05;  // s over which a landed foot's force bound rises (guess)
  double max_force = 2.0;      // BW: a foot's force bound when not ramped (guess)
  double floor = 0.015;        // share of max_force an unloaded or landing foot may still carry (guess)
  double force_weight = 1e-3;  // N^-2, the per-foot force objective (guess)
  double cop_weight = 1e-2;    // (N m)^-2, the per-foot CoP objective (guess)
  // An unloading toe link pivots on its tip once its spring's torque passes
  // this share of what its force bound can hold at its lever (guess).
  bool toe_tip = true;
  double toe_tip_margin = 0.8;
  // A foot in single support keeps this share of the weight on its sole
  // points behind the pivot line (toe hinge or front edge), each point its
  // part as a least force, so it cannot pivot there unasked: without it the
  // QP met the toe model's first swing by pushing the CoP onto the toe link
  // with the heel's rear points unloaded, the spring gave, and the heel rose
  // and slapped down at 1.9 BW.  The least force fades out as the last
  // desired CMP comes within heel_release of the pivot line, where the
  // balance needs the front (guess; at 0.03 m the fast walk ran ahead and
  // fell).
  double heel_share = 0.1;
  double heel_release = 0.08;  // m
};

// Joint PD that holds the robot when the QP fails (the plant tests' gains).
struct FallbackGains {
  double kp_leg = 3000.0, kd_leg = 5.0;  // legs and back
  double kp_arm = 300.0, kd_arm = 0.5;   // arms and neck
};

struct ControllerParameters {
  double gravity = 9.81;  // m/s^2
  CoreParameters core;
  BalanceParameters balance;
  TaskGains pelvis{50.0, 150.0, 25.0};  // pelvis orientation (guess)
  TaskGains chest{20.0, 150.0, 25.0};   // chest orientation (guess)
  // Privileged posture (w = 5 let the flat feet creep 6.6 mm in 10 s; guess).
  TaskGains posture{2.0, 60.0, 15.0};
  std::string chest_link = "utorso";
  FootParameters feet;
  KneeParameters knee;
  ToeOffParameters toe_off;
  LoadParameters load;
  double w_vdot = 0.005;  // joint acceleration regularisation (IHMC)
  // A passive toe's acceleration is the dynamics', not to be regularised.
  double w_vdot_passive = 1e-8;
  double w_rho = 1e-5;   // contact force multipliers (IHMC)
  double rho_min = 0.0;  // N per basis vector of a contact that may push
  // An answer asking a joint for more than this many times its URDF effort
  // limit is dropped for the fallback hold: falling, the QP once asked 1900x
  // and the plant's state blew up (it clamps at 3x; walks peak at 1.3-2.6x).
  double max_effort_ratio = 10.0;
  FallbackGains fallback;
};

}  // namespace hallux::controller
