// What hallux-walk-report writes: the per-tick CSVs, the table files and
// figures that are real plots (PNG of the right size with drawn curves).
#include <gtest/gtest.h>
#include <png.h>

#include <fstream>
#include <sstream>

#include "hallux/walk_report/series_csv.hpp"
#include "hallux/walk_report/walk_plots.hpp"
#include "hallux/walk_report/walk_report.hpp"
#include "test_support.hpp"

using namespace hallux::walk_report;
using namespace hallux::walk_report::test;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

struct Pixels {
  int width = 0, height = 0;
  std::vector<png_byte> rgb;
  bool ok = false;
};

Pixels read_png(const fs::path& p) {
  Pixels px;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, p.c_str())) return px;
  image.format = PNG_FORMAT_RGB;
  px.rgb.resize(PNG_IMAGE_SIZE(image));
  px.ok = png_image_finish_read(&image, nullptr, px.rgb.data(), 0, nullptr) != 0;
  px.width = static_cast<int>(image.width);
  px.height = static_cast<int>(image.height);
  return px;
}

// Pixels within `tol` of colour (r, g, b) in each channel.
long count_near(const Pixels& px, int r, int g, int b, int tol = 30) {
  long n = 0;
  for (std::size_t i = 0; i + 2 < px.rgb.size(); i += 3)
    if (std::abs(px.rgb[i] - r) <= tol && std::abs(px.rgb[i + 1] - g) <= tol && std::abs(px.rgb[i + 2] - b) <= tol) ++n;
  return n;
}

// A drawn plot: the right size, mostly background, and enough of both model
// colours (toe #d62728, flat #1f77b4) and of ink that it is not blank.
void expect_plot(const fs::path& png, bool toe_curve, bool flat_curve) {
  ASSERT_TRUE(fs::exists(png)) << png;
  EXPECT_GT(fs::file_size(png), 20000u) << png;
  const Pixels px = read_png(png);
  ASSERT_TRUE(px.ok) << png << " does not decode as PNG";
  EXPECT_EQ(px.width, 1100);
  EXPECT_EQ(px.height, 850);
  const long total = static_cast<long>(px.width) * px.height;
  const long white = count_near(px, 255, 255, 255, 8);
  EXPECT_GT(white, total / 2) << png;           // a plot, not noise
  EXPECT_LT(white, total - total / 50) << png;  // at least 2 % ink
  if (toe_curve) {
    EXPECT_GT(count_near(px, 0xd6, 0x27, 0x28), 1500) << png << ": toe curve";
  }
  if (flat_curve) {
    EXPECT_GT(count_near(px, 0x1f, 0x77, 0xb4), 1500) << png << ": flat curve";
  }
}

ReportResult report(const std::string& name, bool toe, bool flat) {
  ReportOptions o;
  SyntheticWalk flat_walk;
  flat_walk.toes = false;
  flat_walk.shift = 0.1;  // else the flat curves hide the toe ones
  if (toe) o.toe_log = synthetic_log(name + "_toe", SyntheticWalk{});
  if (flat) o.flat_log = synthetic_log(name + "_flat", flat_walk);
  o.out_dir = (temp_dir(name) / "out").string();
  fs::remove_all(o.out_dir);
  std::ostringstream progress;
  ReportResult r = make_walk_report(o, progress);
  EXPECT_NE(progress.str().find("wrote"), std::string::npos);
  return r;
}

}  // namespace

TEST(WalkOutput, GnuplotHasAPngTerminal) { EXPECT_FALSE(png_terminal().empty()); }

TEST(WalkOutput, BothModelsGiveCsvsFiguresAndTable) {
  const ReportResult r = report("both", true, true);
  const fs::path out = fs::path(r.files.front()).parent_path();
  for (const char* f :
       {"walk-toe.csv", "walk-flat.csv", "fig4.png", "fig5.png", "fig6.png", "report.md", "report.csv", "fig4.gp"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  expect_plot(out / "fig4.png", true, true);
  expect_plot(out / "fig5.png", true, false);  // the flat model has no toe
  expect_plot(out / "fig6.png", true, true);

  const std::string md = read_text(out / "report.md");
  for (const char* s : {"| | toe | flat |", "| outcome | completed | completed |", "distance walked", "2nd knee peak",
                        "toe-off GRF x peak", "energy per metre", "## Definitions", "(fig4.png)"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  const std::string csv = read_text(out / "report.csv");
  std::istringstream lines(csv);
  std::string header, toe, flat;
  std::getline(lines, header);
  std::getline(lines, toe);
  std::getline(lines, flat);
  const std::vector<std::string> h = split(header), a = split(toe);
  ASSERT_EQ(h.size(), a.size());
  auto field = [&](const std::vector<std::string>& row, const std::string& name) {
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return row[i];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(field(a, "model"), "toe");
  EXPECT_EQ(field(split(flat), "model"), "flat");
  EXPECT_EQ(field(a, "outcome"), "completed");
  EXPECT_NEAR(std::stod(field(a, "distance_m")), com_x(kDuration - 1e-3), 1e-6);
  EXPECT_NEAR(std::stod(field(a, "knee_peak2_max_rad")), 0.8, 1e-6);
  EXPECT_NEAR(std::stod(field(a, "toe_off_fz_peak_N")), 1200.0, 0.02 * 1200.0);  // 20 Hz low-passed
}

TEST(WalkOutput, PerTickCsvHasEveryTickAndEmptyToeFieldsOnFlatFeet) {
  const ReportResult r = report("csv", true, true);
  const fs::path out = fs::path(r.files.front()).parent_path();
  for (const char* model : {"toe", "flat"}) {
    std::ifstream f(out / (std::string("walk-") + model + ".csv"));
    std::string line;
    std::getline(f, line);
    const std::vector<std::string> header = split(line);
    EXPECT_EQ(header, series_columns());
    EXPECT_EQ(header.front(), "t");
    long rows = 0;
    std::vector<std::string> row1200;
    while (std::getline(f, line)) {
      if (rows == 1250) row1200 = split(line);
      ++rows;
    }
    EXPECT_EQ(rows, 4000) << model;
    ASSERT_EQ(row1200.size(), header.size());
    const auto col = [&](const char* name) { return row1200[series_column(name) - 1]; };
    EXPECT_NEAR(std::stod(col("t")), 1.25, 1e-9);
    const double shift = std::string(model) == "flat" ? 0.1 : 0.0;
    EXPECT_NEAR(std::stod(col("knee_l")), 0.8 + shift, 1e-9);
    EXPECT_NEAR(std::stod(col("com_z")), com_z(1.25) + 0.1 * shift, 1e-9);
    EXPECT_EQ(col("knee_state_l"), "0");
    EXPECT_EQ(col("plan_support"), "0");
    if (std::string(model) == "flat") {
      EXPECT_EQ(col("toe_l"), "");
      EXPECT_EQ(col("toe_tau_r"), "");
      EXPECT_EQ(col("toe_contact_l"), "0");
    } else {
      EXPECT_NEAR(std::stod(col("toe_tau_l")), -300.0 * std::stod(col("toe_l")), 1e-6);
    }
  }
}

TEST(WalkOutput, FlatOnlySaysWhyThereIsNoFig5) {
  const ReportResult r = report("flat_only", false, true);
  const fs::path out = fs::path(r.files.front()).parent_path();
  EXPECT_FALSE(fs::exists(out / "fig5.png"));
  expect_plot(out / "fig4.png", false, true);
  expect_plot(out / "fig6.png", false, true);
  const std::string md = read_text(out / "report.md");
  EXPECT_NE(md.find("fig5 (toe angle and torque) not drawn"), std::string::npos);
  EXPECT_NE(md.find("| | flat |"), std::string::npos);
}

TEST(WalkOutput, AFallenRunIsMarkedInTheTable) {
  ReportOptions o;
  SyntheticWalk fell;
  fell.fall_at = 2.0;
  o.toe_log = synthetic_log("table_fell", fell);
  o.flat_log = synthetic_log("table_ok", [] {
    SyntheticWalk w;
    w.toes = false;
    return w;
  }());
  o.out_dir = (temp_dir("table_fell") / "out").string();
  o.plots = false;
  std::ostringstream progress;
  make_walk_report(o, progress);
  const std::string md = read_text(fs::path(o.out_dir) / "report.md");
  EXPECT_NE(md.find("| outcome | **fell at t=2.000 s**; numbers up to the unfinished step"), std::string::npos)
      << md.substr(0, 400);
  EXPECT_NE(read_text(fs::path(o.out_dir) / "report.csv").find("toe,"), std::string::npos);
  EXPECT_NE(read_text(fs::path(o.out_dir) / "report.csv").find(",fell,fell at t=2.000 s,"), std::string::npos);
}

TEST(WalkOutput, ExtraRunsAreTableColumnsButNotCurves) {
  ReportOptions o;
  SyntheticWalk soft;
  soft.shift = 0.2;  // knee peaks 0.2 rad higher, GRF z 200 N higher
  o.toe_log = synthetic_log("extra_toe", SyntheticWalk{});
  o.extra.push_back(parse_extra_run("toe-k30=" + synthetic_log("extra_soft", soft)));
  o.out_dir = (temp_dir("extra") / "out").string();
  fs::remove_all(o.out_dir);
  std::ostringstream progress;
  const ReportResult r = make_walk_report(o, progress);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[1].label, "toe-k30");
  const fs::path out = o.out_dir;
  EXPECT_TRUE(fs::exists(out / "walk-toe-k30.csv"));
  const std::string md = read_text(out / "report.md");
  EXPECT_NE(md.find("| | toe | toe-k30 |"), std::string::npos);
  EXPECT_NE(md.find("Further columns"), std::string::npos);
  EXPECT_NEAR(r.runs[1].metrics.knee_peak_max - r.runs[0].metrics.knee_peak_max, 0.2, 1e-6);
  // The figures draw --toe and --flat only: the extra log is not plotted.
  EXPECT_EQ(read_text(out / "fig4.gp").find("toe-k30"), std::string::npos);
}

TEST(WalkOutput, ExtraRunLabelsAreChecked) {
  auto error = [](const std::string& text) {
    try {
      parse_extra_run(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(parse_extra_run("toe-k30=a/b.lcmlog").log, "a/b.lcmlog");
  EXPECT_NE(error("toe-k30").find("expected LABEL=LOG"), std::string::npos);
  EXPECT_NE(error("=x.lcmlog").find("expected LABEL=LOG"), std::string::npos);
  EXPECT_NE(error("a/b=x.lcmlog").find("only letters, digits"), std::string::npos);
  EXPECT_NE(error("flat=x.lcmlog").find("choose another"), std::string::npos);
  ReportOptions o;
  o.toe_log = synthetic_log("extra_twice", SyntheticWalk{});
  o.extra = {{"k1", o.toe_log}, {"k1", o.toe_log}};
  o.out_dir = (temp_dir("extra_twice") / "out").string();
  std::ostringstream progress;
  try {
    make_walk_report(o, progress);
    ADD_FAILURE() << "a repeated label was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("given twice"), std::string::npos) << e.what();
  }
}
