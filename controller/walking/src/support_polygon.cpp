#include "hallux/controller/support_polygon.hpp"

#include <algorithm>
#include <limits>

namespace hallux::controller {
namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double L = d.squaredNorm();
  const double t = L > 0 ? std::clamp((p - a).dot(d) / L, 0.0, 1.0) : 0.0;
  return a + t * d;
}
}  // namespace

void SupportPolygon::convex_hull(const Points& points, Points& sorted, Points& work, Points& hull) {
  Points& p = sorted;
  p.assign(points.begin(), points.end());
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) {
    hull.assign(p.begin(), p.end());
    return;
  }
  Points& h = work;
  h.resize(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  hull.assign(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(k - 1));
}

void SupportPolygon::reserve(size_t points) {
  for (Points* p : {&hull_, &sorted_, &shrunk_, &inner_}) p->reserve(points);
  work_.reserve(2 * points);
}

void SupportPolygon::set(const Points& points) { convex_hull(points, sorted_, work_, hull_); }

Eigen::Vector2d SupportPolygon::centroid() const {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : hull_) c += v;
  return hull_.empty() ? c : c / static_cast<double>(hull_.size());
}

double SupportPolygon::inside_distance(const Eigen::Vector2d& p) const { return inside_distance(hull_, p); }

double SupportPolygon::inside_distance(const Points& hull, const Eigen::Vector2d& p) {
  if (hull.size() < 3) return hull.empty() ? -std::numeric_limits<double>::infinity() : -(p - hull[0]).norm();
  double dmin = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if (cross(a, b, p) < 0) inside = false;
    dmin = std::min(dmin, (closest_on_segment(a, b, p) - p).norm());
  }
  return inside ? dmin : -dmin;
}

Eigen::Vector2d SupportPolygon::clamp(const Eigen::Vector2d& p, double margin) const {
  if (hull_.empty()) return p;
  if (inside_distance(p) >= margin) return p;
  const Eigen::Vector2d c = centroid();
  shrunk_.clear();
  for (const auto& v : hull_) {
    const Eigen::Vector2d d = c - v;
    const double n = d.norm();
    shrunk_.push_back(n > margin ? Eigen::Vector2d(v + margin * d / n) : c);
  }
  const Points& h = inner_;
  convex_hull(shrunk_, sorted_, work_, inner_);
  if (h.size() < 3) return c;
  if (inside_distance(h, p) >= 0) return p;
  Eigen::Vector2d best = c;
  double dbest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d q = closest_on_segment(h[i], h[(i + 1) % h.size()], p);
    if ((q - p).norm() < dbest) {
      dbest = (q - p).norm();
      best = q;
    }
  }
  return best;
}

}  // namespace hallux::controller
