#include "hallux/plant/push_spec.hpp"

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
  return p;
}

}  // namespace hallux::plant
