#include "hallux/plant/slide_watch.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace hallux::plant {

SlideWatch::SlideWatch(const model::RobotModel& model, double limit, double load_fraction)
    : model_(model), limit_(limit), load_fraction_(load_fraction) {
  for (int i = 0; i < static_cast<int>(model.contacts.size()); ++i) feet_[model.contacts[i].foot].points.push_back(i);
}

void SlideWatch::reset() {
  for (Foot& f : feet_) f.anchored = false;
  max_slide_ = 0.0;
}

Eigen::Vector2d SlideWatch::point_xy(const Plant& plant, int contact) const {
  const model::ContactPoint& c = model_.contacts[contact];
  return (plant.link_pose(c.link) * c.sole_point()).head<2>();
}

std::string SlideWatch::update(const Plant& plant, int support) {
  if (limit_ <= 0) return "";
  const bool in_support[2] = {support == 0 || support == 1 || support == 3,
                              support == 0 || support == 2 || support == 3};
  if (!in_support[0] && !in_support[1]) {
    for (Foot& f : feet_) f.anchored = false;
    return "";
  }
  const FootWrenches wrenches = plant.foot_wrenches();
  const double threshold = load_fraction_ * model_.total_mass() * plant.options().gravity;
  for (int side = 0; side < 2; ++side) {
    Foot& f = feet_[side];
    if (!in_support[side] || f.points.empty()) {
      f.anchored = false;
      continue;
    }
    // Only a foot that carries load is measured: one lifting off a little
    // before the plan's swing starts, dragging its toe, is not sliding.
    if (wrenches.foot[side][2] <= threshold && wrenches.toe[side][2] <= threshold) continue;
    if (!f.anchored) {
      f.anchor.clear();
      for (int p : f.points) f.anchor.push_back(point_xy(plant, p));
      f.anchored = true;
      f.since = plant.time();
      continue;
    }
    double slide = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < f.points.size(); ++i)
      slide = std::min(slide, (point_xy(plant, f.points[i]) - f.anchor[i]).norm());
    max_slide_ = std::max(max_slide_, slide);
    if (slide > limit_) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "foot slid %.3f m at t=%.3f s (%s foot, in support since t=%.3f s; limit %.3f m)", slide,
                    plant.time(), side == 0 ? "left" : "right", f.since, limit_);
      return line;
    }
  }
  return "";
}

}  // namespace hallux::plant
