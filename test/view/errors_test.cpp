// hallux-view as a user runs it: bad input ends with one line naming the
// problem, exit code 1, and no output file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "hallux/model/robot_model.hpp"
#include "synthetic_log.hpp"

using namespace hallux::view::test;
namespace fs = std::filesystem;

namespace {

const std::string kExe = std::string(HALLUX_BINARY_DIR) + "/bin/hallux-view";

struct Exit {
  int code = -1;
  std::string output;
};

Exit run(const std::string& args) {
  Exit e;
  FILE* p = popen((kExe + " " + args + " 2>&1").c_str(), "r");
  if (!p) return e;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) e.output += buf;
  const int status = pclose(p);
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return e;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
size_t lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::string log_of(const std::string& name, const SyntheticLog& spec) {
  static const hallux::model::RobotModel model = hallux::model::load_urdf(flat_urdf());
  return write_log((temp_dir("error-logs") / (name + ".lcmlog")).string(), model, spec);
}

std::string out_file(const std::string& name) { return (temp_dir("error-out") / name).string(); }

// One line, exit 1, no output (and no temporary) left behind.
void expect_one_line_error(const Exit& e, const std::string& out, const std::string& what) {
  EXPECT_EQ(e.code, 1) << e.output;
  EXPECT_EQ(lines(e.output), 1u) << e.output;
  EXPECT_TRUE(has(e.output, what)) << e.output;
  EXPECT_TRUE(has(e.output, "hallux-view: ")) << e.output;
  EXPECT_FALSE(fs::exists(out)) << out;
  for (const auto& f : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_EQ(f.path().string().find(out + ".tmp"), std::string::npos) << f.path();
}

}  // namespace

TEST(ViewErrors, LogWithoutRobotState) {
  SyntheticLog spec;
  spec.states = false;
  const std::string out = out_file("no-states.html");
  const Exit e = run("--toe " + log_of("no-states", spec) + " --out " + out);
  expect_one_line_error(e, out, "has no ROBOT_STATE messages");
  EXPECT_TRUE(has(e.output, "--toe")) << e.output;
}

TEST(ViewErrors, ModelNotFound) {
  SyntheticLog spec;
  spec.seconds = 0.05;
  spec.model_name = "no_such_robot";
  const std::string out = out_file("no-model.html");
  const Exit e = run("--flat " + log_of("no-model", spec) + " --out " + out);
  expect_one_line_error(e, out, "no URDF for model 'no_such_robot'");
  EXPECT_TRUE(has(e.output, "--model flat=URDF")) << e.output;
  // ... and --model naming a file that is not there.
  const Exit given = run("--flat " + log_of("no-model", spec) + " --model flat=/nonexistent/robot.urdf --out " + out);
  expect_one_line_error(given, out, "/nonexistent/robot.urdf");
}

TEST(ViewErrors, UnwritableOutput) {
  SyntheticLog spec;
  spec.seconds = 0.05;
  const std::string log = log_of("ok", spec);
  const Exit missing_dir = run("--flat " + log + " --out /nonexistent-dir/walks.html");
  EXPECT_EQ(missing_dir.code, 1);
  EXPECT_EQ(lines(missing_dir.output), 1u) << missing_dir.output;
  EXPECT_TRUE(has(missing_dir.output, "cannot write --out '/nonexistent-dir/walks.html'")) << missing_dir.output;
  const std::string dir = temp_dir("error-out").string();
  const Exit is_dir = run("--flat " + log + " --out " + dir);
  EXPECT_EQ(is_dir.code, 1);
  EXPECT_TRUE(has(is_dir.output, "is a directory")) << is_dir.output;
}

TEST(ViewErrors, MissingLogThreeJsAndBadFlags) {
  const std::string out = out_file("missing.html");
  expect_one_line_error(run("--toe /nonexistent/walk.lcmlog --out " + out), out, "'/nonexistent/walk.lcmlog'");
  SyntheticLog spec;
  spec.seconds = 0.05;
  expect_one_line_error(run("--flat " + log_of("three", spec) + " --three-dir /nonexistent --out " + out), out,
                        "libjs-three");
  expect_one_line_error(run("--out " + out), out, "no walk logs given");
  const Exit twice = run("--flat " + log_of("twice", spec) + " flat=" + log_of("twice", spec) + " --out " + out);
  expect_one_line_error(twice, out, "two logs are labelled 'flat'");
}

TEST(ViewErrors, BadFlagsExitTwo) {
  EXPECT_EQ(run("").code, 2);  // --out is required
  EXPECT_EQ(run("--out x.html --rate 0").code, 2);
  EXPECT_EQ(run("--help").code, 0);
}

TEST(ViewErrors, AGoodRunSaysWhatItWrote) {
  SyntheticLog spec;
  spec.seconds = 0.2;
  const std::string out = out_file("good.html");
  const Exit e = run("--flat " + log_of("good", spec) + " --rate 50 --out " + out);
  EXPECT_EQ(e.code, 0) << e.output;
  EXPECT_TRUE(has(e.output, "flat: 11 frames of 201 states")) << e.output;
  EXPECT_TRUE(has(e.output, "wrote " + out)) << e.output;
  EXPECT_TRUE(fs::exists(out));
}
