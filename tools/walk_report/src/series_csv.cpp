#include "hallux/walk_report/series_csv.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>

namespace hallux::walk_report {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string integer(long long v) { return std::to_string(v); }

struct Column {
  const char* name;
  std::function<std::string(const Sample&)> value;
};

// The single list of columns: header and rows come from it, so they cannot
// disagree.
const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"t", [](const Sample& s) { return number(s.t); }},
      {"tick", [](const Sample& s) { return integer(s.tick); }},
      {"com_x", [](const Sample& s) { return number(s.com[0]); }},
      {"com_y", [](const Sample& s) { return number(s.com[1]); }},
      {"com_z", [](const Sample& s) { return number(s.com[2]); }},
      {"pelvis_x", [](const Sample& s) { return number(s.pelvis_x); }},
      {"pelvis_z", [](const Sample& s) { return number(s.pelvis_z); }},
      {"knee_l", [](const Sample& s) { return number(s.knee[0]); }},
      {"knee_r", [](const Sample& s) { return number(s.knee[1]); }},
      {"knee_state_l", [](const Sample& s) { return s.has_command ? integer(s.knee_state[0]) : ""; }},
      {"knee_state_r", [](const Sample& s) { return s.has_command ? integer(s.knee_state[1]) : ""; }},
      {"toe_l", [](const Sample& s) { return number(s.toe[0]); }},
      {"toe_r", [](const Sample& s) { return number(s.toe[1]); }},
      {"toe_tau_l", [](const Sample& s) { return number(s.toe_tau[0]); }},
      {"toe_tau_r", [](const Sample& s) { return number(s.toe_tau[1]); }},
      {"grf_l_x", [](const Sample& s) { return number(s.grf_x[0]); }},
      {"grf_l_z", [](const Sample& s) { return number(s.grf_z[0]); }},
      {"grf_r_x", [](const Sample& s) { return number(s.grf_x[1]); }},
      {"grf_r_z", [](const Sample& s) { return number(s.grf_z[1]); }},
      {"cop_l_x", [](const Sample& s) { return std::isnan(s.cop_x[0]) ? "" : number(s.cop_x[0]); }},
      {"cop_r_x", [](const Sample& s) { return std::isnan(s.cop_x[1]) ? "" : number(s.cop_x[1]); }},
      {"foot_contact_l", [](const Sample& s) { return integer(s.foot_contact[0]); }},
      {"toe_contact_l", [](const Sample& s) { return integer(s.toe_contact[0]); }},
      {"foot_contact_r", [](const Sample& s) { return integer(s.foot_contact[1]); }},
      {"toe_contact_r", [](const Sample& s) { return integer(s.toe_contact[1]); }},
      {"plan_support", [](const Sample& s) { return s.has_plan ? integer(s.support) : ""; }},
      {"plan_toe_off_l", [](const Sample& s) { return s.has_plan ? integer(s.plan_toe_off[0]) : ""; }},
      {"plan_toe_off_r", [](const Sample& s) { return s.has_plan ? integer(s.plan_toe_off[1]) : ""; }},
      {"power_pos", [](const Sample& s) { return number(s.positive_power); }},
  };
  return c;
}

}  // namespace

std::vector<std::string> series_columns() {
  std::vector<std::string> names;
  for (const Column& c : columns()) names.emplace_back(c.name);
  return names;
}

int series_column(const std::string& name) {
  const std::vector<Column>& c = columns();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (name == c[i].name) return static_cast<int>(i) + 1;
  throw std::logic_error("walk CSV has no column '" + name + "'");
}

void write_series_csv(const std::string& path, const WalkSeries& w) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "': check that the directory is writable");
  const std::vector<Column>& c = columns();
  for (std::size_t i = 0; i < c.size(); ++i) out << (i ? "," : "") << c[i].name;
  out << '\n';
  std::string row;
  for (const Sample& s : w.samples) {
    row.clear();
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (i) row += ',';
      row += c[i].value(s);
    }
    out << row << '\n';
  }
  if (!out) throw std::runtime_error("writing '" + path + "' failed (disk full?)");
}

}  // namespace hallux::walk_report
