#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <ostream>
#include <sstream>

#include "hallux/render/app.hpp"
#include "hallux/render/colors.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace hallux::render {

std::string help_text() {
  std::ostringstream h;
  h << "hallux-render: draw a hallux run offscreen (OSMesa, no display) to PNG frames,\n"
       "a filmstrip of one step and an MP4.\n"
       "\n"
       "Usage:\n"
       "  hallux-render --log run.lcmlog --out frames/ [--video] [options]   a log file, fast\n"
       "  hallux-render --out frames/ --duration 10 [options]                 the live bus\n"
       "  (replay at any speed: lcm-logplayer -s 0.5 run.lcmlog in another shell, then the live form)\n"
       "\n"
       "Input:\n"
       "  --log FILE             read an LCM log directly (no real-time wait)\n"
       "  --lcm-url URL          live bus (default: LCM's default, $LCM_DEFAULT_URL or udpm)\n"
       "  --start S, --end S     simulated-time range in seconds (robot_state_t.utime)\n"
       "  --duration S           live: stop S simulated seconds after the first state\n"
       "  --idle-timeout S       live: stop after S wall seconds with no messages (default 0: never)\n"
       "  --state-channel NAME   robot_state_t channel (ROBOT_STATE)\n"
       "  --plan-channel NAME    walking_plan_t channel (WALKING_PLAN)\n"
       "  --footstep-channel NAME  footstep_plan_t channel (FOOTSTEP_PLAN)\n"
       "  --control-channel NAME sim_control_t channel; STOP ends a live run (SIM_CONTROL)\n"
       "  --terrain-channel NAME terrain_t channel, the ground the plant simulated (TERRAIN)\n"
       "  Live runs also end on SIGINT/SIGTERM; the video and filmstrip are finished first.\n"
       "\n"
       "Model:\n"
       "  --model URDF           the robot (default: the URDF named by robot_state_t.model_name\n"
       "                         whose joints match the state's, found in --model-dir DIRs,\n"
       "                         $HALLUX_MODEL_PATH and the source tree's plant/models)\n"
       "  --model-dir DIR        another directory for that lookup (repeatable)\n"
       "  --meshes auto|on|off   draw the Atlas STL meshes (auto: where found), or the URDF\n"
       "                         primitives (default auto; meshes come from Debian's dart-doc,\n"
       "                         /usr/share/doc/dart/data/sdf/atlas)\n"
       "  --mesh-dir DIR         another mesh directory, searched first (repeatable; also\n"
       "                         $HALLUX_MESH_PATH)\n"
       "\n"
       "Terrain:\n"
       "  --terrain SPEC         the ground to draw: flat, step:X:H or a file of boxes 'x0 x1 y0 y1 z_top'\n"
       "                         (default: the run's TERRAIN message, else flat)\n"
       "\n"
       "Output:\n"
       "  --out DIR              output directory, created if needed (render-out)\n"
       "  --fps N                frames per simulated second (30)\n"
       "  --width W, --height H  frame size in pixels (640 x 480)\n"
       "  --no-frames            no per-frame PNGs (e.g. only a filmstrip or the video)\n"
       "  --video                also DIR/video.mp4 through ffmpeg (if ffmpeg is missing: one\n"
       "                         line says so and the PNG frames are written instead)\n"
       "  --ffmpeg PATH          ffmpeg to use (ffmpeg on PATH)\n"
       "  --filmstrip T0:T1:N    DIR/filmstrip.png: N poses from T0 to T1 s (one step, like the\n"
       "                         paper's Fig. 7)\n"
       "  --filmstrip-layout tiles|overlay  side by side (default), or all in one picture with\n"
       "                         earlier poses faded\n"
       "  --png-level 0..9       zlib level of the PNGs (1: fast, a little bigger)\n"
       "\n"
       "Camera (follows the pelvis in x and y):\n"
       "  --view side|front|three-quarter   (side: from the robot's right, walking left to right)\n"
       "  --distance M (4.0)  --elevation DEG (12)  --azimuth DEG (0, added to the view's)\n"
       "  --fov DEG (40, vertical)  --target-height M (0.85)\n"
       "\n"
       "Overlays:\n"
       "  --no-overlays          robot and ground only\n"
       "  --no-markers, --no-grf, --no-footsteps, --no-shadow   drop one kind\n"
       "  --grf-scale M_PER_N    GRF arrow length per newton (0.0005: 1000 N = 0.5 m)\n"
       "  --joint-axes           draw every joint axis\n"
       "\n"
       "Colour legend (the pictures carry no text):\n"
    << legend_text()
    << "\n"
       "Exit status: 0 done; 1 an error or a bad flag (one line names it and the fix).\n";
  return h.str();
}

namespace {
double number(const std::string& flag, const std::string& v) {
  try {
    size_t used = 0;
    const double x = std::stod(v, &used);
    if (used == v.size() && std::isfinite(x)) return x;
  } catch (const std::logic_error&) {
  }
  throw RenderError(flag + " takes a number, not '" + v + "'");
}

double at_least(const std::string& flag, const std::string& v, double lo) {
  const double x = number(flag, v);
  if (x < lo) throw RenderError(flag + " takes a number >= " + std::to_string(lo).substr(0, 3) + ", not '" + v + "'");
  return x;
}

int integer(const std::string& flag, const std::string& v, int lo, int hi) {
  const double x = number(flag, v);
  if (x != std::floor(x) || x < lo || x > hi)
    throw RenderError(flag + " takes a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                      ", not '" + v + "'");
  return static_cast<int>(x);
}
}  // namespace

AppOptions parse_args(const std::vector<std::string>& args) {
  AppOptions a;
  RenderRunOptions& s = a.render_run;
  RenderOptions& r = s.render;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string flag = args[i], value;
    bool has_value = false;
    const size_t eq = flag.find('=');
    if (flag.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
      has_value = true;
    }
    auto val = [&]() -> std::string {
      if (has_value) return value;
      if (i + 1 >= args.size()) throw RenderError(flag + " needs a value; see --help");
      return args[++i];
    };
    auto no_value = [&]() {
      if (has_value) throw RenderError(flag + " takes no value");
    };
    if (flag == "--help" || flag == "-h") {
      no_value();
      a.help = true;
    } else if (flag == "--log")
      a.log_file = val();
    else if (flag == "--lcm-url")
      a.live.url = val();
    else if (flag == "--start")
      s.start = at_least(flag, val(), 0.0);
    else if (flag == "--end")
      s.end = at_least(flag, val(), 0.0);
    else if (flag == "--duration") {
      a.live.duration = number(flag, val());
      if (*a.live.duration <= 0) throw RenderError("--duration must be > 0 seconds");
    } else if (flag == "--idle-timeout")
      a.live.idle_timeout = at_least(flag, val(), 0.0);
    else if (flag == "--state-channel")
      a.channels.state = val();
    else if (flag == "--plan-channel")
      a.channels.plan = val();
    else if (flag == "--footstep-channel")
      a.channels.footsteps = val();
    else if (flag == "--control-channel")
      a.channels.control = val();
    else if (flag == "--terrain-channel")
      a.channels.terrain = val();
    else if (flag == "--terrain") {
      try {
        s.terrain = terrain::parse_terrain(val());
      } catch (const terrain::TerrainError& e) {
        throw RenderError(std::string("--terrain: ") + e.what());
      }
    } else if (flag == "--model")
      s.model_path = val();
    else if (flag == "--model-dir")
      s.model_dirs.push_back(val());
    else if (flag == "--meshes")
      s.meshes = parse_mesh_mode(val());
    else if (flag == "--mesh-dir")
      s.mesh_dirs.push_back(val());
    else if (flag == "--out")
      s.out_dir = val();
    else if (flag == "--fps")
      s.fps = number(flag, val());
    else if (flag == "--width")
      r.width = integer(flag, val(), 16, 8192);
    else if (flag == "--height")
      r.height = integer(flag, val(), 16, 8192);
    else if (flag == "--no-frames") {
      no_value();
      s.frames = false;
    } else if (flag == "--video") {
      no_value();
      s.video = true;
    } else if (flag == "--ffmpeg")
      s.ffmpeg = val();
    else if (flag == "--filmstrip") {
      const auto layout = s.filmstrip ? s.filmstrip->layout : FilmstripSpec::Layout::Tiles;
      s.filmstrip = FilmstripSpec::parse(val());
      s.filmstrip->layout = layout;
    } else if (flag == "--filmstrip-layout") {
      const std::string v = val();
      FilmstripSpec::Layout l;
      if (v == "tiles")
        l = FilmstripSpec::Layout::Tiles;
      else if (v == "overlay")
        l = FilmstripSpec::Layout::Overlay;
      else
        throw RenderError("--filmstrip-layout takes tiles or overlay, not '" + v + "'");
      if (!s.filmstrip)
        s.filmstrip = FilmstripSpec{0.0, 0.0, 0, l};
      else
        s.filmstrip->layout = l;
    } else if (flag == "--png-level")
      s.png_level = integer(flag, val(), 0, 9);
    else if (flag == "--view")
      r.camera.view = parse_view(val());
    else if (flag == "--distance") {
      r.camera.distance = number(flag, val());
      if (r.camera.distance <= 0.2) throw RenderError("--distance must be more than 0.2 m");
    } else if (flag == "--elevation")
      r.camera.elevation_deg = number(flag, val());
    else if (flag == "--azimuth")
      r.camera.azimuth_deg = number(flag, val());
    else if (flag == "--fov") {
      r.camera.fov_deg = number(flag, val());
      if (r.camera.fov_deg <= 1 || r.camera.fov_deg >= 170) throw RenderError("--fov takes 1 < DEG < 170");
    } else if (flag == "--target-height") {
      r.camera.target_height = number(flag, val());
      if (std::abs(r.camera.target_height) > 10) throw RenderError("--target-height takes -10..10 m");
    } else if (flag == "--no-overlays") {
      no_value();
      r.overlays = false;
    } else if (flag == "--no-markers") {
      no_value();
      r.overlay.markers = false;
    } else if (flag == "--no-grf") {
      no_value();
      r.overlay.grf = false;
    } else if (flag == "--no-footsteps") {
      no_value();
      r.overlay.footsteps = false;
    } else if (flag == "--no-shadow") {
      no_value();
      r.shadow = false;
    } else if (flag == "--grf-scale")
      r.overlay.grf_scale = at_least(flag, val(), 0.0);
    else if (flag == "--joint-axes") {
      no_value();
      r.joint_axes = true;
    } else
      throw RenderError("unknown option '" + args[i] + "'; see hallux-render --help");
  }
  if (s.filmstrip && s.filmstrip->count == 0) throw RenderError("--filmstrip-layout needs --filmstrip T0:T1:N");
  if (r.camera.elevation_deg <= -89 || r.camera.elevation_deg >= 89)
    throw RenderError("--elevation takes -89 < DEG < 89");
  return a;
}

int run_app(const AppOptions& a, std::ostream& log, const volatile std::sig_atomic_t* stop) {
  RenderRun render_run(a.render_run, log);
  std::string why;
  if (!a.log_file.empty()) {
    run_log(a.log_file, a.channels, render_run, log, stop);
  } else {
    lcm::LCM bus(a.live.url);
    if (!bus.good())
      throw RenderError("cannot open LCM '" + (a.live.url.empty() ? std::string("(default URL)") : a.live.url) +
                        "'; udpm:// needs a multicast route (ip route add 224.0.0.0/4 dev lo) or "
                        "give another --lcm-url");
    why = run_live(bus, a.live, a.channels, render_run, log, stop);
  }
  const RenderRunSummary sum = render_run.finish();
  if (a.log_file.empty()) {
    log << "hallux-render: live run ended: " << why << "\n";
    if (sum.states_seen == 0) {
      log << "hallux-render: error: no robot_state_t arrived on " << a.channels.state
          << "; is the plant running on this LCM URL? (check --lcm-url and --state-channel)\n";
      return 1;
    }
  }
  if (sum.states == 0) {
    log << "hallux-render: error: no state between --start and --end (states cover " << sum.t_first << " .. "
        << sum.t_last << " s); widen the range\n";
    return 1;
  }
  log << "hallux-render: " << sum.frames << " frames" << (a.render_run.frames ? " in " + a.render_run.out_dir : "")
      << " from " << sum.states << " states (" << sum.t_first << " .. " << sum.t_last << " s)";
  if (sum.skipped_bad) log << ", " << sum.skipped_bad << " bad states skipped";
  log << "\n";
  if (!sum.video_path.empty())
    log << "hallux-render: video " << sum.video_path << " (" << sum.video_frames << " frames"
        << (sum.video_ok ? "" : ", ffmpeg FAILED") << ")\n";
  if (!sum.filmstrip_path.empty())
    log << "hallux-render: filmstrip " << sum.filmstrip_path << " (" << sum.filmstrip_poses << " poses)\n";
  return (sum.video_path.empty() || sum.video_ok) ? 0 : 1;
}

}  // namespace hallux::render
