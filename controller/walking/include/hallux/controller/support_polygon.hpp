#pragma once
// Convex hull of the contact points on the ground plane, and the projection
// that keeps a desired CMP inside it (with a margin).

#include <Eigen/Core>
#include <vector>

namespace hallux::controller {

class SupportPolygon {
 public:
  SupportPolygon() = default;
  explicit SupportPolygon(const std::vector<Eigen::Vector2d>& points) { set(points); }
  // Convex hull (counter-clockwise, monotone chain).
  void set(const std::vector<Eigen::Vector2d>& points);
  const std::vector<Eigen::Vector2d>& vertices() const { return hull_; }
  Eigen::Vector2d centroid() const;  // of the vertices
  // Signed distance inside (> 0) or outside (< 0) the hull.
  double inside_distance(const Eigen::Vector2d& p) const;
  // p itself when at least `margin` inside; otherwise the nearest point of the
  // hull shrunk by `margin` (the hull's vertices pulled towards its centroid).
  Eigen::Vector2d clamp(const Eigen::Vector2d& p, double margin) const;

 private:
  std::vector<Eigen::Vector2d> hull_;
};

}  // namespace hallux::controller
