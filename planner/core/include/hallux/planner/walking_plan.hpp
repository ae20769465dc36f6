#pragma once
// The walking plan: a timeline of double-support transfers and swings over a
// list of footsteps, the CMP way-points on every foothold, the ICP reference
// through them, and the swing-foot trajectories; sampled at any time.
//
// CMP path: at rest the CMP is at the ICP; the transfer before step k moves it
// linearly to the entry CMP of that step's stance foot, the swing from entry
// to exit CMP of the stance foot, the next transfer from there to the next
// stance foot's entry CMP, and the final transfer to the rest point between
// the feet.  The ICP reference while in step k comes from the backward
// solution of a *preview window*: the CMP segments of steps k .. k+P-1
// (P = preview_steps, the paper's four), ending with the ICP at the last
// way-point of the window (the final rest point once it is inside).  Windows
// k-1 and k differ by about e^{-omega * 2.85 s} times the move of the last
// way-point (some 5e-5 m for the paper's gait); rather than jump, the transfer
// of step k runs an IcpConnector from window k-1 onto window k.
//
// Leaving rest, and replanning, join the old state onto the new backward
// solution the same way over the rest of the current phase.  A replan rewrites
// the reference before its time too: sample() describes the plan from the
// last replan on.
//
// On a terrain that is not flat every foothold stands on the ground under its
// sole and each swing apex clears the ground on the way (terrain_fit.hpp).
// With step adjustment (step_adjustment.hpp) adjust_to_icp() moves the next
// foothold when the measured ICP has left the reference, and a foot already
// swinging is re-aimed smoothly from where its trajectory is.

#include <optional>
#include <string>
#include <vector>

#include "hallux/planner/cmp_waypoints.hpp"
#include "hallux/planner/footsteps.hpp"
#include "hallux/planner/icp_segments.hpp"
#include "hallux/planner/step_adjustment.hpp"
#include "hallux/planner/swing_trajectory.hpp"
#include "hallux/terrain/terrain.hpp"

namespace hallux::planner {

// What a WalkingPlan needs besides the footsteps.
struct PlannerSetup {
  double omega = 3.0;                 // 1/s, sqrt(g / z)
  double com_height = 1.0;            // m, the z in omega
  FootCmpOffsets cmp[2];              // per side, sole frame
  int preview_steps = 4;              // 0 = all steps
  double final_transfer_time = 1.0;   // s
  double min_initial_transfer = 0.8;  // s, shortest transfer when leaving rest
  double min_connector_time = 0.1;    // s, shortest join after a replan
  // Toe-off hints for the trailing foot in transfer (the toe model rolls onto
  // its toe link, the flat foot onto the front edge of its sole).
  bool toe_off_hints = true;
  terrain::Terrain terrain;       // flat: footholds as given
  double swing_clearance = 0.05;  // m at mid-swing over the terrain
  StepAdjustOptions adjust;
  SwingLanding landing;  // every swing's end
};

// Builds the setup for a model and parameters (omega from com_height).
PlannerSetup make_setup(const model::RobotModel& model, const GaitParameters& params, double com_height,
                        const terrain::Terrain& terrain = {});

// A step moved by adjust_to_icp().
struct StepAdjustment {
  double t = 0.0;
  int step = 0;
  Eigen::Vector2d icp_error = Eigen::Vector2d::Zero();  // measured - reference, m
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();      // this time, m
  Eigen::Vector2d total = Eigen::Vector2d::Zero();      // of the step so far, m
};

enum class PhaseType { Transfer, Swing, FinalTransfer };

struct Phase {
  PhaseType type = PhaseType::Transfer;
  double t0 = 0.0, t1 = 0.0;
  int step = 0;  // the step it belongs to; steps().size() for the final transfer
  Eigen::Vector2d r0 = Eigen::Vector2d::Zero(), r1 = Eigen::Vector2d::Zero();  // CMP way-points at its ends
};

// walking_plan_t.support
enum Support : int { kDoubleSupport = 0, kLeftSupport = 1, kRightSupport = 2, kStanding = 3 };

struct PlanSample {
  double t = 0.0;
  IcpSample icp;
  int support = kStanding;
  int swing_side = -1;        // -1 when no foot swings
  double swing_phase = -1.0;  // 0..1, -1 when no foot swings
  // In a transfer, its progress 0..1 (-1 otherwise) and the foot it unloads:
  // the one to swing next (-1 in the final transfer, which ends standing).
  double transfer_phase = -1.0;
  int unloading_side = -1;
  SwingSample swing;  // zero when no foot swings
  bool toe_off[2] = {false, false};
  int step = -1;                 // current step index (-1 before the walk)
  const Phase* phase = nullptr;  // null while standing
  Foothold feet[2];              // where each foot stands (a swing foot: where it lifted off)
  // m, the terrain's height under the feet (their mean; during a swing the
  // stance foot's and the target's); 0 on flat terrain.
  double ground_height = 0.0;
};

class WalkingPlan {
 public:
  // Standing on `initial` (left, right) with the ICP at xi_rest.
  WalkingPlan(const PlannerSetup& setup, const std::vector<Foothold>& initial, const Eigen::Vector2d& xi_rest);

  // Walks `steps` from t_start (standing until then).
  void start(double t_start, std::vector<Footstep> steps);
  PlanSample sample(double t) const;

  // Step `step` landed at `measured` (seen at t_now): moves it and every later
  // foothold with the same ground motion and joins the ICP reference at t_now.
  void touchdown(int step, const Foothold& measured, double t_now);
  // A new footstep list at t_now: steps already swinging or done are kept;
  // `replace` drops the queued ones, else the new ones are appended.  After the
  // walk has ended it starts a new walk at t_now.
  void set_steps(double t_now, std::vector<Footstep> steps, bool replace);
  // The measured ICP at t_now: if it is further than the threshold from the
  // reference, moves the next foothold (and the rest of the plan with it)
  // and restarts the reference from the measured ICP.  Nothing when step
  // adjustment is off, outside the steps, or when the error is small.
  std::optional<StepAdjustment> adjust_to_icp(double t_now, const Eigen::Vector2d& xi_measured);
  // Where the terrain made the plan differ from the footsteps asked for, or
  // could not be met (a sole across an edge, an apex at its limit); each once.
  const std::vector<std::string>& terrain_notes() const { return notes_; }

  const std::vector<Footstep>& steps() const { return steps_; }
  const std::vector<Phase>& phases() const { return phases_; }
  const PlannerSetup& setup() const { return setup_; }
  Eigen::Vector2d rest_point() const { return rest_; }
  double start_time() const { return t_start_; }
  double end_time() const { return phases_.empty() ? t_start_ : phases_.back().t1; }
  // Both footholds before step k (k = steps().size(): the final ones).
  const std::vector<Foothold>& feet_before(int k) const { return feet_before_[k]; }
  // World CMP way-points of a foothold.
  Eigen::Vector2d entry_cmp(const Foothold& f) const { return f.to_world(setup_.cmp[f.side].entry); }
  Eigen::Vector2d exit_cmp(const Foothold& f) const { return f.to_world(setup_.cmp[f.side].exit); }

 private:
  int phase_index(double t) const;  // -1 before, phases_.size() after
  void rebuild();
  void connect(double t_from, const IcpSample& from);
  // Footholds onto the terrain; swing apexes of steps from `first_swing` on
  // raised to clear it.
  void fit_terrain(int first_swing);
  void note(const std::string& text);
  SwingSample swing_sample(int step, const Foothold& from, double t) const;
  double ground_offset(const Foothold& f) const;  // the terrain's height under f's sole

  PlannerSetup setup_;
  Foothold initial_[2];
  Eigen::Vector2d xi_start_, rest_;
  double t_start_ = 0.0;
  std::vector<Footstep> steps_;
  std::vector<Phase> phases_;
  std::vector<std::vector<Foothold>> feet_before_;
  std::vector<IcpBackward> windows_;  // per step, and one for the final transfer
  std::vector<IcpConnector> seams_;   // per step: window k-1 onto window k in transfer k
  IcpConnector connector_;            // the join after leaving rest or a replan
  // Terrain: each foot's sole-frame height above the ground it started on.
  double sole_offset_[2] = {0.0, 0.0};
  int fit_swing_from_ = 0;  // steps before it keep their apex (already swinging)
  std::vector<std::string> notes_;
  // Step adjustment: the total shift of each step, and the re-aimings of a
  // swing under way (from time t, the target moved by delta).
  struct Retarget {
    double t = 0.0;
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
  };
  std::vector<Eigen::Vector2d> shifted_;
  std::vector<std::vector<Retarget>> retargets_;
};

}  // namespace hallux::planner
