#include "hallux/terrain/terrain_spec.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hallux::terrain {
namespace {

const char* const kForms = "flat, step:X:H (m) or a file of boxes 'x0 x1 y0 y1 z_top' per line";

// A whole finite number, or nothing (strtod alone takes "1.5abc", "nan", "inf").
bool to_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno == 0 && std::isfinite(out);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

Terrain step_terrain(double x, double height, const std::string& source) {
  const std::string name = source.empty() ? "step" : source;
  if (!std::isfinite(x) || !std::isfinite(height))
    throw TerrainError("terrain '" + name + "': X and H must be finite numbers");
  if (std::abs(height) > 2.0)
    throw TerrainError("terrain '" + name + "': a step of " + std::to_string(height) +
                       " m is out of range (|H| <= 2 m)");
  if (height == 0.0) return Terrain();  // no step: flat ground, exactly
  return Terrain({Box{x, x + kStepReach, -kStepReach, kStepReach, height}}, name);
}

Terrain read_terrain(std::istream& in, const std::string& source) {
  std::vector<Box> boxes;
  std::vector<std::string> origins;
  std::string line;
  int number = 0;
  static const char* const names[5] = {"x0", "x1", "y0", "y1", "z_top"};
  while (std::getline(in, line)) {
    ++number;
    const std::string at = source + ":" + std::to_string(number);
    const std::string body = trim(line.substr(0, line.find('#')));
    if (body.empty()) continue;
    std::istringstream fields(body);
    std::vector<std::string> words;
    for (std::string w; fields >> w;) words.push_back(w);
    if (words.size() != 5)
      throw TerrainError(at + ": expected 5 numbers 'x0 x1 y0 y1 z_top' (m), got " + std::to_string(words.size()) +
                         " field" + (words.size() == 1 ? "" : "s") + " in '" + body + "'");
    double v[5];
    for (int k = 0; k < 5; ++k)
      if (!to_number(words[k], v[k]))
        throw TerrainError(at + ": " + names[k] + " = '" + words[k] + "' is not a finite number");
    boxes.push_back(Box{v[0], v[1], v[2], v[3], v[4]});
    origins.push_back(at);
  }
  if (in.bad()) throw TerrainError(source + ": read error");
  return Terrain(std::move(boxes), source, std::move(origins));
}

Terrain read_terrain_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TerrainError("terrain file '" + path + "' cannot be opened (give " + kForms + ")");
  return read_terrain(in, path);
}

Terrain parse_terrain(const std::string& spec) {
  if (spec.empty() || spec == "flat") return Terrain();
  if (spec.rfind("step:", 0) == 0) {
    const std::string rest = spec.substr(5);
    const size_t colon = rest.find(':');
    double x = 0.0, h = 0.0;
    if (colon == std::string::npos || !to_number(rest.substr(0, colon), x) || !to_number(rest.substr(colon + 1), h))
      throw TerrainError("terrain '" + spec +
                         "': expected step:X:H with X, H finite numbers in m, e.g. step:1.25:0.15");
    return step_terrain(x, h, spec);
  }
  std::ifstream probe(spec);
  if (!probe) throw TerrainError("terrain '" + spec + "': no such file (give " + kForms + ")");
  return read_terrain(probe, spec);
}

}  // namespace hallux::terrain
