#include "hallux/view/view_app.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/image.hpp"
#include "hallux/render/state_pose.hpp"
#include "hallux/run_log/run_log.hpp"
#include "hallux/view/html_page.hpp"
#include "hallux/view/human_band.hpp"
#include "hallux/view/page_data.hpp"
#include "hallux/view/pending_file.hpp"
#include "hallux/view/view_error.hpp"

namespace hallux::view {
namespace fs = std::filesystem;

namespace {

std::string mb(std::size_t bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f MB", static_cast<double>(bytes) / 1e6);
  return s;
}

std::string find_urdf(const RunInput& in, const robot_state_t& s, const ViewOptions& o) {
  const auto given = o.models.find(in.label);
  if (given != o.models.end()) return given->second;
  const std::vector<std::string> dirs = render::model_search_dirs(o.model_dirs);
  try {
    return render::find_model_urdf(s.model_name, s.joint_name, dirs);
  } catch (const render::RenderError&) {
    std::string where;
    for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
    throw ViewError(in.option + " '" + in.log + "': no URDF for model '" + s.model_name + "' with the log's " +
                    std::to_string(s.joint_name.size()) + " joints in " + where + "; pass --model " + in.label +
                    "=URDF or --model-dir DIR");
  }
}

RobotEntry load_robot(const RunInput& in, const ViewOptions& o, render::MeshLibrary& library, MeshTable& meshes) {
  run_log::RunLog run;
  {
    std::ifstream probe(in.log, std::ios::binary);
    if (!probe)
      throw ViewError(in.option + " '" + in.log + "': cannot read it (" + std::strerror(errno) + "); check the path");
  }
  try {
    run = run_log::read_run_log(in.log, run_log::kAll);
  } catch (const run_log::LogError& e) {
    throw ViewError(in.option + ": " + e.what());
  }
  if (run.states.empty())
    throw ViewError(in.option + " '" + in.log + "' has no ROBOT_STATE messages (" + std::to_string(run.events) +
                    " LCM events): give the log of a hallux walk (hallux-walk --log FILE, or tools/hallux's)");
  const std::string urdf = find_urdf(in, run.states.front(), o);
  model::RobotModel model;
  try {
    model = model::load_urdf(urdf);
  } catch (const model::ModelError& e) {
    throw ViewError(in.option + ": model: " + e.what());
  }
  RobotEntry r;
  r.geometry = build_geometry(model, o.meshes, library, meshes);
  try {
    r.track = make_track(in.label, run, model, urdf, r.geometry, o.track);
  } catch (const ViewError& e) {
    throw ViewError(in.option + ": " + e.what());
  }
  return r;
}

std::string default_title(const std::vector<RunInput>& runs) {
  std::string t = "hallux walks: ";
  for (size_t i = 0; i < runs.size(); ++i) t += (i ? " vs " : "") + runs[i].label;
  return t;
}

}  // namespace

RunInput parse_run(const std::string& arg) {
  RunInput r;
  r.option = "LOG";
  const auto eq = arg.find('=');
  if (eq != std::string::npos && eq > 0 && arg.find('/') > eq) {
    r.label = arg.substr(0, eq);
    r.log = arg.substr(eq + 1);
  } else {
    r.log = arg;
    r.label = fs::path(arg).stem().string();
  }
  if (r.log.empty()) throw ViewError("'" + arg + "': no log file after the label; write LABEL=LOG");
  return r;
}

ViewSummary write_view(const ViewOptions& o, std::ostream& log) {
  if (o.runs.empty()) throw ViewError("no walk logs given; pass --toe LOG, --flat LOG or LOG... (see --help)");
  std::set<std::string> labels;
  for (const RunInput& r : o.runs)
    if (!labels.insert(r.label).second)
      throw ViewError("two logs are labelled '" + r.label + "'; label them with LABEL=LOG");
  for (const auto& [label, urdf] : o.models)
    if (!labels.count(label)) throw ViewError("--model " + label + "=" + urdf + ": no log is labelled '" + label + "'");
  if (!(o.track.rate_hz > 0)) throw ViewError("--rate must be positive");

  PendingFile out(o.out);
  const ThreeJs three = load_three_js(o.three_dir);
  const HumanBand human = load_human_band(o.human_grf);
  render::MeshLibrary library(o.mesh_dirs);
  MeshTable meshes;
  std::vector<RobotEntry> robots;
  ViewSummary sum;
  for (const RunInput& in : o.runs) {
    robots.push_back(load_robot(in, o, library, meshes));
    const WalkTrack& t = robots.back().track;
    const RobotGeometry& g = robots.back().geometry;
    sum.frames.push_back(t.frame_t.size());
    log << "hallux-view: " << t.label << ": " << t.frame_t.size() << " frames of " << t.log_states << " states, t "
        << t.frame_t.front() << "-" << t.frame_t.back() << " s, " << t.outcome << "; model " << t.urdf << ", "
        << g.links_with_meshes << " of " << g.links.size() << " drawn links with meshes\n";
    for (const std::string& note : g.notes) log << "hallux-view: " << t.label << ": " << note << "\n";
    if (t.skipped_states > 0)
      log << "hallux-view: " << t.label << ": " << t.skipped_states << " states not drawable (NaN), skipped\n";
  }
  const PageData data = make_page_data(robots, meshes, human, o.track.rate_hz);
  const std::string html = make_html(o.title.empty() ? default_title(o.runs) : o.title, data.json, three);
  out.commit(html);
  sum.bytes = html.size();
  sum.three_bytes = three.core.size() + three.orbit_controls.size();
  sum.mesh_bytes = data.mesh_bytes;
  sum.frame_bytes = data.frame_bytes;
  sum.series_bytes = data.series_bytes;
  sum.mesh_triangles = data.mesh_triangles;
  log << "hallux-view: wrote " << o.out << " (" << mb(sum.bytes) << ": three.js " << mb(sum.three_bytes) << ", meshes "
      << mb(sum.mesh_bytes) << " (" << meshes.meshes().size() << " meshes, " << sum.mesh_triangles
      << " triangles), frames " << mb(sum.frame_bytes) << " at " << o.track.rate_hz << " Hz, plots "
      << mb(sum.series_bytes) << " at the log rate)\n";
  return sum;
}

}  // namespace hallux::view
