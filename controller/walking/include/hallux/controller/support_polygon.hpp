#pragma once
// Convex hull of the contact points on the ground plane, and the projection
// that keeps a desired CMP inside it (with a margin).  Its buffers are kept
// from one set() to the next, so a polygon reused every tick allocates
// nothing once it has seen its largest point count (not thread-safe).

#include <Eigen/Core>
#include <vector>

namespace hallux::controller {

class SupportPolygon {
 public:
  SupportPolygon() = default;
  explicit SupportPolygon(const std::vector<Eigen::Vector2d>& points) { set(points); }
  // Convex hull (counter-clockwise, monotone chain).
  void set(const std::vector<Eigen::Vector2d>& points);
  // Buffers for hulls of up to `points` points, so that set() and clamp() allocate nothing.
  void reserve(size_t points);
  const std::vector<Eigen::Vector2d>& vertices() const { return hull_; }
  Eigen::Vector2d centroid() const;  // of the vertices
  // Signed distance inside (> 0) or outside (< 0) the hull.
  double inside_distance(const Eigen::Vector2d& p) const;
  // p itself when at least `margin` inside; otherwise the nearest point of the
  // hull shrunk by `margin` (the hull's vertices pulled towards its centroid).
  Eigen::Vector2d clamp(const Eigen::Vector2d& p, double margin) const;

 private:
  using Points = std::vector<Eigen::Vector2d>;
  static void convex_hull(const Points& points, Points& sorted, Points& work, Points& hull);
  static double inside_distance(const Points& hull, const Eigen::Vector2d& p);

  Points hull_;
  // scratch of set() and clamp()
  mutable Points sorted_, work_, shrunk_, inner_;
};

}  // namespace hallux::controller
