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

void SupportPolygon::set(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> p = points;
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  hull_.clear();
  if (p.size() < 3) {
    hull_ = p;
    return;
  }
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  hull_ = h;
}

Eigen::Vector2d SupportPolygon::centroid() const {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : hull_) c += v;
  return hull_.empty() ? c : c / static_cast<double>(hull_.size());
}

double SupportPolygon::inside_distance(const Eigen::Vector2d& p) const {
  if (hull_.size() < 3) return hull_.empty() ? -std::numeric_limits<double>::infinity() : -(p - hull_[0]).norm();
  double dmin = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (size_t i = 0; i < hull_.size(); ++i) {
    const Eigen::Vector2d& a = hull_[i];
    const Eigen::Vector2d& b = hull_[(i + 1) % hull_.size()];
    if (cross(a, b, p) < 0) inside = false;
    dmin = std::min(dmin, (closest_on_segment(a, b, p) - p).norm());
  }
  return inside ? dmin : -dmin;
}

Eigen::Vector2d SupportPolygon::clamp(const Eigen::Vector2d& p, double margin) const {
  if (hull_.empty()) return p;
  if (inside_distance(p) >= margin) return p;
  const Eigen::Vector2d c = centroid();
  std::vector<Eigen::Vector2d> shrunk;
  for (const auto& v : hull_) {
    const Eigen::Vector2d d = c - v;
    const double n = d.norm();
    shrunk.push_back(n > margin ? Eigen::Vector2d(v + margin * d / n) : c);
  }
  const SupportPolygon inner(shrunk);
  if (inner.vertices().size() < 3) return c;
  if (inner.inside_distance(p) >= 0) return p;
  Eigen::Vector2d best = c;
  double dbest = std::numeric_limits<double>::infinity();
  const auto& h = inner.vertices();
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
