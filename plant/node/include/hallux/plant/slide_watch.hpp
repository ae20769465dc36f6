#pragma once
// The second way a walk fails: a foot the plan has in support slides.  A foot
// is anchored where its sole points were when it was first both in planned
// support and in measured contact; its slide is the *smallest* horizontal
// displacement of any of its sole points since then.  A foot rolling over its
// heel, its toe link or the front edge of its sole keeps some point still; a
// foot that slides moves them all.  It is measured only while it carries at
// least load_fraction of the robot's weight (seen: a toe-model foot dragged
// 5.4 cm in the last ms before the plan's swing, under a few newtons, in a walk
// that then completed), and the anchor is dropped when the plan stops
// counting the foot as support.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hallux/plant/plant.hpp"

namespace hallux::plant {

class SlideWatch {
 public:
  // limit in m; <= 0 never reports.
  SlideWatch(const model::RobotModel& model, double limit, double load_fraction = 0.1);

  // `support` is walking_plan_t.support (0 double, 1 left, 2 right, 3
  // standing; anything else: no foot in support).  Returns "" or why the
  // run failed: "foot slid 0.062 m at t=3.412 s (left foot, in support since t=2.950 s)".
  std::string update(const Plant& plant, int support);
  void reset();
  double max_slide() const { return max_slide_; }  // m, over the run

 private:
  struct Foot {
    std::vector<int> points;  // indices into model.contacts
    bool anchored = false;
    std::vector<Eigen::Vector2d> anchor;  // per point, world xy
    double since = 0.0;                   // s, anchored at
  };
  Eigen::Vector2d point_xy(const Plant& plant, int contact) const;

  const model::RobotModel& model_;
  double limit_;
  double load_fraction_;
  Foot feet_[2];
  double max_slide_ = 0.0;
};

}  // namespace hallux::plant
