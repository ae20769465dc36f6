// hallux-bench-render: frames per second of hallux-render's pipeline at
// 640x480 and 1280x720, primitives and meshes, render only (draw + read-back)
// and render + PNG write.  Prints figures; asserts nothing.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/frame_renderer.hpp"
#include "hallux/render/png_writer.hpp"
#include "hallux/render/standing_state.hpp"
#include "hallux/render/state_pose.hpp"

using namespace hallux::render;
using Clock = std::chrono::steady_clock;

namespace {
void usage() {
  std::cout << "hallux-bench-render [--model URDF] [--frames N] [--png-level 0..9] [--out DIR]\n"
               "  Renders N frames (default 100) of a knee-bending robot per case and prints\n"
               "  frames per second: render only, and render + PNG write (to DIR, default a\n"
               "  temporary directory, removed afterwards).\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string urdf = std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_flat.urdf";
  int frames = 100, level = 1;
  std::filesystem::path out = std::filesystem::temp_directory_path() / "hallux-bench-render";
  bool own_out = true;  // remove only a directory we chose
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(1);
      }
      return argv[++i];
    };
    // A whole number lo..hi, or exit 1 naming the option.
    auto whole = [&](int lo, int hi) {
      const std::string v = next();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < lo || n > hi) {
        std::cerr << a << " takes a whole number from " << lo << " to " << hi << ", not '" << v << "'\n";
        std::exit(1);
      }
      return static_cast<int>(n);
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--model")
      urdf = next();
    else if (a == "--frames")
      frames = whole(1, 1000000);
    else if (a == "--png-level")
      level = whole(0, 9);
    else if (a == "--out") {
      out = next();
      own_out = false;
    } else {
      std::cerr << "unknown option " << a << "; see --help\n";
      return 1;
    }
  }
  std::filesystem::create_directories(out);
  try {
    const hallux::model::RobotModel model = hallux::model::load_urdf(urdf);
    MeshLibrary meshes;
    std::printf("hallux-bench-render: %s, %d frames per case, PNG level %d\n", urdf.c_str(), frames, level);
    std::printf("%-10s %-11s %12s %14s %12s\n", "size", "geometry", "render fps", "+PNG fps", "PNG KiB");
    for (const MeshMode mode : {MeshMode::Off, MeshMode::On}) {
      if (mode == MeshMode::On && !MeshLibrary::loader_available()) {
        std::printf("meshes: skipped (built without assimp)\n");
        continue;
      }
      for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 720}}) {
        FrameRenderer renderer(model, mode, meshes, w, h);
        StatePoser poser(model);
        RenderOptions o;
        o.width = w;
        o.height = h;
        std::vector<Eigen::Isometry3d> links;
        auto frame = [&](int k) {
          // A moving pose so nothing is cached between frames.
          const double t = k * 0.02;
          const auto s = standing_state(model, bent_knee_pose(0.4 + 0.3 * std::sin(t)), 0.05 * k, 0.0, t);
          poser.link_poses(s, links);
          const OverlayData ov = make_overlays(&s, nullptr, nullptr);
          return renderer.render(links, &ov, o);
        };
        frame(0);  // warm-up: llvmpipe compiles its shaders on first use
        auto t0 = Clock::now();
        for (int k = 0; k < frames; ++k) frame(k);
        const double render_s = std::chrono::duration<double>(Clock::now() - t0).count();
        std::uintmax_t bytes = 0;
        t0 = Clock::now();
        for (int k = 0; k < frames; ++k) {
          const std::string path = (out / ("bench_" + std::to_string(k % 10) + ".png")).string();
          write_png(path, frame(k), level);
          bytes += std::filesystem::file_size(path);
        }
        const double png_s = std::chrono::duration<double>(Clock::now() - t0).count();
        char size[16];
        std::snprintf(size, sizeof size, "%dx%d", w, h);
        std::printf("%-10s %-11s %12.1f %14.1f %12.0f\n", size, mode == MeshMode::Off ? "primitives" : "meshes",
                    frames / render_s, frames / png_s, bytes / 1024.0 / frames);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "hallux-bench-render: " << e.what() << "\n";
    return 1;
  }
  if (own_out) std::filesystem::remove_all(out);
  return 0;
}
