#pragma once
// The ground the robot walks on: the plane z = 0 with axis-aligned boxes set
// into it.  A box is a column of solid ground from below up to its top
// (x0 <= x < x1, y0 <= y < y1, z <= top): a top above 0 is a block to step
// up on, a top below 0 a pit to step down into.  Boxes do not overlap (they
// may share an edge), so the height under any point is one number.  One
// description for every component: the plant's contact, the planner's
// footholds, the renderers.

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace hallux::terrain {

// Bad terrain input; what() names the source (file:line or the spec) and the fix.
struct TerrainError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Box {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;  // m, world; x0 < x1, y0 < y1
  double top = 0.0;                               // m, height of its top face
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// Lowest and highest ground under an area.
struct HeightRange {
  double low = 0.0, high = 0.0;
  bool level() const { return high - low < 1e-9; }
};

class Terrain {
 public:
  Terrain() = default;  // flat ground
  // Throws TerrainError for a box that is not finite, is empty, or overlaps
  // another (`source` names the input in messages; `origins` the place of each
  // box in it, e.g. "walk.terrain:3", or empty).
  explicit Terrain(std::vector<Box> boxes, std::string source = "", std::vector<std::string> origins = {});

  bool flat() const { return boxes_.empty(); }
  const std::vector<Box>& boxes() const { return boxes_; }
  // The text it was made from ("" for flat ground): a spec or a file name.
  const std::string& source() const { return source_; }

  // Index of the box containing (x, y), or -1 on the ground.
  int box_at(double x, double y) const;
  double height(double x, double y) const;
  // Heights under a rectangle [back, front] x [-half_width, half_width] of a
  // frame at `centre` turned by `yaw`, sampled every `spacing` m (edges
  // included): a foot's sole on the terrain.
  HeightRange heights_under(const Eigen::Vector2d& centre, double yaw, double back, double front, double half_width,
                            double spacing = 0.01) const;

 private:
  std::vector<Box> boxes_;
  std::string source_;
};

}  // namespace hallux::terrain
