#include "hallux/render/render_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "hallux/render/png_writer.hpp"
#include "hallux/terrain/terrain_message.hpp"

namespace hallux::render {
namespace fs = std::filesystem;

FilmstripSpec FilmstripSpec::parse(const std::string& text) {
  FilmstripSpec f;
  const auto bad = [&]() {
    return RenderError("--filmstrip '" + text +
                       "' is not T0:T1:N (seconds of sim time, T0 < T1, 1 <= N <= 32), e.g. 1.0:1.95:6");
  };
  const size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos) throw bad();
  try {
    size_t used = 0;
    f.t0 = std::stod(text.substr(0, a), &used);
    if (used != a) throw bad();
    const std::string t1 = text.substr(a + 1, b - a - 1), n = text.substr(b + 1);
    f.t1 = std::stod(t1, &used);
    if (used != t1.size()) throw bad();
    f.count = std::stoi(n, &used);
    if (used != n.size()) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (!(f.t1 > f.t0) || f.count < 1 || f.count > 32 || !std::isfinite(f.t1)) throw bad();
  return f;
}

RenderRun::RenderRun(RenderRunOptions options, std::ostream& log) : o_(std::move(options)), log_(log) {
  if (o_.terrain) terrain_ = *o_.terrain;
  if (!(o_.fps > 0.0) || o_.fps > 1000.0)
    throw RenderError("--fps " + std::to_string(o_.fps) + " is out of range; give 0 < fps <= 1000");
  if (o_.start && o_.end && !(*o_.end > *o_.start)) throw RenderError("--end must be after --start");
  std::error_code ec;
  fs::create_directories(o_.out_dir, ec);
  if (ec || !fs::is_directory(o_.out_dir))
    throw RenderError("cannot create output directory '" + o_.out_dir + "': " + ec.message() +
                      "; pass a writable --out DIR");
  if (o_.video && find_on_path(o_.ffmpeg).empty()) {
    log_ << "hallux-render: ffmpeg not found on PATH, so no MP4: writing PNG frames only "
            "(apt install ffmpeg for --video)\n";
    o_.video = false;
    o_.frames = true;  // the frames are then the only moving-picture output
  }
}

RenderRun::~RenderRun() = default;

void RenderRun::on_terrain(const terrain_t& t) {
  if (o_.terrain) return;
  try {
    terrain_ = terrain::from_message(t);
  } catch (const terrain::TerrainError& e) {
    log_ << "hallux-render: ignoring a bad TERRAIN message: " << e.what() << "\n";
    return;
  }
  log_ << "hallux-render: terrain '" << terrain_.source() << "' (" << terrain_.boxes().size() << " boxes)\n";
  if (renderer_) renderer_->set_terrain(terrain_);
}

void RenderRun::ensure_renderer(const robot_state_t& s) {
  if (renderer_) return;
  std::string path = o_.model_path;
  if (path.empty()) {
    if (s.model_name.empty())
      throw RenderError("robot_state_t.model_name is empty, so the model cannot be chosen; pass --model URDF");
    path = find_model_urdf(s.model_name, s.joint_name, model_search_dirs(o_.model_dirs));
  }
  try {
    model_ = model::load_urdf(path);
  } catch (const model::ModelError& e) {
    throw RenderError(e.what());
  }
  meshes_ = std::make_unique<MeshLibrary>(o_.mesh_dirs);
  renderer_ = std::make_unique<FrameRenderer>(model_, o_.meshes, *meshes_, o_.render.width, o_.render.height);
  poser_ = std::make_unique<StatePoser>(model_);
  renderer_->set_terrain(terrain_);
  const RobotDrawables& d = renderer_->drawables();
  log_ << "hallux-render: model " << model_.name << " from " << path << " (" << model_.num_joints() << " joints"
       << (model_.has_toes() ? ", toes" : ", flat feet") << "), "
       << (d.links_with_meshes() > 0 ? std::to_string(d.links_with_meshes()) + " links as meshes (" +
                                           std::to_string(d.mesh_triangles()) + " triangles)"
                                     : std::string("primitives"))
       << "\n";
  for (const std::string& note : d.notes()) log_ << "hallux-render: note: " << note << "\n";
}

bool RenderRun::done() const {
  if (!o_.end || !seen_any_) return false;
  const bool film_done = !o_.filmstrip || static_cast<int>(captures_.size()) >= o_.filmstrip->count;
  return summary_.t_last > *o_.end && film_done;
}

void RenderRun::emit_frame(const Image& img) {
  if (o_.frames) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", summary_.frames);
    write_png((fs::path(o_.out_dir) / name).string(), img, o_.png_level);
  }
  if (o_.video && !video_failed_) {
    try {
      if (!video_) {
        summary_.video_path = (fs::path(o_.out_dir) / "video.mp4").string();
        video_ = std::make_unique<VideoPipe>(summary_.video_path, img.width, img.height, o_.fps, o_.ffmpeg);
      }
      video_->write(img);
    } catch (const RenderError& e) {
      log_ << "hallux-render: video stopped: " << e.what() << "; PNG frames continue\n";
      video_failed_ = true;
      o_.frames = true;
    }
  }
  ++summary_.frames;
}

void RenderRun::on_state(const robot_state_t& s) {
  if (finished_) return;
  const double t = static_cast<double>(s.utime) * 1e-6;
  if (!seen_any_) summary_.t_first = t;
  seen_any_ = true;
  summary_.t_last = t;
  ++summary_.states_seen;

  const bool want_film = o_.filmstrip && static_cast<int>(captures_.size()) < o_.filmstrip->count &&
                         t >= o_.filmstrip->time(static_cast<int>(captures_.size()));
  const bool in_range = (!o_.start || t >= *o_.start) && (!o_.end || t <= *o_.end);
  if (!in_range && !want_film) return;
  if (in_range) ++summary_.states;

  if (!schedule_started_ && in_range) {
    schedule_started_ = true;
    frame_t0_ = o_.start ? *o_.start : t;
    next_frame_ = 0;
  }
  const double frame_time = frame_t0_ + static_cast<double>(next_frame_) / o_.fps;
  const bool want_frame = in_range && schedule_started_ && (o_.frames || o_.video) && t >= frame_time - 1e-9;
  if (!want_frame && !want_film) return;

  ensure_renderer(s);
  std::string why;
  if (!poser_->link_poses(s, links_, &why)) {
    if (summary_.skipped_bad++ == 0)
      log_ << "hallux-render: skipping state at t = " << t << " s: " << why
           << " (later bad states are counted, not reported)\n";
    return;
  }
  const OverlayData overlays = make_overlays(&s, plan_ ? &*plan_ : nullptr, steps_ ? &*steps_ : nullptr, terrain_);

  if (want_frame) {
    const Image img = renderer_->render(links_, &overlays, o_.render);
    // One image for every frame slot up to t, so the video keeps its clock
    // when states are sparser than frames; after a long gap (a paused run)
    // restart the clock instead of writing seconds of copies.
    long slots = static_cast<long>(std::floor((t - frame_time) * o_.fps + 1e-9)) + 1;
    if (slots > static_cast<long>(o_.fps)) {
      frame_t0_ = t;
      next_frame_ = 0;
      slots = 1;
    }
    for (long k = 0; k < slots; ++k) emit_frame(img);
    next_frame_ += slots;
  }
  while (o_.filmstrip && static_cast<int>(captures_.size()) < o_.filmstrip->count &&
         t >= o_.filmstrip->time(static_cast<int>(captures_.size())))
    captures_.push_back(Capture{links_, overlays, t});
}

void RenderRun::write_filmstrip() {
  const FilmstripSpec& f = *o_.filmstrip;
  summary_.filmstrip_poses = static_cast<int>(captures_.size());
  if (captures_.empty()) {
    log_ << "hallux-render: filmstrip: no state at or after t = " << f.t0 << " s (states cover " << summary_.t_first
         << " .. " << summary_.t_last << " s); no filmstrip written\n";
    return;
  }
  if (static_cast<int>(captures_.size()) < f.count)
    log_ << "hallux-render: filmstrip: only " << captures_.size() << " of " << f.count
         << " poses found (states end at t = " << summary_.t_last << " s)\n";
  const std::string path = (fs::path(o_.out_dir) / "filmstrip.png").string();
  RenderOptions ro = o_.render;
  if (f.layout == FilmstripSpec::Layout::Tiles) {
    // Portrait tiles side by side, each following its own pelvis; the
    // world-fixed grid shows how far the robot moved between them.
    ro.width = std::max(16, static_cast<int>(std::lround(0.5 * ro.height)));
    const int gap = 2, n = static_cast<int>(captures_.size());
    Image strip(n * ro.width + (n - 1) * gap, ro.height);
    std::fill(strip.rgb.begin(), strip.rgb.end(), 40);
    for (int i = 0; i < n; ++i) {
      const Image tile =
          renderer_->render(captures_[static_cast<size_t>(i)].links, &captures_[static_cast<size_t>(i)].overlays, ro);
      blit(tile, strip, i * (ro.width + gap), 0);
    }
    write_png(path, strip, o_.png_level);
  } else {
    // All poses in one picture from a fixed camera that sees the whole
    // stretch; earlier poses fade toward the background.
    Eigen::Vector3d lo = captures_.front().links[0].translation(), hi = lo;
    for (const Capture& c : captures_) {
      lo = lo.cwiseMin(c.links[0].translation());
      hi = hi.cwiseMax(c.links[0].translation());
    }
    const Eigen::Vector3d mid = 0.5 * (lo + hi);
    const double aspect = static_cast<double>(ro.width) / ro.height;
    const double half_h = std::atan(std::tan(0.5 * ro.camera.fov_deg * 3.14159265358979 / 180.0) * aspect);
    const double span = (hi - lo).head<2>().norm() + 1.0;  // + a body width each side
    CameraParams cp = ro.camera;
    cp.distance = std::max(cp.distance, 0.5 * span / std::tan(half_h));
    const Camera cam = Camera::looking_at(cp, Eigen::Vector3d(mid.x(), mid.y(), cp.target_height), ro.width, ro.height);
    std::vector<RobotPose> robots;
    const int n = static_cast<int>(captures_.size());
    for (int i = 0; i < n; ++i)
      robots.push_back(RobotPose{captures_[static_cast<size_t>(i)].links,
                                 n == 1 ? 0.0f : 0.55f * static_cast<float>(n - 1 - i) / (n - 1)});
    // Footsteps only: markers and arrows of several instants would be noise.
    OverlayData steps;
    steps.footsteps = captures_.back().overlays.footsteps;
    steps.ground = terrain_;
    write_png(path, renderer_->render_scene(cam, robots, &steps, ro), o_.png_level);
  }
  summary_.filmstrip_path = path;
}

RenderRunSummary RenderRun::finish() {
  if (finished_) return summary_;
  finished_ = true;
  if (o_.filmstrip && renderer_) write_filmstrip();
  if (video_) {
    summary_.video_frames = video_->frames();
    summary_.video_ok = video_->finish();
    if (!summary_.video_ok)
      log_ << "hallux-render: ffmpeg failed writing " << summary_.video_path << " (its message is above)\n";
    video_.reset();
  }
  return summary_;
}

}  // namespace hallux::render
