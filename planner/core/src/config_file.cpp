#include "hallux/planner/config_file.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>

namespace hallux::planner {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double to_double(const std::string& key, const std::string& v) {
  size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x)) throw ConfigError(key + " = '" + v + "': not a number");
  return x;
}

int to_int(const std::string& key, const std::string& v) {
  const double x = to_double(key, v);
  if (x != std::floor(x)) throw ConfigError(key + " = '" + v + "': not a whole number");
  // Beyond int the cast is undefined; every int key's own range is far inside it.
  if (std::abs(x) > 1e9) throw ConfigError(key + " = '" + v + "': out of range");
  return static_cast<int>(x);
}

bool to_bool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "yes" || v == "on" || v == "1") return true;
  if (v == "false" || v == "no" || v == "off" || v == "0") return false;
  throw ConfigError(key + " = '" + v + "': expected true or false");
}

using Setter = std::function<void(GaitParameters&, const std::string&, const std::string&)>;

const std::map<std::string, Setter>& setters() {
  auto dbl = [](double GaitParameters::*f) {
    return Setter([f](GaitParameters& p, const std::string& k, const std::string& v) { p.*f = to_double(k, v); });
  };
  auto integer = [](int GaitParameters::*f) {
    return Setter([f](GaitParameters& p, const std::string& k, const std::string& v) { p.*f = to_int(k, v); });
  };
  auto boolean = [](bool GaitParameters::*f) {
    return Setter([f](GaitParameters& p, const std::string& k, const std::string& v) { p.*f = to_bool(k, v); });
  };
  static const std::map<std::string, Setter> table = {
      {"steps", integer(&GaitParameters::steps)},
      {"step_length", dbl(&GaitParameters::step_length)},
      {"step_width", dbl(&GaitParameters::step_width)},
      {"swing_height", dbl(&GaitParameters::swing_height)},
      {"swing_time", dbl(&GaitParameters::swing_time)},
      {"touchdown_speed", dbl(&GaitParameters::touchdown_speed)},
      {"touchdown_height", dbl(&GaitParameters::touchdown_height)},
      {"transfer_time", dbl(&GaitParameters::transfer_time)},
      {"initial_transfer_time", dbl(&GaitParameters::initial_transfer_time)},
      {"final_transfer_time", dbl(&GaitParameters::final_transfer_time)},
      {"first_foot", Setter([](GaitParameters& p, const std::string& k, const std::string& v) {
         if (v == "left")
           p.first_side = kLeft;
         else if (v == "right")
           p.first_side = kRight;
         else
           throw ConfigError(k + " = '" + v + "': expected left or right");
       })},
      {"closing_step", boolean(&GaitParameters::closing_step)},
      {"preview_steps", integer(&GaitParameters::preview_steps)},
      {"start_delay", dbl(&GaitParameters::start_delay)},
      {"com_height", dbl(&GaitParameters::com_height)},
      {"gravity", dbl(&GaitParameters::gravity)},
      {"toe_fraction", dbl(&GaitParameters::toe_fraction)},
      {"replan_at_touchdown", boolean(&GaitParameters::replan_at_touchdown)},
      {"turn_deg", dbl(&GaitParameters::turn_deg)},
      {"swing_clearance", dbl(&GaitParameters::swing_clearance)},
      {"step_adjust", boolean(&GaitParameters::step_adjust)},
      {"step_adjust_threshold", dbl(&GaitParameters::step_adjust_threshold)},
      {"step_adjust_gain", dbl(&GaitParameters::step_adjust_gain)},
      {"step_adjust_max", dbl(&GaitParameters::step_adjust_max)},
      {"step_adjust_min_width", dbl(&GaitParameters::step_adjust_min_width)},
      {"step_adjust_min_time", dbl(&GaitParameters::step_adjust_min_time)},
  };
  return table;
}

}  // namespace

void set_parameter(GaitParameters& params, const std::string& key, const std::string& value) {
  const auto it = setters().find(key);
  if (it == setters().end()) {
    std::string known;
    for (const auto& [k, s] : setters()) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError("unknown key '" + key + "' (known: " + known + ")");
  }
  it->second(params, key, value);
}

bool has_parameter(const std::string& key) { return setters().count(key) > 0; }

std::vector<std::string> parameter_names() {
  std::vector<std::string> names;
  for (const auto& entry : setters()) names.push_back(entry.first);  // a map: sorted
  return names;
}

void read_config(std::istream& in, const std::string& source, GaitParameters& params) {
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    const std::string text = trim(line.substr(0, line.find('#')));
    if (text.empty()) continue;
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw ConfigError(where + "expected 'key = value', got '" + text + "'");
    const std::string key = trim(text.substr(0, eq)), value = trim(text.substr(eq + 1));
    if (key.empty() || value.empty()) throw ConfigError(where + "expected 'key = value', got '" + text + "'");
    try {
      set_parameter(params, key, value);
    } catch (const ConfigError& e) {
      throw ConfigError(where + e.what());
    }
  }
  try {
    params.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": " + e.what());
  }
}

void read_config_file(const std::string& path, GaitParameters& params) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open config file '" + path + "' (check the --config path)");
  read_config(in, path, params);
}

}  // namespace hallux::planner
