#pragma once
// The ICP (instantaneous capture point, xi) under a planned CMP r(t), with the
// dynamics of the paper's eq. 3, xi_dot = omega (xi - r).
//
// IcpBackward: a chain of CMP segments, each linear in time between two
// way-points (continuous at the joins), integrated backwards in closed form
// from a terminal ICP (Englsberger et al.; the "smooth variant" of the paper's
// code base).  For a segment r(t) = r0 + (r1 - r0) s / T, s = t - t0, ending
// with ICP xi_T, the exact solution is
//     xi(t) = r(t) + r_dot / omega + e^{omega (s - T)} (xi_T - r1 - r_dot / omega),
// and xi at the segment start is the previous segment's xi_T.  Because xi and
// r are continuous, so is xi_dot = omega (xi - r): the ICP is C1 across double
// support.
//
// IcpConnector: a cubic in time from a given (xi, xi_dot) to another, with
// r = xi - xi_dot / omega so eq. 3 holds exactly.  It joins a state the
// backward solution does not pass through (rest before the first step, the old
// reference after a replan) onto the backward solution, continuous in xi,
// xi_dot and so in r.

#include <Eigen/Core>
#include <vector>

namespace hallux::planner {

struct IcpSample {
  Eigen::Vector2d xi = Eigen::Vector2d::Zero();
  Eigen::Vector2d xi_dot = Eigen::Vector2d::Zero();
  Eigen::Vector2d cmp = Eigen::Vector2d::Zero();
};

struct CmpSegment {
  double t0 = 0.0, t1 = 0.0;  // s, t1 > t0
  Eigen::Vector2d r0 = Eigen::Vector2d::Zero(), r1 = Eigen::Vector2d::Zero();
};

class IcpBackward {
 public:
  IcpBackward() = default;
  // Segments in time order, each starting where the previous ended; xi_end is
  // the ICP at the end of the last one (= its r1 for a plan ending at rest).
  IcpBackward(std::vector<CmpSegment> segments, double omega, const Eigen::Vector2d& xi_end);
  // Before the first segment the first one is extended; after the last, the
  // CMP stays at its r1 (at rest when xi_end = r1).
  IcpSample at(double t) const;
  bool empty() const { return segments_.empty(); }
  double start_time() const { return segments_.front().t0; }
  double end_time() const { return segments_.back().t1; }

 private:
  IcpSample in_segment(size_t i, double t) const;
  std::vector<CmpSegment> segments_;
  std::vector<Eigen::Vector2d> xi_end_;  // ICP at each segment's end
  double omega_ = 1.0;
};

class IcpConnector {
 public:
  IcpConnector() = default;
  IcpConnector(double ta, const IcpSample& a, double tb, const IcpSample& b, double omega);
  bool covers(double t) const { return tb_ > ta_ && t >= ta_ && t < tb_; }
  IcpSample at(double t) const;
  double start_time() const { return ta_; }
  double end_time() const { return tb_; }

 private:
  double ta_ = 0.0, tb_ = 0.0, omega_ = 1.0;
  Eigen::Vector2d xa_ = Eigen::Vector2d::Zero(), va_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d xb_ = Eigen::Vector2d::Zero(), vb_ = Eigen::Vector2d::Zero();
};

}  // namespace hallux::planner
