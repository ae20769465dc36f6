#include "hallux/planner/footstep_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hallux::planner {

FootstepList read_footsteps(std::istream& in, const std::string& source, const GaitParameters& defaults) {
  FootstepList list;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    std::string text = line.substr(0, line.find('#'));
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto eq = text.find('=');
    if (eq != std::string::npos) {
      std::istringstream k(text.substr(0, eq)), v(text.substr(eq + 1));
      std::string key, value, extra;
      k >> key;
      v >> value;
      if (key != "replace" || (value != "true" && value != "false") || (v >> extra))
        throw ConfigError(where + "expected 'replace = true' or 'replace = false'");
      list.replace = value == "true";
      continue;
    }
    std::istringstream fields(text);
    std::string side;
    fields >> side;
    if (side != "left" && side != "right")
      throw ConfigError(where + "a step starts with left or right, got '" + side + "'");
    std::vector<double> v;
    std::string word;
    while (fields >> word) {
      size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size() || !std::isfinite(x)) throw ConfigError(where + "'" + word + "' is not a number");
      v.push_back(x);
    }
    if (v.size() != 2 && v.size() != 3 && v.size() != 6)
      throw ConfigError(where + "expected 'side x y [yaw_deg [swing_height swing_time transfer_time]]', got " +
                        std::to_string(v.size()) + " numbers");
    Footstep s;
    s.foothold.side = side == "left" ? kLeft : kRight;
    s.foothold.position = Eigen::Vector3d(v[0], v[1], 0.0);
    s.foothold.yaw = v.size() >= 3 ? v[2] * M_PI / 180.0 : 0.0;
    s.swing_height = v.size() == 6 ? v[3] : defaults.swing_height;
    s.swing_time = v.size() == 6 ? v[4] : defaults.swing_time;
    s.transfer_time = v.size() == 6 ? v[5] : defaults.transfer_time;
    if (s.swing_height < 0.0 || s.swing_height > 0.5 || s.swing_time < 0.05 || s.transfer_time < 0.05)
      throw ConfigError(where + "swing height must be 0..0.5 m and the times at least 0.05 s");
    list.steps.push_back(s);
  }
  if (list.steps.empty()) throw ConfigError(source + ": no steps (lines 'left x y' or 'right x y')");
  return list;
}

FootstepList read_footstep_file(const std::string& path, const GaitParameters& defaults) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open footstep file '" + path + "'");
  return read_footsteps(in, path, defaults);
}

}  // namespace hallux::planner
