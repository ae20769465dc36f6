// The page hallux-view writes, read back: its data is the log's (exact
// times, poses, overlays, knee states, plan, series, heel strikes), its
// meshes are shared and cut as the renderer cuts them, and everything is
// inline.
#include <glib.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/mesh_library.hpp"
#include "hallux/view/binary_blob.hpp"
#include "hallux/view/mesh_cut.hpp"
#include "hallux/view/robot_geometry.hpp"
#include "hallux/view/view_app.hpp"
#include "synthetic_log.hpp"

using namespace hallux;
using namespace hallux::view;
using namespace hallux::view::test;
using nlohmann::json;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

json page_json(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"hallux-data\">";
  const size_t a = html.find(open);
  const size_t b = html.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  return json::parse(html.substr(a + open.size(), b - a - open.size()));
}

// A typed array of the page, decoded (GLib's base64 decoder, the inverse of
// the writer's encoder).
template <class T>
std::vector<T> blob(const json& j) {
  gsize n = 0;
  guchar* bytes = g_base64_decode(j.at("b64").get<std::string>().c_str(), &n);
  std::vector<T> v(n / sizeof(T));
  std::memcpy(v.data(), bytes, v.size() * sizeof(T));
  g_free(bytes);
  EXPECT_EQ(v.size(), j.at("n").get<size_t>());
  EXPECT_EQ(j.at("type").get<std::string>(), blob_type<T>());
  return v;
}

struct Page {
  std::string html;
  json data;
  ViewSummary summary;
};

Page write_page(const std::string& name, const std::vector<RunInput>& runs, double rate = 100.0) {
  ViewOptions o;
  o.runs = runs;
  o.out = (temp_dir("pages") / (name + ".html")).string();
  o.track.rate_hz = rate;
  std::ostringstream log;
  Page p;
  p.summary = write_view(o, log);
  p.html = read(o.out);
  p.data = page_json(p.html);
  return p;
}

const model::RobotModel& flat_model() {
  static const model::RobotModel m = model::load_urdf(flat_urdf());
  return m;
}

std::string flat_log(const std::string& name, const SyntheticLog& spec = {}) {
  return write_log((temp_dir("logs") / (name + ".lcmlog")).string(), flat_model(), spec);
}

}  // namespace

TEST(Page, FramesAreExactLoggedStatesAtTheRate) {
  const Page p = write_page("frames", {{"flat", flat_log("frames"), "--flat"}});
  const json& r = p.data.at("robots").at(0);
  EXPECT_EQ(r.at("label"), "flat");
  EXPECT_EQ(r.at("log_states"), 1201);
  const auto t = blob<double>(r.at("frames").at("t"));
  ASSERT_EQ(t.size(), 121u);  // 0 .. 1.2 s every 10 ms
  for (size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], static_cast<double>(10000 * i) * 1e-6) << i;
  EXPECT_EQ(p.data.at("rate_hz"), 100.0);

  // Root pose (the first drawn link) is the state's pelvis: x = 0.3 m/s * t.
  const size_t links = r.at("links").size();
  EXPECT_EQ(r.at("links").at(0).at("name"), flat_model().links[0].name);
  const auto poses = blob<float>(r.at("frames").at("poses"));
  ASSERT_EQ(poses.size(), t.size() * links * 7);
  for (size_t i = 0; i < t.size(); i += 20) {
    EXPECT_NEAR(poses[i * links * 7], 0.3 * t[i], 1e-6);
    EXPECT_NEAR(poses[i * links * 7 + 6], 1.0, 1e-6);  // quaternion w: upright
  }
}

TEST(Page, GaitEventsAreFramesToo) {
  SyntheticLog spec;
  spec.lift = 0.3037;  // off the 10 ms grid: toe-off at 0.304 (the first state off the ground)
  spec.land = 0.6053;  // heel strike at 0.606
  const Page p = write_page("events", {{"flat", flat_log("events", spec), "--flat"}});
  const json& r = p.data.at("robots").at(0);
  const auto t = blob<double>(r.at("frames").at("t"));
  ASSERT_EQ(t.size(), 123u);  // the grid's 121 and the two events
  const double strike = r.at("heel_strikes").at(0).at(0), toe_off = r.at("toe_offs").at(0).at(0);
  EXPECT_NEAR(strike, 0.606, 1e-9);
  EXPECT_NEAR(toe_off, 0.304, 1e-9);
  EXPECT_NE(std::find(t.begin(), t.end(), strike), t.end());
  EXPECT_NE(std::find(t.begin(), t.end(), toe_off), t.end());
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
}

TEST(Page, OverlaysKneeStatesAndPlanFollowTheLog) {
  const Page p = write_page("overlays", {{"flat", flat_log("overlays"), "--flat"}});
  const json& r = p.data.at("robots").at(0);
  const json& L = p.data.at("overlay");
  const int floats = L.at("floats");
  const auto t = blob<double>(r.at("frames").at("t"));
  const auto o = blob<float>(r.at("frames").at("overlays"));
  const auto ks = blob<std::int8_t>(r.at("frames").at("knee_state"));
  const auto fs = blob<std::int32_t>(r.at("frames").at("footstep_set"));
  ASSERT_EQ(o.size(), t.size() * floats);
  const int wrench = L.at("wrench"), stride = L.at("wrench_stride");
  const double weight = flat_model().total_mass() * 9.81;
  for (size_t i = 0; i < t.size(); ++i) {
    const float* f = &o[i * floats];
    const float com_x = f[L.at("com").get<int>()];
    EXPECT_NEAR(f[L.at("icp_des").get<int>()], com_x + 0.05, 1e-5);
    EXPECT_NEAR(f[L.at("cmp_des").get<int>()], com_x + 0.02, 1e-5);
    const bool left_up = t[i] >= 0.3 && t[i] < 0.6;
    // Left foot GRF: half the weight straight up, or nothing while lifted.
    if (left_up)
      EXPECT_TRUE(std::isnan(f[wrench + 4]));
    else
      EXPECT_NEAR(f[wrench + 4], 0.5 * weight, 1e-2 * weight);
    EXPECT_NEAR(f[wrench + 2 * stride + 4], 0.5 * weight, 1e-2 * weight);  // right foot
    EXPECT_TRUE(std::isnan(f[wrench + stride + 4]));                       // no toe link
    EXPECT_EQ(ks[2 * i], knee_state(t[i])) << t[i];
    EXPECT_EQ(ks[2 * i + 1], 3 - knee_state(t[i]));
    const auto& set = r.at("footstep_sets").at(fs[i]);
    EXPECT_EQ(set.at(0).at("p").at(0).get<double>(), footstep_x(t[i]));
  }
  EXPECT_EQ(r.at("footstep_sets").size(), 2u);  // the plan changed once
}

TEST(Page, PlotsHaveEveryStateAndTheHeelStrike) {
  const Page p = write_page("series", {{"flat", flat_log("series"), "--flat"}});
  const json& r = p.data.at("robots").at(0);
  const auto t = blob<double>(r.at("series").at("t"));
  const auto knee = blob<float>(r.at("series").at("knee_left"));
  const auto grf_z = blob<float>(r.at("series").at("grf_z_bw"));
  ASSERT_EQ(t.size(), 1201u);
  for (size_t i = 0; i < t.size(); i += 50) {
    EXPECT_NEAR(knee[i], knee_angle(t[i]), 1e-6);
    EXPECT_NEAR(grf_z[i], t[i] >= 0.3 && t[i] < 0.6 ? 0.0 : 0.5, 1e-3);
  }
  ASSERT_EQ(r.at("heel_strikes").size(), 1u);
  EXPECT_NEAR(r.at("heel_strikes").at(0).at(0).get<double>(), 0.6, 1e-9);
  EXPECT_EQ(r.at("heel_strikes").at(0).at(1), 0);
  // The human reference: a curve over % stance, in BW.
  const json& h = p.data.at("human");
  EXPECT_EQ(h.at("percent").size(), h.at("vertical_mean").size());
  EXPECT_NEAR(h.at("vertical_mean").at(25).get<double>(), 1.10, 1e-6);
}

TEST(Page, EverythingIsInline) {
  const Page p = write_page("inline", {{"flat", flat_log("inline"), "--flat"}});
  EXPECT_EQ(count(p.html, "<script"), count(p.html, "</script>"));
  EXPECT_EQ(count(p.html, "<script src"), 0u);
  EXPECT_EQ(count(p.html, "<link"), 0u);
  EXPECT_NE(p.html.find("REVISION=\"111\""), std::string::npos);  // three.js r111 itself
  EXPECT_NE(p.html.find("OrbitControls"), std::string::npos);
  for (const char* script : {"base.js", "data.js", "scene.js", "plots.js", "player.js", "main.js"})
    EXPECT_NE(p.html.find(std::string("/* ") + script + " */"), std::string::npos) << script;
  EXPECT_EQ(p.html.find("{{"), std::string::npos);
  EXPECT_EQ(p.summary.bytes, p.html.size());
  // three.js is about 0.9 MB; this page is that plus the meshes and 1.2 s.
  EXPECT_GT(p.summary.three_bytes, 800000u);
  EXPECT_LT(p.summary.bytes, p.summary.three_bytes + p.summary.mesh_bytes + 1000000u);
}

TEST(Page, RobotsShareMeshesAndTheToeModelsFootIsCutAtTheToeJoint) {
  if (!render::MeshLibrary::loader_available() || !render::MeshLibrary().resolve("package://x/l_foot.stl"))
    GTEST_SKIP() << "no Atlas meshes (install dart-doc; hallux needs assimp)";
  const std::string log = flat_log("shared");
  const Page one = write_page("one", {{"a", log, "LOG"}});
  const Page two = write_page("two", {{"a", log, "LOG"}, {"b", log, "LOG"}});
  EXPECT_GT(one.data.at("meshes").size(), 10u);
  EXPECT_EQ(two.data.at("meshes").size(), one.data.at("meshes").size());
  EXPECT_EQ(two.summary.mesh_bytes, one.summary.mesh_bytes);

  const model::RobotModel toe = model::load_urdf(toe_urdf());
  render::MeshLibrary library;
  MeshTable table;
  const RobotGeometry g = build_geometry(toe, render::MeshMode::Auto, library, table);
  for (int side = 0; side < 2; ++side) {
    const auto& heel_name = toe.links[static_cast<size_t>(toe.foot_link[side])].name;
    const auto& toe_name = toe.links[static_cast<size_t>(toe.toe_link[side])].name;
    const LinkGeometry *heel = nullptr, *tip = nullptr;
    for (const LinkGeometry& lg : g.links) {
      if (lg.name == heel_name) heel = &lg;
      if (lg.name == toe_name) tip = &lg;
    }
    ASSERT_TRUE(heel && tip);
    EXPECT_TRUE(tip->toe);
    ASSERT_EQ(tip->parts.size(), 1u);
    ASSERT_GE(tip->parts[0].mesh, 0);
    // The two halves are the whole foot mesh (area) and meet at the joint.
    std::optional<std::string> path;
    for (const model::Geometry& v : toe.links[static_cast<size_t>(toe.foot_link[side])].visuals)
      if (v.type == model::GeometryType::Mesh) path = library.resolve(v.mesh_filename);
    ASSERT_TRUE(path);
    const double whole = surface_area(library.load(*path));
    const double halves = surface_area(table.meshes()[static_cast<size_t>(heel->parts.at(0).mesh)]) +
                          surface_area(table.meshes()[static_cast<size_t>(tip->parts[0].mesh)]);
    EXPECT_NEAR(halves, whole, 1e-4 * whole);
    for (size_t v = 0; v < table.meshes()[static_cast<size_t>(tip->parts[0].mesh)].positions.size(); v += 3)
      EXPECT_GE(table.meshes()[static_cast<size_t>(tip->parts[0].mesh)].positions[v], -1e-5f);
  }
}
