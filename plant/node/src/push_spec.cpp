#include "hallux/plant/push_spec.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hallux::plant {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

double number(const std::string& s, const std::string& whole) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size())
    throw std::invalid_argument("push '" + whole + "': '" + s + "' is not a number (form T:FX,FY,FZ:DURATION[:BODY])");
  return v;
}

}  // namespace

std::string check_push(const Eigen::Vector3d& force, const Eigen::Vector3d& point, double duration) {
  char buf[200];
  if (!force.allFinite() || !point.allFinite()) return "the force and the point must be finite";
  if (!(std::isfinite(duration) && duration > 0.0 && duration <= kMaxPushDuration)) {
    std::snprintf(buf, sizeof buf, "the duration must be > 0 and at most %.0f s", kMaxPushDuration);
    return buf;
  }
  if (force.norm() > kMaxPushForce) {
    std::snprintf(buf, sizeof buf, "a force of %.4g N is more than the %.0f N a push may have", force.norm(),
                  kMaxPushForce);
    return buf;
  }
  if (point.norm() > kMaxPushArm) {
    std::snprintf(buf, sizeof buf, "the point is %.4g m from the body's origin, more than %.1f m", point.norm(),
                  kMaxPushArm);
    return buf;
  }
  return "";
}

ScheduledPush parse_push(const std::string& text) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() < 3 || parts.size() > 4)
    throw std::invalid_argument("push '" + text + "': expected T:FX,FY,FZ:DURATION[:BODY], e.g. 2.5:400,0,0:0.1");
  const std::vector<std::string> f = split(parts[1], ',');
  if (f.size() != 3) throw std::invalid_argument("push '" + text + "': the force needs three components FX,FY,FZ");
  ScheduledPush p;
  p.time = number(parts[0], text);
  for (int i = 0; i < 3; ++i) p.force[i] = number(f[i], text);
  p.duration = number(parts[2], text);
  if (parts.size() == 4) p.body = parts[3];
  if (!(std::isfinite(p.time) && p.time >= 0.0))
    throw std::invalid_argument("push '" + text + "': the time must be finite and >= 0 s");
  const std::string problem = check_push(p.force, p.point, p.duration);
  if (!problem.empty()) throw std::invalid_argument("push '" + text + "': " + problem);
  return p;
}

}  // namespace hallux::plant
