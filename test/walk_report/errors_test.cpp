// Bad input ends with one line naming the problem and exit code 1, both
// from the library and from the real executable.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "hallux/walk_report/walk_report.hpp"
#include "test_support.hpp"

using namespace hallux::walk_report;
using namespace hallux::walk_report::test;

namespace {

const std::string kExe = std::string(HALLUX_BINARY_DIR) + "/bin/hallux-walk-report";

struct Exit {
  int code = -1;
  std::string output;
};

Exit run_exe(const std::string& args) {
  Exit e;
  FILE* p = popen((kExe + " " + args + " 2>&1").c_str(), "r");
  if (!p) return e;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) e.output += buf;
  const int status = pclose(p);
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return e;
}

std::string error_of(ReportOptions o) {
  o.out_dir = (temp_dir("errors") / "out").string();
  o.plots = false;
  std::ostringstream progress;
  try {
    make_walk_report(o, progress);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The output's last line, which must be the only error line.
std::string last_line(const std::string& s) {
  std::string t = s;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') == std::string::npos ? 0 : t.rfind('\n') + 1);
}

}  // namespace

TEST(WalkErrors, MissingFile) {
  ReportOptions o;
  o.toe_log = "/nonexistent/toe.lcmlog";
  EXPECT_EQ(error_of(o), "--toe: cannot read '/nonexistent/toe.lcmlog': no such file");
  const Exit e = run_exe("--flat /nonexistent/flat.lcmlog --out " + (temp_dir("errors") / "exe").string());
  EXPECT_EQ(e.code, 1);
  EXPECT_EQ(e.output, "hallux-walk-report: --flat: cannot read '/nonexistent/flat.lcmlog': no such file\n");
}

TEST(WalkErrors, NoLogGiven) {
  EXPECT_TRUE(has(error_of(ReportOptions{}), "pass --toe LOG and/or --flat LOG"));
  const Exit e = run_exe("--out " + (temp_dir("errors") / "exe").string());
  EXPECT_EQ(e.code, 1);
}

TEST(WalkErrors, LogWithoutRobotState) {
  SyntheticWalk walk;
  walk.states = false;
  ReportOptions o;
  o.toe_log = synthetic_log("no_states", walk);
  EXPECT_TRUE(has(error_of(o), "has no ROBOT_STATE messages")) << error_of(o);
  const Exit e = run_exe("--toe " + o.toe_log + " --no-plots --out " + (temp_dir("errors") / "exe").string());
  EXPECT_EQ(e.code, 1);
  EXPECT_TRUE(has(last_line(e.output), "hallux-walk-report: '" + o.toe_log + "' has no ROBOT_STATE")) << e.output;
}

TEST(WalkErrors, NotAnLcmLog) {
  const std::string path = (temp_dir("errors") / "not_a_log.txt").string();
  {
    std::ofstream f(path);
    f << "this is not an LCM log\n";
  }
  ReportOptions o;
  o.flat_log = path;
  EXPECT_TRUE(has(error_of(o), "no ROBOT_STATE messages (0 LCM events)")) << error_of(o);
}

TEST(WalkErrors, ModelWithoutKneeJoints) {
  SyntheticWalk walk;
  walk.knees = false;
  ReportOptions o;
  o.flat_log = synthetic_log("no_knees", walk);
  EXPECT_TRUE(has(error_of(o), "has no knee joints l_leg_kny/r_leg_kny")) << error_of(o);
  const Exit e = run_exe("--flat " + o.flat_log + " --no-plots --out " + (temp_dir("errors") / "exe").string());
  EXPECT_EQ(e.code, 1);
  EXPECT_TRUE(has(last_line(e.output), "no knee joints")) << e.output;
}

TEST(WalkErrors, HelpNamesTheOptions) {
  const Exit e = run_exe("--help");
  EXPECT_EQ(e.code, 0);
  for (const char* o : {"--toe", "--flat", "--out", "--contact-hold", "--toe-off-fraction", "--no-plots"})
    EXPECT_TRUE(has(e.output, o)) << o;
}
