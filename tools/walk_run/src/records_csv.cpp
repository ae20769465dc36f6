#include "hallux/walk/records_csv.hpp"

#include <fstream>
#include <stdexcept>

namespace hallux::walk {

void write_records_csv(const std::vector<TickRecord>& records, std::ostream& out) {
  out << "tick,t,support,pelvis_z";
  for (const char* side : {"left", "right"}) {
    out << ',' << side << "_foot_contact," << side << "_toe_contact";
    for (const char* part : {"foot", "toe"})
      for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) out << ',' << side << '_' << part << '_' << c;
  }
  out << '\n';
  out.precision(9);
  for (const TickRecord& r : records) {
    out << r.tick << ',' << r.t << ',' << r.support << ',' << r.pelvis_z;
    for (int side = 0; side < 2; ++side) {
      out << ',' << r.foot_contact[side] << ',' << r.toe_contact[side];
      for (int i = 0; i < 6; ++i) out << ',' << r.foot[side][i];
      for (int i = 0; i < 6; ++i) out << ',' << r.toe[side][i];
    }
    out << '\n';
  }
}

void write_records_csv_file(const std::vector<TickRecord>& records, const std::string& path) {
  std::ofstream out(path);
  if (out) write_records_csv(records, out);
  if (!out) throw std::runtime_error("cannot write '" + path + "': check the directory");
}

}  // namespace hallux::walk
