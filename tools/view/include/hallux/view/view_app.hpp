#pragma once
// hallux-view's work, kept out of main() so tests call it as the program
// does: logs in, one self-contained HTML page out.

#include <cstddef>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "hallux/render/robot_drawables.hpp"
#include "hallux/view/walk_track.hpp"
#include "hallux/view/web_assets.hpp"

namespace hallux::view {

struct RunInput {
  std::string label;   // names the robot in the page
  std::string log;     // LCM log file
  std::string option;  // how it was given ("--toe", "LOG"), for messages
};

// "LABEL=LOG", or "LOG" (label: the file name without its extension).
RunInput parse_run(const std::string& arg);

struct ViewOptions {
  std::vector<RunInput> runs;
  std::string out;  // the HTML file
  TrackOptions track;
  std::vector<std::string> model_dirs;        // searched before $HALLUX_MODEL_PATH and plant/models
  std::map<std::string, std::string> models;  // label -> URDF, instead of the search
  std::vector<std::string> mesh_dirs;
  render::MeshMode meshes = render::MeshMode::Auto;
  std::string three_dir = kThreeJsDir;
  std::vector<std::string> human_grf;  // human GRF files; none: the built-in reference
  std::string title;                   // default: "hallux walks: LABEL vs LABEL"
};

struct ViewSummary {
  std::size_t bytes = 0;  // the page
  std::size_t three_bytes = 0, mesh_bytes = 0, frame_bytes = 0, series_bytes = 0;
  std::size_t mesh_triangles = 0;
  std::vector<std::size_t> frames;  // per robot
};

// Writes options.out (through a temporary file beside it, renamed when
// complete) and prints one summary line per robot and one for the page to
// `log`.  Throws ViewError naming the input and the fix.
ViewSummary write_view(const ViewOptions& options, std::ostream& log);

}  // namespace hallux::view
