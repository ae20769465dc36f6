#pragma once
// Gait parameters from a config file of `key = value` lines ('#' starts a
// comment).  Keys are the GaitParameters field names (first_foot for
// first_side); an unknown key, a value that does not parse, or a value out of
// range throws ConfigError naming the file, the line and the key, so a typo
// never silently walks with the defaults.

#include <istream>
#include <string>
#include <vector>

#include "hallux/planner/gait_parameters.hpp"

namespace hallux::planner {

// Applies the keys found in `in` to `params` (others keep their values) and
// validates the result.  `source` names the input in messages.
void read_config(std::istream& in, const std::string& source, GaitParameters& params);
void read_config_file(const std::string& path, GaitParameters& params);

// Sets one key from its text value (the config reader's and the CLI's common
// path); throws ConfigError for an unknown key or a malformed value.
void set_parameter(GaitParameters& params, const std::string& key, const std::string& value);
// Whether `key` is a gait parameter's name; all the names, sorted.
bool has_parameter(const std::string& key);
std::vector<std::string> parameter_names();

}  // namespace hallux::planner
