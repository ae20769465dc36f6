#include "synthetic_log.hpp"

#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "hallux/joint_command_t.hpp"
#include "hallux/render/standing_state.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::view::test {
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  struct Root {
    fs::path path = fs::temp_directory_path() / ("hallux-view-test-" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      if (!std::getenv("HALLUX_KEEP_TEST_FILES")) fs::remove_all(path, ec);
    }
  };
  static const Root root;
  const fs::path d = root.path / name;
  fs::create_directories(d);
  return d;
}

double knee_angle(double t) { return 0.4 + 0.2 * std::sin(2.0 * M_PI * t); }
int knee_state(double t) { return static_cast<int>(std::floor(t / 0.25)) % 4; }
double footstep_x(double t) { return t < 0.5 ? 0.5 : 1.0; }

namespace {
template <class Msg>
void put(lcm::LogFile& log, const std::string& channel, const Msg& m, int64_t t_us) {
  std::vector<uint8_t> buf(static_cast<size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  lcm::LogEvent ev;
  ev.eventnum = 0;
  ev.timestamp = t_us;
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(buf.size());
  ev.data = buf.data();
  if (log.writeEvent(&ev) != 0) throw std::runtime_error("cannot write the synthetic log");
}
}  // namespace

std::string write_log(const std::string& path, const model::RobotModel& model, const SyntheticLog& spec) {
  lcm::LogFile log(path, "w");
  if (!log.good()) throw std::runtime_error("cannot create " + path);
  const int ticks = static_cast<int>(std::lround(spec.seconds * 1000));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * 1e-3;
    const int64_t us = static_cast<int64_t>(k) * 1000;
    if (!spec.states) {
      if (k % 100 == 0) {
        status_t st{};
        st.utime = us;
        st.process = "hallux-plant";
        put(log, "STATUS", st, us);
      }
      continue;
    }
    robot_state_t s = render::standing_state(model, render::bent_knee_pose(knee_angle(t)), spec.speed * t, 0.0, t);
    s.tick = k;
    s.utime = us;
    if (!spec.model_name.empty()) s.model_name = spec.model_name;
    if (t >= spec.lift && t < spec.land) {
      for (int i = 0; i < 6; ++i) s.foot_wrench[0][i] = 0.0;
      s.foot_contact[0] = false;
    }
    put(log, "ROBOT_STATE", s, us);

    joint_command_t c{};
    c.tick = k;
    c.utime = us;
    c.source = "synthetic";
    c.knee_state[0] = static_cast<int8_t>(knee_state(t));
    c.knee_state[1] = static_cast<int8_t>(3 - knee_state(t));
    put(log, "JOINT_COMMAND", c, us);

    walking_plan_t p{};
    p.tick = k;
    p.utime = us;
    p.icp_des[0] = s.com[0] + 0.05;
    p.cmp_des[0] = s.com[0] + 0.02;
    p.omega = std::sqrt(9.81 / 0.9);
    p.swing_orientation[0] = 1;
    p.num_footsteps = 2;
    p.footsteps.resize(2);
    for (int i = 0; i < 2; ++i) {
      footstep_t& f = p.footsteps[static_cast<size_t>(i)];
      f.side = static_cast<int8_t>(i);
      f.position[0] = footstep_x(t) + 0.5 * i;
      f.position[1] = i == 0 ? 0.1 : -0.1;
      f.orientation[0] = 1;
    }
    put(log, "WALKING_PLAN", p, us);
  }
  return path;
}

}  // namespace hallux::view::test
