#include "hallux/plant/plant_node.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "hallux/make_status.hpp"
#include "hallux/plant/push_spec.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/run_id.hpp"
#include "hallux/status_t.hpp"
#include "hallux/terrain/terrain_message.hpp"

namespace hallux::plant {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

}  // namespace

const char* to_string(RunEnd end) {
  switch (end) {
    case RunEnd::Finished: return "finished";
    case RunEnd::Error: return "error";
    case RunEnd::PeerSilent: return "peer silent";
    case RunEnd::Fell: return "fell";
    case RunEnd::Stopped: return "stopped";
  }
  return "?";
}

namespace {

void validate(const PlantNodeOptions& o) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(o.duration) && o.duration >= 0.0, "duration must be finite and >= 0 s (0: until stopped)");
  require(std::isfinite(o.resend_after) && o.resend_after >= 0.001 && o.resend_after <= 60.0,
          "resend_after must be 0.001..60 s");
  require(std::isfinite(o.peer_timeout) && o.peer_timeout > 0.0 && o.peer_timeout <= 3600.0,
          "peer_timeout must be > 0 and at most 3600 s");
  require(std::isfinite(o.fall_height) && o.fall_height >= 0.0 && o.fall_height < 2.0, "fall_height must be 0..2 m");
  require(std::isfinite(o.slide_limit), "slide_limit must be finite (<= 0: off)");
  require(std::isfinite(o.airborne_limit) && o.airborne_limit > 0.0, "airborne_limit must be finite and > 0 s");
  require(o.state_every >= 1, "state_every must be >= 1");
}

}  // namespace

PlantNode::PlantNode(lcm::LCM& lcm, Plant& plant, const RobotPose& initial, const PlantNodeOptions& options)
    : lcm_(lcm),
      plant_(plant),
      initial_(initial),
      options_(options),
      checker_(plant.model(), options.torque_limits),
      run_id_(options.run_id != 0 ? options.run_id : new_run_id()),
      slide_(plant.model(), options.slide_limit),
      inbox_(lcm, [this](const std::string& text) { publish_status(status_t::WARN, "bad_message", text); }) {
  validate(options_);
  for (const ScheduledPush& p : options_.pushes) {
    const int link = p.body.empty() ? 0 : plant_.model().find_link(p.body);
    if (link < 0) throw std::invalid_argument("push on unknown body '" + p.body + "': use a URDF link name");
    if (!(std::isfinite(p.time) && p.time >= 0.0))
      throw std::invalid_argument("push at t=" + std::to_string(p.time) + " s: the time must be finite and >= 0");
    const std::string problem = check_push(p.force, p.point, p.duration);
    if (!problem.empty()) throw std::invalid_argument("push at t=" + std::to_string(p.time) + " s: " + problem);
    push_links_.push_back(link);
  }
  inbox_.subscribe<joint_command_t>(
      options_.command_channel, [this](const joint_command_t& m) { on_command(m); },
      [this](int64_t id) { return own_run(id, options_.command_channel); });
  inbox_.subscribe<sim_control_t>(
      options_.control_channel, [this](const sim_control_t& m) { on_control(m); },
      [this](int64_t id) { return id == 0 || own_run(id, options_.control_channel); });
  inbox_.subscribe<walking_plan_t>(
      options_.plan_channel, [this](const walking_plan_t& m) { on_plan(m); },
      [this](int64_t id) { return own_run(id, options_.plan_channel); });
  // Its own states come back over udpm: only another plant's are news.
  inbox_.watch(options_.state_channel, [this](int64_t id) { return own_run(id, options_.state_channel); });
  plant_.reset(initial_);
}

// True for this run's messages; another run's are counted, and reported at
// most once a second per channel.
bool PlantNode::own_run(int64_t run_id, const std::string& channel) {
  if (run_id == run_id_) return true;
  ++other_run_messages_;
  const bool plant = channel == options_.state_channel;
  const std::string text = warnings_.note(
      "other_run " + channel,
      (plant ? "another plant (run " + std::to_string(run_id) + ") publishes " + channel + " on this bus"
             : channel + " of another run (" + std::to_string(run_id) + ") ignored") +
          ": this plant is run " + std::to_string(run_id_) +
          ". Two runs share the LCM bus; give each its own --lcm-url (tools/hallux gives each run a private "
          "network namespace unless --host-bus)");
  if (!text.empty()) publish_status(status_t::WARN, "other_run", text);
  return false;
}

void PlantNode::on_plan(const walking_plan_t& msg) {
  if (msg.tick < plan_tick_) return;  // an old one (re-sent state answered late)
  plan_tick_ = msg.tick;
  plan_support_ = msg.support;
}

bool PlantNode::inputs_ready() const {
  return have_command_ && (!options_.wait_for_plan || plan_tick_ >= plant_.tick());
}

void PlantNode::apply_scheduled_pushes() {
  for (size_t i = 0; i < options_.pushes.size(); ++i) {
    const ScheduledPush& p = options_.pushes[i];
    if (std::llround(p.time / plant_.options().tick) == plant_.tick())
      plant_.push(push_links_[i], p.force, p.point, p.duration);
  }
}

void PlantNode::publish_status(int8_t level, const std::string& code, const std::string& text) {
  const std::string message = WarningLimiter::printable(text);  // it may quote a malformed message
  const status_t s = make_status(run_id_, plant_.tick(), static_cast<int64_t>(plant_.time() * 1e6 + 0.5),
                                 "hallux-plant", level, code, message, 0.0, static_cast<int32_t>(deadline_misses_));
  lcm_.publish(options_.status_channel, &s);
  if (level >= status_t::ERROR) last_error_ = message;
  if (level >= status_t::WARN) std::fprintf(stderr, "hallux-plant: %s\n", message.c_str());
}

void PlantNode::on_command(const joint_command_t& cmd) {
  // Lockstep takes only the command for the current tick: older ones are
  // stale duplicates, newer ones cannot exist yet.
  if (!options_.realtime && cmd.tick != plant_.tick()) return;
  const std::string error = checker_.check(cmd);
  if (!error.empty()) {
    ++rejected_;
    // One line per distinct problem is enough to find it; the count says how often.
    if (error != last_error_ || rejected_ % 1000 == 1)
      publish_status(status_t::ERROR, "bad_command",
                     error + " (command rejected, tick " + std::to_string(cmd.tick) + ")");
    return;
  }
  command_ = cmd;
  have_command_ = true;
}

void PlantNode::on_control(const sim_control_t& m) {
  const sim_control_t* msg = &m;
  switch (msg->command) {
    case sim_control_t::RESET:
      plant_.reset(initial_);
      have_command_ = false;
      plan_tick_ = -1;  // tick 0 again: wait for its plan
      last_contact_time_ = 0.0;
      slide_.reset();
      break;
    case sim_control_t::PAUSE: paused_ = true; break;
    case sim_control_t::RESUME: paused_ = false; break;
    case sim_control_t::STOP: stop_from_bus_ = true; break;
    case sim_control_t::PUSH: {
      const int link = plant_.model().find_link(msg->body);
      if (link < 0) {
        publish_status(status_t::ERROR, "bad_push",
                       "SIM_CONTROL push names unknown body '" + msg->body + "': use a URDF link name");
        return;
      }
      const Eigen::Vector3d force(msg->force[0], msg->force[1], msg->force[2]);
      const Eigen::Vector3d point(msg->point[0], msg->point[1], msg->point[2]);
      const std::string problem = check_push(force, point, msg->duration);
      if (!problem.empty()) {
        publish_status(status_t::ERROR, "bad_push",
                       "SIM_CONTROL push on '" + msg->body + "': " + problem + " (ignored)");
        return;
      }
      plant_.push(link, force, point, msg->duration);
      break;
    }
    default:
      publish_status(status_t::WARN, "bad_control",
                     "SIM_CONTROL command " + std::to_string(msg->command) + " is unknown; ignored");
  }
}

void PlantNode::publish_state() {
  const auto t0 = Clock::now();
  robot_state_t msg;
  plant_.fill_state(msg);
  msg.run_id = run_id_;
  // Lockstep with a planner stepped tick k-1 after plan k-1 arrived: that is
  // the plan this state's answer must use.
  msg.plan_tick = !options_.realtime && options_.wait_for_plan ? plant_.tick() - 1 : -1;
  if (msg.foot_contact[0] || msg.foot_contact[1] || msg.toe_contact[0] || msg.toe_contact[1])
    last_contact_time_ = plant_.time();
  const auto t1 = Clock::now();
  timing_.state_seconds += std::chrono::duration<double>(t1 - t0).count();
  lcm_.publish(options_.state_channel, &msg);
  timing_.publish_seconds += seconds_since(t1);
}

bool PlantNode::step_with_command() {
  const auto t0 = Clock::now();
  apply_scheduled_pushes();
  const RobotPose pose = plant_.pose();
  const Eigen::VectorXd tau = checker_.torques(command_, pose.q, plant_.joint_velocities(), &torque_counts_);
  try {
    plant_.step(tau);
  } catch (const std::exception& e) {
    publish_status(status_t::FATAL, "integrator",
                   std::string("integration failed at t=") + std::to_string(plant_.time()) + " s: " + e.what() +
                       " (lower --integrator-step or the command's gains)");
    return false;
  }
  // The support of the plan for the tick just stepped (lockstep with a planner: exactly plan k).
  slide_message_ = slide_.update(plant_, plan_support_);
  timing_.step_seconds += seconds_since(t0);
  return true;
}

double PlantNode::pelvis_height() const {
  const Eigen::Vector3d p = plant_.link_pose(0).translation();
  return p.z() - plant_.options().terrain.height(p.x(), p.y());
}

RunEnd PlantNode::check_end() const {
  if (stop_requested_ || stop_from_bus_) return RunEnd::Stopped;
  if (pelvis_height() < options_.fall_height || !slide_message_.empty() || airborne()) return RunEnd::Fell;
  if (options_.duration > 0 && plant_.time() >= options_.duration - 1e-9) return RunEnd::Finished;
  return RunEnd::Error;  // "not ended"
}

RunEnd PlantNode::run() {
  const auto wall_start = Clock::now();
  // The ground goes out before the first state, so the log carries it.
  if (!plant_.options().terrain.flat()) {
    const terrain_t msg = terrain::to_message(plant_.options().terrain, run_id_, 0);
    lcm_.publish(options_.terrain_channel, &msg);
  }
  const RunEnd end = options_.realtime ? run_realtime() : run_lockstep();
  const double wall = seconds_since(wall_start);
  char line[320];
  if (end == RunEnd::Fell) {
    const double z = pelvis_height();
    if (z < options_.fall_height)
      std::snprintf(line, sizeof line, "fell at t=%.3f s (pelvis z %.3f m, below %.2f m%s)", plant_.time(), z,
                    options_.fall_height, plant_.options().terrain.flat() ? "" : " above the ground under it");
    else if (airborne())
      std::snprintf(line, sizeof line, "fell at t=%.3f s: no foot on the ground for %.2f s (thrown; pelvis z %.3f m)",
                    plant_.time(), options_.airborne_limit, z);
    else
      std::snprintf(line, sizeof line, "fell at t=%.3f s: %s", plant_.time(), slide_message_.c_str());
    end_message_ = line;
    publish_status(status_t::FATAL, "fell", line);
  } else if (end == RunEnd::PeerSilent || end == RunEnd::Error) {
    end_message_ = last_error_;
  }
  std::snprintf(line, sizeof line,
                "%s at t=%.3f s after %.2f s wall (%.1fx real time; integrating %.2f s, states %.2f s, "
                "publishing %.2f s), %lld commands rejected, %lld deadline misses, %lld states re-sent",
                to_string(end), plant_.time(), wall, plant_.time() / std::max(wall, 1e-9), timing_.step_seconds,
                timing_.state_seconds, timing_.publish_seconds, rejected_, deadline_misses_, timing_.states_resent);
  std::string summary = line;
  const TorqueCounts& tc = torque_counts_;
  if (tc.over_limit > 0) {
    char torques[200];
    std::snprintf(torques, sizeof torques,
                  ", %lld joint-ticks above the URDF effort limit (peak %.3gx at %s), %lld clamped at %.3gx",
                  tc.over_limit, tc.peak_ratio, tc.peak_joint.c_str(), tc.clamped, checker_.limits().effort_scale);
    summary += torques;
  }
  if (inbox_.dropped() > 0) summary += ", " + std::to_string(inbox_.dropped()) + " malformed messages dropped";
  if (other_run_messages_ > 0)
    summary += ", " + std::to_string(other_run_messages_) + " messages of other runs ignored";
  if (end_message_.empty()) end_message_ = summary;
  const bool ok = end == RunEnd::Finished || end == RunEnd::Stopped;
  publish_status(ok ? status_t::OK : status_t::FATAL, "end", summary);  // prints when not ok
  if (ok && !options_.quiet) std::fprintf(stderr, "hallux-plant: %s\n", summary.c_str());
  return end;
}

RunEnd PlantNode::run_lockstep() {
  double next_progress = 1.0;
  while (true) {
    const RunEnd end = check_end();
    if (end != RunEnd::Error) return end;
    publish_state();
    have_command_ = false;
    auto waiting_since = Clock::now(), last_send = waiting_since;
    while (!inputs_ready() || paused_) {
      if (stop_requested_ || stop_from_bus_) return RunEnd::Stopped;
      lcm_.handleTimeout(static_cast<int>(options_.resend_after * 1000));
      if (paused_) waiting_since = Clock::now();
      if (inputs_ready() && !paused_) break;
      if (seconds_since(waiting_since) > options_.peer_timeout) {
        if (!have_command_)
          publish_status(status_t::FATAL, "peer_silent",
                         "no valid JOINT_COMMAND for tick " + std::to_string(plant_.tick()) + " in " +
                             seconds_text(options_.peer_timeout) +
                             ": is the controller running on the same --lcm-url?" +
                             (last_error_.empty() ? "" : " Last rejection: " + last_error_));
        else
          publish_status(status_t::FATAL, "peer_silent",
                         "no WALKING_PLAN for tick " + std::to_string(plant_.tick()) + " in " +
                             seconds_text(options_.peer_timeout) +
                             ": is the planner running on the same --lcm-url? (the plant waits for it: "
                             "--wait-for-plan)");
        return RunEnd::PeerSilent;
      }
      if (seconds_since(last_send) > options_.resend_after) {  // the peer may have missed it
        publish_state();
        ++timing_.states_resent;
        last_send = Clock::now();
      }
    }
    if (!step_with_command()) return RunEnd::Error;
    if (!options_.quiet && plant_.time() >= next_progress) {
      std::fprintf(stderr, "hallux-plant: t=%.1f s\n", plant_.time());
      next_progress += 1.0;
    }
  }
}

RunEnd PlantNode::run_realtime() {
  // Wait for the first command so a controller that starts late is not
  // handed a robot already on the floor; then the wall clock drives.
  publish_state();
  auto waiting_since = Clock::now();
  while (!have_command_) {
    if (stop_requested_ || stop_from_bus_) return RunEnd::Stopped;
    lcm_.handleTimeout(static_cast<int>(options_.resend_after * 1000));
    if (have_command_) break;
    if (seconds_since(waiting_since) > options_.peer_timeout) {
      publish_status(status_t::FATAL, "peer_silent",
                     "no valid JOINT_COMMAND in " + seconds_text(options_.peer_timeout) +
                         ": is the controller running on the same --lcm-url?");
      return RunEnd::PeerSilent;
    }
    publish_state();
  }
  const auto start = Clock::now();
  auto last_command_wall = Clock::now();
  long long last_command_tick = command_.tick;
  const auto tick = std::chrono::duration<double>(plant_.options().tick);
  while (true) {
    const RunEnd end = check_end();
    if (end != RunEnd::Error) return end;
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(tick * (plant_.tick() + 1));
    // Take every message that arrives before this tick's deadline (zero-order
    // hold of the newest command); when behind, at least what is queued.
    while (lcm_.handleTimeout(0) > 0) {
    }
    while (Clock::now() < deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) {  // under a millisecond: take what is queued, then wait
        while (lcm_.handleTimeout(0) > 0) {
        }
        std::this_thread::sleep_until(deadline);
        break;
      }
      lcm_.handleTimeout(static_cast<int>(left.count()));
    }
    if (Clock::now() > deadline + tick) ++deadline_misses_;
    if (command_.tick != last_command_tick) {
      last_command_tick = command_.tick;
      last_command_wall = Clock::now();
    } else if (seconds_since(last_command_wall) > options_.peer_timeout) {
      publish_status(status_t::FATAL, "peer_silent", "no new JOINT_COMMAND for " + seconds_text(options_.peer_timeout));
      return RunEnd::PeerSilent;
    }
    if (!paused_ && !step_with_command()) return RunEnd::Error;
    if (plant_.tick() % options_.state_every == 0) publish_state();
  }
}

}  // namespace hallux::plant
