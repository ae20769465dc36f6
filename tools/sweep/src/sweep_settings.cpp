#include "hallux/sweep/sweep_settings.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "hallux/controller/parameter_table.hpp"
#include "hallux/planner/config_file.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace hallux::sweep {
namespace {

const char* const kOwnKeys[] = {"toe_stiffness",  "toe_damping", "friction",      "push_force",
                                "push_direction", "push_time",   "push_duration", "step_height",
                                "step_x",         "terrain",     "duration",      "settle_time"};

bool own_key(const std::string& key) {
  for (const char* k : kOwnKeys)
    if (key == k) return true;
  return false;
}

bool controller_key(const std::string& key) {
  controller::ControllerParameters p;
  const controller::ParameterTable table(p);
  for (const auto& e : table.entries())
    if (e.key == key) return true;
  return false;
}

double number(const Setting& s) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.second.c_str(), &end);
  if (s.second.empty() || end != s.second.c_str() + s.second.size() || errno != 0 || !std::isfinite(v))
    throw SweepError(s.first + "=" + s.second + ": '" + s.second + "' is not a finite number");
  return v;
}

// Where a key goes: a name without its gait./controller. prefix.
enum class Kind { Own, Gait, Controller };
Kind kind_of(const std::string& key, std::string* name) {
  *name = key;
  if (own_key(key)) return Kind::Own;
  if (key.rfind("gait.", 0) == 0 && planner::has_parameter(key.substr(5))) {
    *name = key.substr(5);
    return Kind::Gait;
  }
  if (key.rfind("controller.", 0) == 0 && controller_key(key.substr(11))) {
    *name = key.substr(11);
    return Kind::Controller;
  }
  if (planner::has_parameter(key)) return Kind::Gait;
  if (controller_key(key)) return Kind::Controller;
  std::string own, gait;
  for (const char* k : kOwnKeys) own += (own.empty() ? "" : ", ") + std::string(k);
  for (const std::string& k : planner::parameter_names()) gait += (gait.empty() ? "" : ", ") + k;
  throw SweepError("unknown key '" + key + "': give one of " + own + "; a gait key (" + gait +
                   "); or a controller parameter (hallux-walk --controller-params lists them)");
}

}  // namespace

void check_key(const std::string& key) {
  std::string name;
  kind_of(key, &name);
}

Setting parse_setting(const std::string& text, const std::string& option) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SweepError(option + " '" + text + "': expected KEY=VALUE");
  Setting s{text.substr(0, eq), text.substr(eq + 1)};
  check_key(s.first);
  return s;
}

walk::WalkOptions walk_options(const std::string& model, const std::vector<Setting>& settings) {
  walk::WalkOptions o;
  o.model = model;
  controller::ParameterTable table(o.controller);
  struct {
    double force = 0.0, direction = 0.0, time = 4.0, duration = 0.2;
  } push;
  double step_height = 0.0, step_x = 1.25;
  std::string terrain_spec;
  // Which keys were given: a push's direction or time without push_force, or
  // step_x without step_height, would change nothing and is an error.
  std::set<std::string> given;
  for (const Setting& s : settings) {
    std::string name;
    try {
      const Kind kind = kind_of(s.first, &name);
      if (kind == Kind::Own) given.insert(name);
      switch (kind) {
        case Kind::Gait: planner::set_parameter(o.gait, name, s.second); break;
        case Kind::Controller: table.set(name, s.second); break;
        case Kind::Own:
          if (name == "terrain")
            terrain_spec = s.second;
          else {
            const double v = number(s);
            if (name == "toe_stiffness")
              o.plant.toe_stiffness = v;
            else if (name == "toe_damping")
              o.plant.toe_damping = v;
            else if (name == "friction")
              o.plant.contact.static_friction = v;
            else if (name == "push_force")
              push.force = v;
            else if (name == "push_direction")
              push.direction = v;
            else if (name == "push_time")
              push.time = v;
            else if (name == "push_duration")
              push.duration = v;
            else if (name == "step_height")
              step_height = v;
            else if (name == "step_x")
              step_x = v;
            else if (name == "duration")
              o.duration = v;
            else if (name == "settle_time")
              o.settle_time = v;
          }
          break;
      }
    } catch (const SweepError&) {
      throw;
    } catch (const std::exception& e) {
      throw SweepError(s.first + "=" + s.second + ": " + e.what());
    }
  }
  try {
    o.gait.validate();
  } catch (const std::exception& e) {
    throw SweepError(e.what());
  }
  if (!(o.plant.toe_stiffness >= 0.0) || !(o.plant.toe_damping >= 0.0) || !(o.plant.contact.static_friction > 0.0))
    throw SweepError("toe_stiffness and toe_damping must be >= 0 and friction > 0");
  for (const char* key : {"push_direction", "push_time", "push_duration"})
    if (given.count(key) && !given.count("push_force"))
      throw SweepError(std::string(key) + " without push_force: give push_force too (N; 0 for no push)");
  if (given.count("step_x") && !given.count("step_height"))
    throw SweepError("step_x without step_height: give step_height too (m; 0 for flat ground)");
  if (push.force != 0.0) {
    if (!(push.time >= 0.0) || !(push.duration > 0.0))
      throw SweepError("push_time must be >= 0 s and push_duration > 0 s");
    plant::ScheduledPush p;
    p.time = push.time;
    p.duration = push.duration;
    const double a = push.direction * M_PI / 180.0;
    p.force = Eigen::Vector3d(push.force * std::cos(a), push.force * std::sin(a), 0.0);
    o.pushes.push_back(p);
  }
  try {
    if (!terrain_spec.empty() && step_height != 0.0) throw SweepError("give either terrain or step_height, not both");
    if (!terrain_spec.empty()) o.plant.terrain = terrain::parse_terrain(terrain_spec);
    if (step_height != 0.0) {
      char spec[64];
      std::snprintf(spec, sizeof spec, "step:%g:%g", step_x, step_height);
      o.plant.terrain = terrain::step_terrain(step_x, step_height, spec);
    }
  } catch (const terrain::TerrainError& e) {
    throw SweepError(e.what());
  }
  return o;
}

}  // namespace hallux::sweep
