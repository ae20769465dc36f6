// Result files, the sweep list, results.csv and the heatmaps, from records
// made here (no walks run).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hallux/sweep/sweep_collect.hpp"
#include "hallux/walk_report/walk_plots.hpp"

using namespace hallux::sweep;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  struct Root {
    fs::path path = fs::temp_directory_path() / ("hallux-sweep-test-" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      if (!std::getenv("HALLUX_KEEP_TEST_FILES")) fs::remove_all(path, ec);
    }
  };
  static const Root root;
  const fs::path dir = root.path / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "walks");
  return dir;
}

// A record of walk `w` whose metrics are all `base` + its index (outcome and
// message text).
WalkRecord record_of(const WalkSpec& w, double base) {
  WalkRecord r;
  r.walk = w;
  for (const MetricInfo& m : metric_list()) {
    const std::string name = m.name;
    if (name == "outcome")
      r.values.push_back(w.index % 2 ? "fell" : "completed");
    else if (name == "completed")
      r.values.push_back(w.index % 2 ? "0" : "1");
    else if (name == "fall_time")
      r.values.push_back(w.index % 2 ? "3.25" : "");
    else if (name == "message")
      r.values.push_back("a message, with \"quotes\"");
    else if (name == "toe_stiffness_estimate" && w.model == "flat")
      r.values.push_back("");
    else
      r.values.push_back(std::to_string(base + w.index));
  }
  return r;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

const std::vector<WalkSpec> kWalks =
    expand({"toe", "flat"}, {parse_axis("step_length=0.4,0.6"), parse_axis("toe_stiffness=30,300")}, {{"steps", "2"}});

}  // namespace

TEST(Record, WritesAndReadsBack) {
  const fs::path dir = temp_dir("roundtrip");
  const WalkRecord r = record_of(kWalks[5], 10.0);
  write_record(r, result_path(dir.string(), r.walk.name()));
  EXPECT_FALSE(fs::exists(result_path(dir.string(), r.walk.name()) + ".tmp"));
  const WalkRecord back = read_record(result_path(dir.string(), r.walk.name()));
  EXPECT_EQ(back.walk.index, 5);
  EXPECT_EQ(back.walk.model, "flat");
  EXPECT_EQ(back.walk.name(), r.walk.name());
  EXPECT_EQ(back.walk.fixed, r.walk.fixed);
  EXPECT_EQ(back.walk.axes, r.walk.axes);
  EXPECT_EQ(back.values, r.values);
  EXPECT_DOUBLE_EQ(back.number("distance"), 15.0);
  EXPECT_TRUE(std::isnan(back.number("toe_stiffness_estimate")));
}

TEST(Record, BadFilesNameTheirLine) {
  const fs::path dir = temp_dir("bad");
  const std::string path = (dir / "walks" / "x.result").string();
  std::ofstream(path) << "hello\n";
  EXPECT_NE(error_of([&] { read_record(path); }).find("x.result:1: not a hallux-sweep-walk result"), std::string::npos);
  const WalkRecord r = record_of(kWalks[0], 1.0);
  write_record(r, path);
  std::string text = read(path);
  text.replace(text.find("distance = "), 11, "distnce = ");
  std::ofstream(path) << text;
  EXPECT_NE(error_of([&] { read_record(path); }).find("unknown key 'distnce'"), std::string::npos);
  EXPECT_NE(error_of([&] { read_records(temp_dir("empty").string()); }).find("no walk results"), std::string::npos);
  EXPECT_NE(error_of([&] { read_records("/nonexistent-sweep"); }).find("has no walks/ directory"), std::string::npos);
}

TEST(Record, ResultsCsvHasOneRowPerWalkInSweepOrder) {
  const fs::path dir = temp_dir("csv");
  // Written out of order, plus a half-written one that must not count.
  for (int i : {3, 0, 7, 1, 2, 6, 4, 5})
    write_record(record_of(kWalks[i], 0.0), result_path(dir.string(), kWalks[i].name()));
  std::ofstream(result_path(dir.string(), "toe-half") + ".tmp") << "# hallux-sweep-walk result\n";
  const std::vector<WalkRecord> records = read_records(dir.string());
  ASSERT_EQ(records.size(), 8u);
  write_results_csv((dir / "results.csv").string(), records);
  std::istringstream csv(read(dir / "results.csv"));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("name,model,steps,step_length,toe_stiffness,outcome,completed,", 0), 0u) << header;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(std::getline(csv, row));
    EXPECT_EQ(row.rfind(kWalks[i].name() + "," + kWalks[i].model + ",2,", 0), 0u) << row;
    EXPECT_NE(row.find("\"a message, with \"\"quotes\"\"\""), std::string::npos) << row;
  }
  EXPECT_FALSE(std::getline(csv, row));
}

TEST(Record, SweepListGuardsResumeAndNamesMissingWalks) {
  const fs::path dir = temp_dir("list");
  write_sweep_list(dir.string(), kWalks, "0123456789abcdef");
  write_sweep_list(dir.string(), kWalks, "0123456789abcdef");  // the same sweep again: a resume
  const std::vector<WalkSpec> other = expand(
      {"toe", "flat"}, {parse_axis("step_length=0.4,0.6"), parse_axis("toe_stiffness=30,300")}, {{"steps", "3"}});
  EXPECT_NE(error_of([&] { write_sweep_list(dir.string(), other, "0123456789abcdef"); }).find("holds another sweep"),
            std::string::npos);
  // The same walks by another build: their results would mix two builds' outcomes.
  const std::string rebuilt = error_of([&] { write_sweep_list(dir.string(), kWalks, "fedcba9876543210"); });
  EXPECT_NE(rebuilt.find("another build of hallux-sweep-walk (fingerprint 0123456789abcdef, this one "
                         "fedcba9876543210)"),
            std::string::npos)
      << rebuilt;
  std::vector<WalkRecord> some;
  for (int i : {0, 1, 2, 4, 5, 6}) some.push_back(record_of(kWalks[i], 0.0));
  EXPECT_EQ(missing_walks(dir.string(), some), (std::vector<std::string>{kWalks[3].name(), kWalks[7].name()}));
}

TEST(Record, BuildFingerprintTellsFilesApart) {
  const fs::path dir = temp_dir("fingerprint");
  const fs::path a = dir / "a", b = dir / "b", c = dir / "c";
  std::ofstream(a) << std::string(100000, 'x');
  std::ofstream(b) << std::string(100000, 'x');
  std::ofstream(c) << std::string(99999, 'x') << 'y';
  EXPECT_EQ(build_fingerprint(a.string()), build_fingerprint(b.string()));
  EXPECT_NE(build_fingerprint(a.string()), build_fingerprint(c.string()));
  EXPECT_EQ(build_fingerprint(a.string()).size(), 16u);
  EXPECT_NE(error_of([&] { build_fingerprint((dir / "missing").string()); }).find("cannot read"), std::string::npos);
}

TEST(Record, HeatmapsPutTheModelsSideBySide) {
  const std::string terminal = hallux::walk_report::png_terminal();
  if (terminal.empty()) GTEST_SKIP() << "gnuplot with a PNG terminal is not installed";
  const fs::path dir = temp_dir("heatmaps");
  std::vector<WalkRecord> records;
  for (const WalkSpec& w : kWalks) records.push_back(record_of(w, 1.0));
  const HeatmapResult h = write_heatmaps(dir.string(), records, terminal);
  EXPECT_GE(h.figures.size(), 10u);
  for (const std::string& f : h.figures) EXPECT_GT(fs::file_size(f), 2000u) << f;
  ASSERT_TRUE(fs::exists(dir / "heatmap-distance.dat"));
  // Two blocks, toe then flat, four cells each on the step_length x toe_stiffness grid.
  const std::string dat = read(dir / "heatmap-distance.dat");
  EXPECT_EQ(dat.find("# toe"), 0u);
  const size_t flat = dat.find("# flat");
  ASSERT_NE(flat, std::string::npos);
  EXPECT_NE(dat.find("0 0 1 "), std::string::npos);        // toe, 0.4, 30: index 0
  EXPECT_NE(dat.find("1 1 8 ", flat), std::string::npos);  // flat, 0.6, 300: index 7, value 1 + 7
  const std::string gp = read(dir / "heatmap-distance.gp");
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos);
}
