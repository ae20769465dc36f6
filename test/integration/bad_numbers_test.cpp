// Every number is checked where it enters: on a program's command line, in
// a config file, in a GRF file.  NaN, inf, a negative or zero value where it
// means nothing, a step too small to end, a value out of range: one line
// naming the option (or file and line) and exit code 1, never a default put
// in its place, never a run that does not end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace hallux {
namespace {

namespace fs = std::filesystem;

std::pair<int, std::string> run(const std::string& cmd) {
  std::string out;
  FILE* pipe = ::popen(("timeout 20 " + cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int rc = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

std::string bin(const std::string& program) { return std::string(HALLUX_BINARY_DIR) + "/bin/" + program + " "; }

struct Case {
  std::string command;   // program and arguments
  std::string expected;  // a piece of the one error line
};

void expect_refused(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    const auto [rc, out] = run(c.command);
    EXPECT_EQ(rc, 1) << c.command << "\n" << out;
    EXPECT_NE(out.find(c.expected), std::string::npos) << c.command << ": no '" << c.expected << "' in\n" << out;
  }
}

TEST(BadNumbers, PlantRefusesThemOnItsCommandLine) {
  const std::string plant = bin("hallux-plant") + "--lcm-url memq:// ";
  expect_refused({
      {plant + "--toe-stiffness nan", "--toe-stiffness: 'nan' is not a finite number"},
      {plant + "--toe-stiffness inf", "--toe-stiffness: 'inf' is not a finite number"},
      {plant + "--toe-stiffness -1", "--toe-stiffness: '-1' is not a number >= 0"},
      {plant + "--toe-damping nan", "--toe-damping"},
      {plant + "--tangential-stiffness nan", "--tangential-stiffness"},
      {plant + "--peer-timeout nan", "--peer-timeout"},
      {plant + "--duration -1", "--duration: '-1' is not a number >= 0"},
      {plant + "--duration nan", "--duration"},
      {plant + "--integrator-step 2", "--integrator-step: '2' is not 0 or a number in [1e-05, 0.001]"},
      {plant + "--integrator-step inf", "--integrator-step"},
      {plant + "--integrator-step 1e-9", "--integrator-step"},
      {plant + "--integrator-step -1", "--integrator-step"},
      {plant + "--state-every 0", "--state-every"},
      {plant + "--resend-after 0", "--resend-after"},
      {plant + "--effort-scale 0", "--effort-scale"},
      {plant + "--push 1:nan,0,0:0.1", "push '1:nan,0,0:0.1': the force and the point must be finite"},
      {plant + "--push 1:100,0,0:inf", "the duration must be > 0 and at most 10 s"},
  });
}

TEST(BadNumbers, WalkRefusesThemOnItsCommandLineAndInGaitValues) {
  const std::string walk = bin("hallux-walk");
  const fs::path config = fs::temp_directory_path() / ("hallux-bad-gait-" + std::to_string(::getpid()) + ".cfg");
  std::ofstream(config) << "steps = 3\nswing_time = nan\n";
  expect_refused({
      {walk + "--settle-time nan", "--settle-time"},
      {walk + "--settle-time -5", "--settle-time: '-5' is not a number in [0, 3600]"},
      {walk + "--duration -1", "--duration"},
      {walk + "--integrator-step 1e-9", "--integrator-step"},
      {walk + "--toe-stiffness inf", "--toe-stiffness"},
      {walk + "--gait start_delay=nan", "start_delay = 'nan': not a number"},
      {walk + "--gait steps=1e300", "steps = '1e300': out of range"},
      {walk + "--gait start_delay=1e9", "start_delay: must be 0..3600 s"},
      {walk + "--config " + config.string(), config.string() + ":2: swing_time = 'nan': not a number"},
  });
  fs::remove(config);
}

TEST(BadNumbers, PeersRefuseThemOnTheirCommandLines) {
  const std::string url = "--lcm-url memq:// ";
  expect_refused({
      {bin("hallux-planner") + url + "--idle-timeout nan", "--idle-timeout"},
      {bin("hallux-planner") + url + "--step-length inf", "--step-length: 'inf' is not a finite number"},
      {bin("hallux-planner") + url + "--swing-time -1", "swing_time = -1.000000: must be 0.05..20 s"},
      {bin("hallux-controller") + url + "--toe-stiffness -1", "--toe-stiffness"},
      {bin("hallux-controller") + url + "--controller-param walking.k_icp=nan",
       "walking.k_icp = 'nan': not a finite number"},
      {bin("hallux-controller") + url + "--idle-timeout 0", "--idle-timeout"},
      {bin("hallux-hold") + url + "--kp-leg 1e12", "--kp-leg: '1e12' is not a number in [0, 100000]"},
      {bin("hallux-send-footsteps") + "--swing-time nan /dev/null", "--swing-time"},
  });
}

TEST(BadNumbers, LauncherRefusesThemBeforeStartingAnything) {
  const std::string hallux = std::string(HALLUX_SOURCE_DIR) + "/tools/hallux --bin " + HALLUX_BINARY_DIR + "/bin ";
  expect_refused({
      {hallux + "--duration nan plant", "hallux: --duration needs a number >= 0, not 'nan'"},
      {hallux + "--duration -1 plant", "hallux: --duration needs a number >= 0, not '-1'"},
      {hallux + "--toe-stiffness inf plant", "--toe-stiffness needs a number >= 0"},
      {hallux + "plant --model", "hallux: --model needs a value"},
      {hallux + "--mode fast plant", "--mode is lockstep or realtime"},
      {hallux + "--run-id 0 plant", "--run-id needs a whole number"},
      {hallux + "--placement pinned plant", "--placement is auto or off, not 'pinned'"},
  });
}

TEST(BadNumbers, RenderAndToolsRefuseThem) {
  expect_refused({
      {bin("hallux-render") + "--idle-timeout -1", "--idle-timeout takes a number >= 0"},
      {bin("hallux-render") + "--fps nan", "--fps takes a number, not 'nan'"},
      {bin("hallux-walk-report") + "--out /tmp --contact-hold nan", "--contact-hold"},
      {bin("hallux-grf-profile") + "--lowpass -1 x.mot", "--lowpass"},
      {bin("hallux-fit-toe") + "--start-stiffness nan", "--start-stiffness"},
      {bin("hallux-fit-toe") + "--stiffness-min 3000 --stiffness-max 30",
       "--stiffness-min must be below --stiffness-max"},
  });
}

// A .mot with a NaN sample: the line is named, and neither program runs on with NaN rows.
TEST(BadNumbers, GrfProgramsRefuseANonFiniteSampleWithItsLine) {
  const fs::path mot = fs::temp_directory_path() / ("hallux-nan-" + std::to_string(::getpid()) + ".mot");
  {
    std::ofstream f(mot);
    f << "nan_trial\nversion=1\nendheader\ntime\tground_force_r_vx\tground_force_r_vy\tground_force_r_vz\n";
    for (int i = 0; i < 300; ++i) f << i * 0.005 << "\t0\t" << (i == 123 ? "nan" : "700") << "\t0\n";
  }
  expect_refused({
      {bin("hallux-grf-profile") + "--body-mass 70 --no-plot --csv /dev/null " + mot.string(),
       "GRF file '" + mot.string() + "' line 128 column 'ground_force_r_vy' holds 'nan', not a finite number"},
      {bin("hallux-fit-toe") + "--body-mass 70 --out " + fs::temp_directory_path().string() + " " + mot.string(),
       "line 128"},
  });
  fs::remove(mot);
}

}  // namespace
}  // namespace hallux
