#pragma once
// A numeric table read from an OpenSim storage (.mot/.sto) or a CSV file.
#include <cstddef>
#include <string>
#include <vector>

namespace hallux::grf {

struct Table {
  std::string path;
  bool opensim = false;                      // true: had an `endheader` line
  std::vector<std::string> header;           // .mot lines before endheader, or CSV '#' lines
  std::vector<std::string> names;            // column labels, in file order
  std::vector<std::vector<double>> columns;  // column-major, columns[i].size() == rows()

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // Index of the column with exactly this label, or -1.
  int find(const std::string& name) const;
  // "time, ground_force_vx, ..." for error messages.
  std::string names_joined() const;
};

// Throws GrfError if the file is missing, has no column row, or holds a
// non-numeric cell or a short row.
Table read_table(const std::string& path);

}  // namespace hallux::grf
