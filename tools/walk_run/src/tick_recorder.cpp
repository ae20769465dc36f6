#include "hallux/walk/tick_recorder.hpp"

#include <cstdio>

namespace hallux::walk {
namespace {

const char* support_name(int support) {
  switch (support) {
    case 0: return "double support";
    case 1: return "left support";
    case 2: return "right support";
    case 3: return "standing";
  }
  return "no plan";
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

TickRecorder::TickRecorder(lcm::LCM& lcm, bool keep_records, bool progress, double duration)
    : keep_(keep_records),
      progress_(progress),
      duration_(duration),
      inbox_(lcm, [](const std::string& text) { std::fprintf(stderr, "hallux-walk: %s\n", text.c_str()); }) {
  inbox_.subscribe<robot_state_t>("ROBOT_STATE", [this](const robot_state_t& m) { on_state(m); });
  inbox_.subscribe<walking_plan_t>("WALKING_PLAN", [this](const walking_plan_t& m) { on_plan(m); });
  if (keep_) records_.reserve(static_cast<size_t>(duration * 1000) + 2);
}

void TickRecorder::on_state(const robot_state_t& m) {
  const robot_state_t* msg = &m;
  if (msg->tick <= last_tick_) return;  // sent again in lockstep
  const auto t0 = std::chrono::steady_clock::now();
  last_tick_ = msg->tick;
  if (keep_) {
    TickRecord r;
    r.tick = msg->tick;
    r.t = msg->utime * 1e-6;
    for (int side = 0; side < 2; ++side) {
      for (int i = 0; i < 6; ++i) {
        r.foot[side][i] = msg->foot_wrench[side][i];
        r.toe[side][i] = msg->toe_wrench[side][i];
      }
      r.foot_contact[side] = msg->foot_contact[side];
      r.toe_contact[side] = msg->toe_contact[side];
    }
    r.pelvis_z = msg->base_position[2];
    records_.push_back(r);
  }
  if (progress_ && msg->tick > 0 && msg->tick % 1000 == 0) progress(*msg);
  seconds_ += since(t0);
}

void TickRecorder::on_plan(const walking_plan_t& m) {
  const walking_plan_t* msg = &m;
  support_ = msg->support;
  if (keep_ && !records_.empty() && records_.back().tick == msg->tick) records_.back().support = msg->support;
}

void TickRecorder::progress(const robot_state_t& msg) {
  const double t = msg.utime * 1e-6, wall = since(start_);
  std::fprintf(stderr, "hallux-walk: t=%.1f of %.1f s, pelvis (%.3f, %.3f, %.3f) m, %s, %.1fx real time\n", t,
               duration_, msg.base_position[0], msg.base_position[1], msg.base_position[2], support_name(support_),
               wall > 0 ? t / wall : 0.0);
}

}  // namespace hallux::walk
