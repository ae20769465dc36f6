#pragma once
// A sweep: models times the grid's axes, each walk with the fixed settings
// (--set) and one value per axis (--grid KEY=V1,V2,...), named after them so
// a walk's files say what it was, and the command that runs it.

#include <string>
#include <vector>

#include "hallux/sweep/sweep_settings.hpp"

namespace hallux::sweep {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

// "KEY=V1,V2,..."; SweepError for an unknown key, an empty or repeated value.
Axis parse_axis(const std::string& text);
// "toe,flat" -> {"toe", "flat"}; SweepError for an empty or repeated name,
// or one that is not flat, toe or a URDF file.
std::vector<std::string> parse_models(const std::string& text);

struct WalkSpec {
  int index = 0;  // position in the sweep (results.csv's row order)
  std::string model;
  std::vector<Setting> fixed;  // every walk's
  std::vector<Setting> axes;   // this walk's value of each axis, in axis order
  // File name: the model, then key=value per axis ("toe-step_length=0.6-toe_stiffness=30";
  // characters other than letters, digits and . _ + - = become '_').
  std::string name() const;
  std::vector<Setting> settings() const;  // fixed, then axes
};

// Every model with every combination of axis values (the last axis varies
// fastest), each checked by walk_options().  SweepError for a bad setting or
// two walks that would share a name.
std::vector<WalkSpec> expand(const std::vector<std::string>& models, const std::vector<Axis>& axes,
                             const std::vector<Setting>& fixed);

// hallux-sweep-walk's arguments for one walk (without the program).
std::vector<std::string> walk_arguments(const std::string& out_dir, const WalkSpec& w, bool keep_lcm_log);
// The same as one line of shell: each word quoted if it needs it.
std::string shell_line(const std::vector<std::string>& words);

}  // namespace hallux::sweep
