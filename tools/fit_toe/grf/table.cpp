// Hand-written reader, on purpose: the two Debian CSV libraries do not fit.
// libfccp-dev (fast-cpp-csv-parser) needs the column count at compile time,
// and libcsv-dev is a quoting-aware C callback API for comma files; neither
// reads OpenSim storage files (free text header up to `endheader`, then
// tab/space separated columns).  Both formats here are plain numeric tables,
// so a line splitter plus strtod is all that is needed.
#include "grf/table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "grf/error.hpp"

namespace hallux::grf {
namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n\"'";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

// OpenSim files separate by tabs and/or runs of spaces; CSV by commas (empty
// trailing cells from spreadsheet exports are dropped).
std::vector<std::string> split(const std::string& line, bool whitespace) {
  std::vector<std::string> out;
  if (whitespace) {
    std::istringstream in(line);
    std::string cell;
    while (in >> cell) out.push_back(cell);
  } else {
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) out.push_back(trim(cell));
    while (!out.empty() && out.back().empty()) out.pop_back();
  }
  return out;
}

bool blank(const std::string& line) { return trim(line).empty(); }

}  // namespace

int Table::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string Table::names_joined() const {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

Table read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw GrfError("cannot open GRF file '" + path + "': it does not exist or is not readable; check the path.");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);

  Table t;
  t.path = path;
  std::size_t i = 0;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (trim(lines[k]) == "endheader") {
      t.opensim = true;
      t.header.assign(lines.begin(), lines.begin() + static_cast<long>(k));
      i = k + 1;
      break;
    }
  if (!t.opensim)
    for (; i < lines.size() && (blank(lines[i]) || trim(lines[i]).front() == '#'); ++i)
      if (!blank(lines[i])) t.header.push_back(lines[i]);
  while (i < lines.size() && blank(lines[i])) ++i;
  if (i >= lines.size())
    throw GrfError("GRF file '" + path +
                   "' has no column-name row; a .mot needs one after `endheader`, a CSV as its "
                   "first non-comment line.");

  // A .mot is whitespace separated; a CSV row with commas is comma separated.
  const bool ws = t.opensim || lines[i].find(',') == std::string::npos;
  for (const auto& n : split(lines[i], ws)) t.names.push_back(trim(n));
  t.columns.assign(t.names.size(), {});
  for (++i; i < lines.size(); ++i) {
    if (blank(lines[i])) continue;
    const auto cells = split(lines[i], ws);
    if (cells.size() < t.names.size())
      throw GrfError("GRF file '" + path + "' line " + std::to_string(i + 1) + " has " + std::to_string(cells.size()) +
                     " cells for " + std::to_string(t.names.size()) + " columns; repair or truncate the file.");
    for (std::size_t c = 0; c < t.names.size(); ++c) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (end == cells[c].c_str() || *end != '\0' || errno == ERANGE)
        throw GrfError("GRF file '" + path + "' line " + std::to_string(i + 1) + " column '" + t.names[c] +
                       "' holds '" + cells[c] + "', not a number; only numeric rows may follow the column names.");
      if (!std::isfinite(v))
        throw GrfError("GRF file '" + path + "' line " + std::to_string(i + 1) + " column '" + t.names[c] +
                       "' holds '" + cells[c] +
                       "', not a finite number; repair the sample (a gap in the recording?) or drop the row.");
      t.columns[c].push_back(v);
    }
  }
  return t;
}

}  // namespace hallux::grf
