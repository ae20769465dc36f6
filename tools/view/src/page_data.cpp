#include "hallux/view/page_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "hallux/render/colors.hpp"
#include "hallux/view/binary_blob.hpp"
#include "hallux/walk_report/gait_events.hpp"

namespace hallux::view {
using nlohmann::json;

namespace {

std::string hex(const render::Rgb& c) {
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return s;
}

json palette() {
  namespace p = render::palette;
  return {{"sky", hex(p::kSky)},
          {"ground", hex(p::kGround)},
          {"grid", hex(p::kGrid)},
          {"body", hex(p::kBody)},
          {"toe", hex(p::kToe)},
          {"left_step", hex(p::kLeftStep)},
          {"right_step", hex(p::kRightStep)},
          {"com", hex(p::kCom)},
          {"icp", hex(p::kIcp)},
          {"cmp", hex(p::kCmp)},
          {"grf_foot", hex(p::kGrfFoot)},
          {"grf_toe", hex(p::kGrfToe)},
          // The page's own: knee states (joint_command_t order), robots' plot lines.
          {"knee_states", {"#2ca02c", "#1f77b4", "#d62728", "#9467bd"}},
          {"robots", {"#1f5fbf", "#c0392b", "#2e8b57", "#8e44ad", "#b8860b", "#555555"}}};
}

// A typed array; adds its size to `bytes`.
template <class T>
json blob(const std::vector<T>& v, std::size_t& bytes) {
  std::string b = base64(v);
  bytes += b.size();
  return {{"type", blob_type<T>()}, {"n", v.size()}, {"b64", std::move(b)}};
}

json pose7(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  return {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()};
}

json part_json(const Part& part) {
  json j = {{"origin", pose7(part.origin)}, {"scale", {part.scale.x(), part.scale.y(), part.scale.z()}}};
  if (part.mesh >= 0) {
    j["mesh"] = part.mesh;
    return j;
  }
  const model::Geometry& g = part.primitive;
  switch (g.type) {
    case model::GeometryType::Box: j["box"] = {g.size.x(), g.size.y(), g.size.z()}; break;
    case model::GeometryType::Sphere: j["sphere"] = g.radius; break;
    case model::GeometryType::Cylinder: j["cylinder"] = {g.radius, g.length}; break;
    case model::GeometryType::Mesh: break;
  }
  return j;
}

json events_json(const std::vector<GaitEvent>& events) {
  json out = json::array();
  for (const GaitEvent& e : events) out.push_back({e.t, e.side});
  return out;
}

json footsteps_json(const std::vector<std::vector<footstep_t>>& sets) {
  json out = json::array();
  for (const auto& set : sets) {
    json steps = json::array();
    for (const footstep_t& f : set)
      steps.push_back({{"side", f.side},
                       {"p", {f.position[0], f.position[1], f.position[2]}},
                       {"q", {f.orientation[0], f.orientation[1], f.orientation[2], f.orientation[3]}}});
    out.push_back(std::move(steps));
  }
  return out;
}

json robot_json(const RobotEntry& r, PageData& sizes) {
  const WalkTrack& t = r.track;
  json links = json::array();
  for (const LinkGeometry& lg : r.geometry.links) {
    json parts = json::array();
    for (const Part& p : lg.parts) parts.push_back(part_json(p));
    links.push_back({{"name", lg.name}, {"toe", lg.toe}, {"parts", std::move(parts)}});
  }
  json stances = json::array();
  for (const auto& [on, off] : t.left_stances) stances.push_back({on, off});
  return {
      {"label", t.label},
      {"log", t.log_path},
      {"model", t.model_name},
      {"urdf", t.urdf},
      {"has_toes", t.has_toes},
      {"body_weight_n", t.body_weight_n},
      {"outcome", t.outcome},
      {"log_states", t.log_states},
      {"skipped_states", t.skipped_states},
      {"foot", {{"length", t.foot.length}, {"width", t.foot.width}}},
      {"links", std::move(links)},
      {"frames",
       {{"count", t.frame_t.size()},
        {"t", blob(t.frame_t, sizes.frame_bytes)},
        {"poses", blob(t.poses, sizes.frame_bytes)},
        {"overlays", blob(t.overlays, sizes.frame_bytes)},
        {"knee_state", blob(t.knee_state, sizes.frame_bytes)},
        {"footstep_set", blob(t.footstep_set, sizes.frame_bytes)}}},
      {"footstep_sets", footsteps_json(t.footstep_sets)},
      {"series",
       {{"t", blob(t.series_t, sizes.series_bytes)},
        {"knee_left", blob(t.knee_left, sizes.series_bytes)},
        {"com_z", blob(t.com_z, sizes.series_bytes)},
        {"grf_z_bw", blob(t.grf_z_bw, sizes.series_bytes)},
        {"grf_x_bw", blob(t.grf_x_bw, sizes.series_bytes)}}},
      {"heel_strikes", events_json(t.heel_strikes)},
      {"toe_offs", events_json(t.toe_offs)},
      {"left_stances", std::move(stances)},
  };
}

}  // namespace

PageData make_page_data(const std::vector<RobotEntry>& robots, const MeshTable& meshes, const HumanBand& human,
                        double rate_hz) {
  PageData out;
  json meshes_json = json::array();
  for (size_t i = 0; i < meshes.meshes().size(); ++i) {
    const render::TriangleMesh& m = meshes.meshes()[i];
    out.mesh_triangles += m.triangles();
    meshes_json.push_back({{"key", meshes.keys()[i]},
                           {"positions", blob(m.positions, out.mesh_bytes)},
                           {"normals", blob(m.normals, out.mesh_bytes)},
                           {"indices", blob(m.indices, out.mesh_bytes)}});
  }
  json robots_json = json::array();
  for (const RobotEntry& r : robots) robots_json.push_back(robot_json(r, out));
  const grf::Profile& h = human.profile;
  json knee_names = json::array();
  for (int s = 0; s < 4; ++s) knee_names.push_back(walk_report::knee_state_name(s));
  const json doc = {
      {"format", 1},
      {"generator", "hallux-view"},
      {"rate_hz", rate_hz},
      {"palette", palette()},
      {"overlay",
       {{"com", overlay::kCom},
        {"icp", overlay::kIcp},
        {"icp_des", overlay::kIcpDes},
        {"cop", overlay::kCop},
        {"cmp_des", overlay::kCmpDes},
        {"wrench", overlay::kWrench},
        {"wrench_stride", overlay::kWrenchStride},
        {"knee", overlay::kKnee},
        {"floats", overlay::kFloats}}},
      {"knee_states", knee_names},
      {"human",
       {{"description", human.description},
        {"has_spread", human.has_spread},
        {"percent", h.percent},
        {"vertical_mean", h.vertical_mean},
        {"vertical_sd", h.vertical_sd},
        {"fore_aft_mean", h.fore_aft_mean},
        {"fore_aft_sd", h.fore_aft_sd}}},
      {"meshes", std::move(meshes_json)},
      {"robots", std::move(robots_json)},
  };
  // Paths in a log are bytes; a non-UTF-8 one must not stop the page.
  out.json = doc.dump(-1, ' ', false, json::error_handler_t::replace);
  return out;
}

}  // namespace hallux::view
