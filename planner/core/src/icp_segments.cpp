#include "hallux/planner/icp_segments.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hallux::planner {

IcpBackward::IcpBackward(std::vector<CmpSegment> segments, double omega, const Eigen::Vector2d& xi_end)
    : segments_(std::move(segments)), omega_(omega) {
  if (!(omega > 0.0)) throw std::invalid_argument("IcpBackward: omega must be > 0");
  xi_end_.resize(segments_.size());
  Eigen::Vector2d xi = xi_end;
  for (size_t i = segments_.size(); i-- > 0;) {
    const CmpSegment& s = segments_[i];
    if (!(s.t1 > s.t0)) throw std::invalid_argument("IcpBackward: segment with t1 <= t0");
    xi_end_[i] = xi;
    xi = in_segment(i, s.t0).xi;  // the ICP this segment needs at its start
  }
}

IcpSample IcpBackward::in_segment(size_t i, double t) const {
  const CmpSegment& s = segments_[i];
  const double T = s.t1 - s.t0, u = t - s.t0;
  const Eigen::Vector2d r_dot = (s.r1 - s.r0) / T;
  const Eigen::Vector2d c = xi_end_[i] - s.r1 - r_dot / omega_;
  const double e = std::exp(omega_ * (u - T));
  IcpSample out;
  out.cmp = s.r0 + r_dot * u;
  out.xi = out.cmp + r_dot / omega_ + e * c;
  out.xi_dot = r_dot + omega_ * e * c;
  return out;
}

IcpSample IcpBackward::at(double t) const {
  if (segments_.empty()) return {};
  if (t >= segments_.back().t1) {
    // Constant CMP after the end: xi = r1 + e^{omega (t - t1)} (xi_end - r1).
    const CmpSegment& s = segments_.back();
    const double e = std::exp(omega_ * std::min(t - s.t1, 50.0 / omega_));
    IcpSample out;
    out.cmp = s.r1;
    out.xi = s.r1 + e * (xi_end_.back() - s.r1);
    out.xi_dot = omega_ * (out.xi - out.cmp);
    return out;
  }
  // Last segment starting at or before t (the first one also extends backwards).
  auto it =
      std::upper_bound(segments_.begin(), segments_.end(), t, [](double v, const CmpSegment& s) { return v < s.t0; });
  const size_t i = it == segments_.begin() ? 0 : static_cast<size_t>(it - segments_.begin()) - 1;
  return in_segment(i, t);
}

IcpConnector::IcpConnector(double ta, const IcpSample& a, double tb, const IcpSample& b, double omega)
    : ta_(ta), tb_(tb), omega_(omega), xa_(a.xi), va_(a.xi_dot), xb_(b.xi), vb_(b.xi_dot) {
  if (!(tb > ta)) throw std::invalid_argument("IcpConnector: tb must be > ta");
}

IcpSample IcpConnector::at(double t) const {
  // Cubic Hermite in s = (t - ta) / T.
  const double T = tb_ - ta_, s = std::clamp((t - ta_) / T, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  IcpSample out;
  out.xi = h00 * xa_ + h10 * T * va_ + h01 * xb_ + h11 * T * vb_;
  out.xi_dot = (d00 * xa_ + d01 * xb_) / T + d10 * va_ + d11 * vb_;
  out.cmp = out.xi - out.xi_dot / omega_;
  return out;
}

}  // namespace hallux::planner
