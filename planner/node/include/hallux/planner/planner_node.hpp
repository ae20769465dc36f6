#pragma once
// The planner's LCM node: answers every ROBOT_STATE with a WALKING_PLAN for
// the same tick.  The first state fixes the standing feet, the CoM height
// (omega) and the rest ICP; walking starts start_delay s later on the default
// footsteps or the latest FOOTSTEP_PLAN.  When a swing foot is seen back on the
// ground after having left it, the plan follows the measured foothold
// (replan_at_touchdown).  With step_adjust every state's ICP is checked
// against the reference and the next foothold moves when it has strayed
// (WalkingPlan::adjust_to_icp).  A state seen again (the plant re-sends one
// that was not answered in time) is answered with the plans already sent:
// the one the state names (robot_state_t.plan_tick, which the controller may
// have missed) and its own.  Only the run followed is answered (see
// RunFollower); bad input is reported on STATUS and ignored.

#include <deque>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <optional>

#include "hallux/footstep_plan_t.hpp"
#include "hallux/inbox.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/planner/gait_parameters.hpp"
#include "hallux/planner/walking_plan.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/run_follower.hpp"
#include "hallux/status_t.hpp"
#include "hallux/terrain/terrain.hpp"
#include "hallux/walking_plan_t.hpp"
#include "hallux/warning_limiter.hpp"

namespace hallux::planner {

struct PlannerNodeOptions {
  GaitParameters gait;
  terrain::Terrain terrain;  // the plant's: footholds on it, swings over it
  std::string state_channel = "ROBOT_STATE";
  std::string plan_channel = "WALKING_PLAN";
  std::string footstep_channel = "FOOTSTEP_PLAN";
  std::string status_channel = "STATUS";
  int64_t run_id = 0;  // the run to answer; 0: the first plant heard
  bool quiet = false;  // no stderr lines for warnings
};

class PlannerNode {
 public:
  PlannerNode(lcm::LCM& lcm, const model::RobotModel& model, const PlannerNodeOptions& options);
  PlannerNode(const PlannerNode&) = delete;
  PlannerNode& operator=(const PlannerNode&) = delete;

  long long plans_sent() const { return sent_; }
  long long plans_resent() const { return resent_; }
  int replans() const { return replans_; }
  int rejected() const { return rejected_; }
  // Steps moved by step adjustment, in order.
  const std::vector<StepAdjustment>& adjustments() const { return adjustments_; }
  long long messages_dropped() const { return inbox_.dropped(); }
  bool plant_ended() const { return run_.plant_ended(); }
  const RunFollower& run() const { return run_; }
  // Null until the first ROBOT_STATE.
  const WalkingPlan* plan() const { return plan_.get(); }

 private:
  void on_state(const robot_state_t& msg);
  void on_footsteps(const footstep_plan_t& msg);
  void publish_status(int8_t level, const std::string& code, const std::string& message);
  void reject(const std::string& code, const std::string& message);
  void start(const robot_state_t& msg);
  void watch_touchdown(const robot_state_t& msg, double t);
  void watch_icp(const robot_state_t& msg, double t);
  void report_terrain_notes();
  void resend(int64_t tick);
  const walking_plan_t* sent_plan(int64_t tick) const;

  lcm::LCM& lcm_;
  const model::RobotModel& model_;
  PlannerNodeOptions options_;
  std::unique_ptr<WalkingPlan> plan_;
  std::optional<footstep_plan_t> pending_;  // a plan that came before the first state
  std::deque<walking_plan_t> recent_;       // the last plans sent, oldest first
  int64_t last_tick_ = -1, last_utime_ = 0;
  double plan_start_ = 0.0;  // to notice a new walk (step indices restart)
  int touchdowns_ = 0;       // steps whose landing has been handled
  bool lifted_[2] = {false, false};
  long long sent_ = 0, resent_ = 0;
  int replans_ = 0, rejected_ = 0;
  std::vector<StepAdjustment> adjustments_;
  size_t notes_reported_ = 0;
  WarningLimiter warnings_;
  RunFollower run_;
  Inbox inbox_;  // last: its handlers use everything above
};

}  // namespace hallux::planner
