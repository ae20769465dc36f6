#include "hallux/walk/walk_result.hpp"

namespace hallux::walk {

const char* to_string(WalkEnd end) {
  switch (end) {
    case WalkEnd::Completed: return "completed";
    case WalkEnd::Fell: return "fell";
    case WalkEnd::Error: return "error";
  }
  return "?";
}

double WalkResult::final_position_error() const {
  const Eigen::Vector2d measured = 0.5 * (feet[0].xy() + feet[1].xy());
  const Eigen::Vector2d planned = 0.5 * (planned_final[0].xy() + planned_final[1].xy());
  return (measured - planned).norm();
}

double WalkResult::foot_error(int side) const { return (feet[side].xy() - planned_final[side].xy()).norm(); }

int exit_code(const WalkResult& result) {
  switch (result.end) {
    case WalkEnd::Completed: return 0;
    case WalkEnd::Fell: return 3;
    case WalkEnd::Error: break;
  }
  const int plant = static_cast<int>(result.plant_end);
  return plant == 0 || plant > 3 ? 1 : plant;
}

}  // namespace hallux::walk
