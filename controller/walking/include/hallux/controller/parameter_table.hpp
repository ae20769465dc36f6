#pragma once
// Names for every field of ControllerParameters, so that a config file, a
// command-line override and the printed defaults all mean the same thing.
// Keys are `name` or `section.name` (e.g. `walking.k_icp`, `knee.weight`).
// A config file holds `key = value` lines, `#` comments and `[section]`
// headers that prefix the keys after them:
//
//   [walking]
//   k_icp = 2.6        # same as walking.k_icp = 2.6
//
// Every value is checked (a number, finite, within the parameter's range);
// errors name the key, and in files the file and line.

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hallux/controller/controller_parameters.hpp"

namespace hallux::controller {

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParameterTable {
 public:
  enum class Type { Real, Integer, Boolean, Text };
  struct Entry {
    std::string key;
    Type type = Type::Real;
    void* field = nullptr;
    double lower = 0.0, upper = 0.0;  // allowed range of a number (inclusive)
    std::string unit, help;
  };

  // Binds to `parameters`: set() and read_file() write into it.
  explicit ParameterTable(ControllerParameters& parameters);

  void set(const std::string& key, const std::string& value);
  // "KEY=VALUE", as the command line passes it.
  void set_assignment(const std::string& key_value);
  void read_file(const std::string& path);
  // Every parameter with its current value, as a config file with comments.
  void write(std::ostream& out) const;

  const std::vector<Entry>& entries() const { return entries_; }
  std::string value_text(const Entry& e) const;

 private:
  const Entry& find(const std::string& key) const;
  std::vector<Entry> entries_;
};

}  // namespace hallux::controller
