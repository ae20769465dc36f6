// Mutated GRF files (1000 .mot, deterministic seed) through the GRF reader
// (hallux-grf-profile, hallux-fit-toe): a file loads with finite values
// only, or is refused with one message naming the file; a NaN or infinite
// sample is refused naming its line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "grf/error.hpp"
#include "grf/load.hpp"
#include "mutator.hpp"
#include "synthetic_files.hpp"

namespace hallux {
namespace {

constexpr int kFiles = 1000;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> cells_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> cells;
  for (std::string c; in >> c;) cells.push_back(c);
  return cells;
}

TEST(MotFuzz, ReaderRefusesBadSamplesByLineAndNeverCrashes) {
  grf::test::Synthetic s;
  s.rate_hz = 200.0;
  s.length_s = 1.5;
  s.stances = {{0.4, 0.6, 1.2, 0.2}};
  const std::string seed_path = grf::test::write_mot("fuzz_seed.mot", s);
  const std::vector<std::string> seed = lines_of(seed_path);
  size_t first_row = 0;
  while (first_row < seed.size() && seed[first_row] != "endheader") ++first_row;
  first_row += 2;  // the column names, then the first sample
  ASSERT_LT(first_row + 100, seed.size());
  grf::GrfOptions o;
  o.body_mass_kg = 70.0;
  ASSERT_NO_THROW(grf::load_grf(seed_path, o));

  test::Mutator m(31);
  static const char* bad[] = {"nan", "NaN", "-nan", "inf", "-inf", "infinity"};
  int refused = 0, by_line = 0;
  for (int i = 0; i < kFiles; ++i) {
    std::vector<std::string> lines = seed;
    size_t poisoned_line = 0;  // 1-based; 0: none
    std::string text;
    switch (m.below(4)) {
      case 0: {  // one non-finite sample
        const size_t row = first_row + m.below(lines.size() - first_row);
        std::vector<std::string> cells = cells_of(lines[row]);
        cells[m.below(cells.size())] = bad[m.below(std::size(bad))];
        std::string joined;
        for (const std::string& c : cells) joined += (joined.empty() ? "" : "\t") + c;
        lines[row] = joined;
        poisoned_line = row + 1;
        break;
      }
      case 1:  // a line lost or repeated
        if (m.chance(0.5))
          lines.erase(lines.begin() + static_cast<long>(first_row + m.below(lines.size() - first_row)));
        else
          lines.insert(lines.begin() + static_cast<long>(first_row + 1), lines[first_row + 1]);
        break;
      default: break;
    }
    for (const std::string& l : lines) text += l + "\n";
    std::vector<uint8_t> bytes(text.begin(), text.end());
    if (poisoned_line == 0) bytes = m.mutate(bytes);  // bytes anywhere, or a cut
    const std::string path =
        grf::test::write_text("fuzz_" + std::to_string(i % 8) + ".mot", std::string(bytes.begin(), bytes.end()));
    try {
      const grf::GrfTrial t = grf::load_grf(path, o);
      for (const grf::Stance& st : t.stances)
        for (const std::vector<double>* v : {&st.vertical, &st.fore_aft})
          for (double x : *v) ASSERT_TRUE(std::isfinite(x)) << "file " << i << " loaded a non-finite value";
      EXPECT_EQ(poisoned_line, 0u) << "file " << i << ": a non-finite sample on line " << poisoned_line << " was taken";
    } catch (const grf::GrfError& e) {
      ++refused;
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      if (poisoned_line > 0) {
        EXPECT_NE(what.find("line " + std::to_string(poisoned_line) + " "), std::string::npos) << what;
        ++by_line;
      }
    }
  }
  EXPECT_GT(by_line, kFiles / 6);
  EXPECT_GT(refused, by_line);
}

}  // namespace
}  // namespace hallux
