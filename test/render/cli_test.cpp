// hallux-render as a user runs it: logs in, frames, filmstrip and video out,
// and the errors a user sees.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/app.hpp"
#include "hallux/render/png_writer.hpp"
#include "hallux/render/standing_state.hpp"
#include "hallux/render/video_pipe.hpp"
#include "hallux/sim_control_t.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"
#include "render_test_util.hpp"

using namespace hallux::render;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(HALLUX_BINARY_DIR) / "test/render/scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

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
  ASSERT_EQ(log.writeEvent(&ev), 0);
}

// 0.6 s at 1 kHz of the robot sinking into a knee bend and a walking plan
// with two footsteps, plus STATUS chatter, like a plant log.
std::string write_motion_log(const fs::path& dir) {
  const std::string path = (dir / "motion.lcmlog").string();
  const auto model = hallux::model::load_urdf(render_test::flat_model());
  lcm::LogFile log(path, "w");
  EXPECT_TRUE(log.good());
  for (int k = 0; k <= 600; ++k) {
    const double t = k * 1e-3;
    auto s = standing_state(model, bent_knee_pose(0.8 * t), 0.1 * t, 0.0, t);
    put(log, "ROBOT_STATE", s, s.utime);
    hallux::walking_plan_t p{};
    p.tick = s.tick;
    p.utime = s.utime;
    p.icp_des[0] = s.com[0] + 0.05;
    p.cmp_des[0] = s.com[0] + 0.02;
    p.omega = std::sqrt(9.81 / 0.9);
    p.swing_orientation[0] = 1;
    p.num_footsteps = 2;
    p.footsteps.resize(2);
    for (int i = 0; i < 2; ++i) {
      auto& f = p.footsteps[static_cast<size_t>(i)];
      f.side = static_cast<int8_t>(i);
      f.position[0] = 0.5 * (i + 1);
      f.position[1] = i == 0 ? 0.11 : -0.11;
      f.orientation[0] = 1;
    }
    put(log, "WALKING_PLAN", p, s.utime);
    if (k % 100 == 0) {
      hallux::status_t st{};
      st.process = "hallux-plant";
      put(log, "STATUS", st, s.utime);
    }
  }
  return path;
}

// Runs the real program; returns its exit status, output in *out.
int run_exe(const std::string& args, std::string* out) {
  const std::string cmd = std::string(HALLUX_RENDER_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[512];
  while (size_t n = fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(RenderCli, LogToFramesFilmstripAndVideo) {
  const fs::path dir = scratch("motion");
  const std::string log = write_motion_log(dir);
  std::string out;
  const int rc = run_exe("--log " + log + " --out " + (dir / "out").string() +
                             " --fps 20 --start 0.1 --end 0.5 --filmstrip 0.1:0.5:4 --video"
                             " --view three-quarter --meshes auto",
                         &out);
  ASSERT_EQ(rc, 0) << out;
  // Frames at 0.10, 0.15, ..., 0.50 s: nine.
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "out"))
    frames += e.path().filename().string().rfind("frame_", 0) == 0;
  EXPECT_EQ(frames, 9) << out;
  const Image first = read_png((dir / "out/frame_000000.png").string());
  EXPECT_EQ(first.width, 640);
  EXPECT_EQ(first.height, 480);
  // Tiles of 240 x 480 (half the height) with 2 px between them.
  const Image strip = read_png((dir / "out/filmstrip.png").string());
  EXPECT_EQ(strip.width, 4 * 240 + 3 * 2);
  EXPECT_EQ(strip.height, 480);
  if (!find_on_path("ffmpeg").empty()) {
    ASSERT_TRUE(fs::exists(dir / "out/video.mp4")) << out;
    EXPECT_GT(fs::file_size(dir / "out/video.mp4"), 1000u);
  } else {
    EXPECT_NE(out.find("ffmpeg not found"), std::string::npos) << out;
  }
}

TEST(RenderCli, OverlayFilmstripWithoutFrames) {
  const fs::path dir = scratch("overlay");
  const std::string log = write_motion_log(dir);
  std::string out;
  ASSERT_EQ(run_exe("--log " + log + " --out " + (dir / "out").string() +
                        " --no-frames --filmstrip 0:0.6:4 --filmstrip-layout overlay --width 800 --height 400",
                    &out),
            0)
      << out;
  EXPECT_FALSE(fs::exists(dir / "out/frame_000000.png"));
  const Image strip = read_png((dir / "out/filmstrip.png").string());
  EXPECT_EQ(strip.width, 800);
  EXPECT_EQ(strip.height, 400);
}

TEST(RenderCli, MissingFfmpegIsOneClearLineAndPngsContinue) {
  const fs::path dir = scratch("noffmpeg");
  const std::string log = write_motion_log(dir);
  std::string out;
  ASSERT_EQ(run_exe("--log " + log + " --out " + (dir / "out").string() +
                        " --fps 10 --end 0.2 --video --no-frames --ffmpeg /nonexistent/ffmpeg",
                    &out),
            0)
      << out;
  EXPECT_NE(out.find("ffmpeg not found"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "out/frame_000000.png"));
  EXPECT_FALSE(fs::exists(dir / "out/video.mp4"));
}

TEST(RenderCli, LogWithoutStatesIsAClearErrorAndNonZeroExit) {
  const fs::path dir = scratch("nostate");
  const std::string path = (dir / "status_only.lcmlog").string();
  {
    lcm::LogFile log(path, "w");
    hallux::status_t st{};
    st.process = "hallux-controller";
    st.message = "hello";
    put(log, "STATUS", st, 1000);
  }
  // In the library: one RenderError naming the channel and what the log has.
  AppOptions a = parse_args({"--log", path, "--out", (dir / "out").string()});
  std::ostringstream log;
  try {
    run_app(a, log);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no robot_state_t"), std::string::npos) << what;
    EXPECT_NE(what.find("ROBOT_STATE"), std::string::npos) << what;
    EXPECT_NE(what.find("STATUS x1"), std::string::npos) << what;
    EXPECT_NE(what.find("--state-channel"), std::string::npos) << what;
  }
  // And from the program: non-zero exit and that message.
  std::string out;
  EXPECT_EQ(run_exe("--log " + path + " --out " + (dir / "out").string(), &out), 1);
  EXPECT_NE(out.find("no robot_state_t messages on channel 'ROBOT_STATE'"), std::string::npos) << out;
}

TEST(RenderCli, BadInputsNameTheFlagOrFile) {
  std::string out;
  EXPECT_EQ(run_exe("--view top", &out), 1);
  EXPECT_NE(out.find("unknown view 'top'"), std::string::npos) << out;
  EXPECT_EQ(run_exe("--fps abc", &out), 1);
  EXPECT_NE(out.find("--fps takes a number"), std::string::npos) << out;
  EXPECT_EQ(run_exe("--frobnicate", &out), 1);
  EXPECT_NE(out.find("unknown option '--frobnicate'"), std::string::npos) << out;
  EXPECT_EQ(run_exe("--terrain step:1", &out), 1);
  EXPECT_NE(out.find("--terrain: terrain 'step:1': expected step:X:H"), std::string::npos) << out;
  EXPECT_EQ(run_exe("--filmstrip 1:0:3", &out), 1);
  EXPECT_NE(out.find("T0:T1:N"), std::string::npos) << out;
  EXPECT_EQ(run_exe("--log /nonexistent/run.lcmlog --out " + scratch("bad").string(), &out), 1);
  EXPECT_NE(out.find("cannot read log '/nonexistent/run.lcmlog'"), std::string::npos) << out;
  EXPECT_EQ(run_exe("--help", &out), 0);
  EXPECT_NE(out.find("magenta"), std::string::npos);
  EXPECT_NE(out.find("--filmstrip"), std::string::npos);
}

TEST(RenderCli, LiveEndsOnStopAndRendersWhatArrived) {
  // memq:// delivers within one lcm::LCM, so the test publishes on the same
  // bus object the live loop listens to.
  const fs::path dir = scratch("live");
  const auto model = hallux::model::load_urdf(render_test::flat_model());
  AppOptions a = parse_args({"--out", (dir / "out").string(), "--fps", "10", "--idle-timeout", "10"});
  RenderRun render_run(a.render_run, std::cerr);
  lcm::LCM bus("memq://");
  ASSERT_TRUE(bus.good());
  // memq drops messages nobody has subscribed to yet, so publish from a
  // thread once run_live is listening.
  std::thread sim([&]() {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (int k = 0; k <= 300; k += 10) {
      const auto s = standing_state(model, {}, 0.0, 0.0, k * 1e-3);
      bus.publish("ROBOT_STATE", &s);
    }
    hallux::sim_control_t stop{};
    stop.command = hallux::sim_control_t::STOP;
    bus.publish("SIM_CONTROL", &stop);
  });
  const std::string why = run_live(bus, a.live, a.channels, render_run, std::cerr);
  sim.join();
  EXPECT_NE(why.find("STOP"), std::string::npos) << why;
  const RenderRunSummary sum = render_run.finish();
  EXPECT_EQ(sum.states_seen, 31);
  EXPECT_EQ(sum.frames, 4);  // 0, 0.1, 0.2, 0.3 s
  EXPECT_TRUE(fs::exists(dir / "out/frame_000003.png"));
}

TEST(RenderCli, LiveEndsOnDurationAndOnIdle) {
  const fs::path dir = scratch("live2");
  const auto model = hallux::model::load_urdf(render_test::flat_model());
  AppOptions a = parse_args({"--out", (dir / "out").string(), "--fps", "10", "--no-frames"});
  lcm::LCM bus("memq://");
  {
    RenderRun render_run(a.render_run, std::cerr);
    std::thread sim([&]() {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      for (int k = 0; k <= 500; k += 10) {
        const auto s = standing_state(model, {}, 0.0, 0.0, k * 1e-3);
        bus.publish("ROBOT_STATE", &s);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
    LiveOptions live;
    live.duration = 0.2;
    live.idle_timeout = 10;  // a safety net: the test must not hang
    EXPECT_NE(run_live(bus, live, a.channels, render_run, std::cerr).find("--duration"), std::string::npos);
    sim.join();
    EXPECT_GE(render_run.elapsed(), 0.2);
    EXPECT_LT(render_run.elapsed(), 0.5);  // it stopped, not drained the queue
  }
  RenderRun idle(a.render_run, std::cerr);
  LiveOptions live;
  live.idle_timeout = 0.3;
  EXPECT_NE(run_live(bus, live, a.channels, idle, std::cerr).find("no messages"), std::string::npos);
}
