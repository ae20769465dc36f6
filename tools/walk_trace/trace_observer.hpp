#pragma once
// hallux-walk-trace's observer of the walk: a line of the controller's
// numbers every `print_every` ticks, one CSV row per tick, the swing leg's
// commanded against realised accelerations, and the controller's tick times.

#include <fstream>
#include <string>

#include "hallux/walk/tick_timing.hpp"
#include "hallux/walk/walk_options.hpp"

namespace hallux::tools {

class TraceObserver {
 public:
  TraceObserver(const model::RobotModel& robot, int print_every, const std::string& csv_path);
  void observe(const walk::TickView& view);
  void print_summary(bool timing) const;

 private:
  void write_csv_row(const walk::TickView& view);
  void print_line(const walk::TickView& view) const;
  void track_swing_accelerations(const walk::TickView& view);

  const model::RobotModel& robot_;
  int print_every_;
  std::ofstream csv_;
  int knee_[2], ankle_[2];
  walk::TickTiming timing_all_, timing_walk_;
  long long qp_failures_ = 0;
  // the last tick's swing-leg accelerations, to compare with the next state's rates
  long long prev_tick_ = -1;
  int prev_swing_side_ = -1;
  Eigen::VectorXd prev_qd_, prev_vdot_;
  double swing_err2_ = 0.0, swing_sig2_ = 0.0;
  long long swing_n_ = 0;
};

}  // namespace hallux::tools
