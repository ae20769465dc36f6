#include "grf/layout.hpp"

#include "grf/error.hpp"

namespace hallux::grf {

const char* to_string(Foot f) {
  switch (f) {
    case Foot::left: return "left";
    case Foot::right: return "right";
    case Foot::both: return "both";
    case Foot::unknown: break;
  }
  return "unknown";
}

Foot parse_foot(const std::string& s, const std::string& what) {
  if (s == "left" || s == "l" || s == "L") return Foot::left;
  if (s == "right" || s == "r" || s == "R") return Foot::right;
  if (s == "both") return Foot::both;
  throw GrfError(what + " is '" + s + "'; use left, right or both.");
}

namespace {

bool has_all(const Table& t, const std::string& prefix) {
  return t.find(prefix + "vx") >= 0 && t.find(prefix + "vy") >= 0 && t.find(prefix + "vz") >= 0;
}

Channel opensim_channel(const std::string& label, Foot foot, const std::string& prefix) {
  return {label, foot, prefix + "vx", prefix + "vy", prefix + "vz"};
}

void require(const Table& t, const std::string& col, const std::string& option) {
  if (t.find(col) < 0)
    throw GrfError("GRF file '" + t.path + "' has no column '" + col + "' (found: " + t.names_joined() +
                   "); give the right name with " + option + ".");
}

}  // namespace

// Known layouts, all checked against the files of docs/human-grf.md:
//  - OpenSim Gait2354 example: ground_force_v* = right foot, 1_ground_force_v* = left
//    (the example's grf.xml applies them to calcn_r / calcn_l).
//  - Rajagopal / loaded-walking trials: ground_force_r_v*, ground_force_l_v*.
//  - Force plates (Schreiber & Moissenet 2019 via zmp-opensim): ground_force_<i>_v*;
//    which foot hit which plate is not in the file (known_trials.cpp, or the caller).
//  - CSV in our own frame: time, fx, fy, fz with z up (e.g. written by the simulator).
Layout detect_layout(const Table& t, const ColumnOptions& cols, Foot custom_foot, const std::vector<Foot>& plate_feet) {
  Layout l;
  if (cols.any()) {
    l.name = "custom";
    l.up = cols.up.value_or(t.opensim ? UpAxis::y : UpAxis::z);
    l.time = cols.time.value_or("time");
    const bool y_up = l.up == UpAxis::y;
    Channel c{"custom", custom_foot, cols.fore_aft.value_or(y_up ? "vx" : "fx"),
              cols.vertical.value_or(y_up ? "vy" : "fz"), cols.lateral.value_or(y_up ? "vz" : "fy")};
    require(t, l.time, "--time-col");
    require(t, c.fore_aft, "--fore-aft-col");
    require(t, c.vertical, "--vertical-col");
    require(t, c.lateral, "--lateral-col");
    l.channels.push_back(c);
    return l;
  }
  if (cols.time) l.time = *cols.time;
  if (has_all(t, "ground_force_") && has_all(t, "1_ground_force_")) {
    l.name = "opensim-gait2354";
    l.channels = {opensim_channel("right foot", Foot::right, "ground_force_"),
                  opensim_channel("left foot", Foot::left, "1_ground_force_")};
  } else if (has_all(t, "ground_force_r_") || has_all(t, "ground_force_l_")) {
    l.name = "opensim-r-l";
    if (has_all(t, "ground_force_r_"))
      l.channels.push_back(opensim_channel("right foot", Foot::right, "ground_force_r_"));
    if (has_all(t, "ground_force_l_"))
      l.channels.push_back(opensim_channel("left foot", Foot::left, "ground_force_l_"));
  } else if (has_all(t, "ground_force_1_")) {
    l.name = "opensim-plates";
    for (int i = 1; has_all(t, "ground_force_" + std::to_string(i) + "_"); ++i) {
      const auto k = static_cast<std::size_t>(i - 1);
      l.channels.push_back(opensim_channel("plate " + std::to_string(i),
                                           k < plate_feet.size() ? plate_feet[k] : Foot::unknown,
                                           "ground_force_" + std::to_string(i) + "_"));
    }
  } else if (t.find("fx") >= 0 && t.find("fy") >= 0 && t.find("fz") >= 0) {
    l.name = "csv-zup";
    l.up = UpAxis::z;
    l.channels = {{"force", custom_foot, "fx", "fz", "fy"}};
  } else {
    throw GrfError("GRF file '" + t.path + "' matches no known GRF layout (found columns: " + t.names_joined() +
                   "); name its force columns with --fore-aft-col/--vertical-col/--lateral-col.");
  }
  if (cols.up) l.up = *cols.up;
  require(t, l.time, "--time-col");
  return l;
}

}  // namespace hallux::grf
