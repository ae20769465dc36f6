#pragma once
// A rendering run, fed messages in time order by either input (a log file or
// the live bus): decides which states become frames (by simulated time, so a
// replay at any speed gives the same frames), writes PNGs, feeds the video,
// and collects the filmstrip poses.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hallux/footstep_plan_t.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/render/frame_renderer.hpp"
#include "hallux/render/mesh_library.hpp"
#include "hallux/render/state_pose.hpp"
#include "hallux/render/video_pipe.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/terrain/terrain.hpp"
#include "hallux/terrain_t.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::render {

struct FilmstripSpec {
  double t0 = 0.0, t1 = 0.0;  // s of simulated time
  int count = 5;
  enum class Layout { Tiles, Overlay } layout = Layout::Tiles;
  // "T0:T1:N"; throws RenderError.
  static FilmstripSpec parse(const std::string& text);
  double time(int i) const { return count == 1 ? t0 : t0 + (t1 - t0) * i / (count - 1); }
};

struct RenderRunOptions {
  std::string out_dir = "render-out";
  double fps = 30.0;
  RenderOptions render;
  MeshMode meshes = MeshMode::Auto;
  std::vector<std::string> mesh_dirs;
  std::string model_path;               // empty: by robot_state_t.model_name
  std::vector<std::string> model_dirs;  // extra places for that lookup
  std::optional<double> start, end;     // s of simulated time
  bool frames = true;                   // PNG per frame
  bool video = false;
  std::string ffmpeg = "ffmpeg";
  std::optional<FilmstripSpec> filmstrip;
  int png_level = 1;
  // --terrain: the ground to draw, over the run's TERRAIN message.
  std::optional<terrain::Terrain> terrain;
};

struct RenderRunSummary {
  long states = 0;       // accepted states (inside start..end)
  long states_seen = 0;  // all states on the channel
  long skipped_bad = 0;  // NaN or broken states
  int frames = 0;
  int video_frames = 0;
  std::string video_path;  // empty when no video was written
  bool video_ok = false;
  std::string filmstrip_path;
  int filmstrip_poses = 0;
  double t_first = 0.0, t_last = 0.0;  // of all states seen, s
};

class RenderRun {
 public:
  // Creates out_dir; throws RenderError.  Progress and warnings go to `log`.
  RenderRun(RenderRunOptions options, std::ostream& log);
  ~RenderRun();

  void on_state(const robot_state_t& s);
  void on_plan(const walking_plan_t& p) { plan_ = p; }
  void on_footsteps(const footstep_plan_t& f) { steps_ = f; }
  // The plant's terrain (unless --terrain gave one); a bad one is reported and ignored.
  void on_terrain(const terrain_t& t);

  // True once every wanted frame and filmstrip pose is behind us (--end).
  bool done() const;
  // Simulated seconds since the first state (live --duration).
  double elapsed() const { return seen_any_ ? summary_.t_last - summary_.t_first : 0.0; }
  long states_seen() const { return summary_.states_seen; }

  // Writes the filmstrip, closes the video; returns what was done.
  RenderRunSummary finish();

 private:
  struct Capture {
    std::vector<Eigen::Isometry3d> links;
    OverlayData overlays;
    double time = 0.0;
  };
  void ensure_renderer(const robot_state_t& s);
  void emit_frame(const Image& img);
  void write_filmstrip();

  RenderRunOptions o_;
  std::ostream& log_;
  RenderRunSummary summary_;
  bool seen_any_ = false, finished_ = false;
  std::optional<walking_plan_t> plan_;
  std::optional<footstep_plan_t> steps_;
  terrain::Terrain terrain_;

  model::RobotModel model_;
  std::unique_ptr<MeshLibrary> meshes_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<StatePoser> poser_;
  std::unique_ptr<VideoPipe> video_;
  bool video_failed_ = false;

  double frame_t0_ = 0.0;
  long next_frame_ = 0;  // index k: frame k is at frame_t0_ + k / fps
  bool schedule_started_ = false;
  std::vector<Capture> captures_;
  std::vector<Eigen::Isometry3d> links_;  // scratch
};

}  // namespace hallux::render
