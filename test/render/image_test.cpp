// Images of a known standing pose: where the robot is, that it stands on the
// ground, that it is drawn the same way twice, and where the toe colour shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "hallux/model/kinematics.hpp"
#include "hallux/render/frame_renderer.hpp"
#include "hallux/render/png_writer.hpp"
#include "hallux/render/standing_state.hpp"
#include "hallux/render/state_pose.hpp"
#include "render_test_util.hpp"

using namespace hallux::render;
using namespace render_test;
namespace hm = hallux::model;

namespace {
constexpr int kW = 640, kH = 480;

struct Scene {
  hm::RobotModel model;
  MeshLibrary meshes;
  std::unique_ptr<FrameRenderer> renderer;
  hallux::robot_state_t state;
  std::vector<Eigen::Isometry3d> links;

  Scene(const std::string& urdf, MeshMode mode, const std::map<std::string, double>& q = {})
      : model(hm::load_urdf(urdf)) {
    renderer = std::make_unique<FrameRenderer>(model, mode, meshes, kW, kH);
    state = standing_state(model, q);
    StatePoser poser(model);
    EXPECT_TRUE(poser.link_poses(state, links));
  }
  Image render(RenderOptions o) {
    const OverlayData ov = make_overlays(&state, nullptr, nullptr);
    return renderer->render(links, &ov, o);
  }
  // Robot silhouette: robot-on minus robot-off, no shadow, no overlays.
  Mask silhouette(RenderOptions o = {}) {
    o.shadow = false;
    o.overlays = false;
    Image with = render(o);
    o.robot = false;
    Image without = render(o);
    return difference(with, without);
  }
};

// Keep a copy of what the tests looked at, for a human to open.
void save(const Image& im, const std::string& name) {
  const std::string dir = std::string(HALLUX_BINARY_DIR) + "/test/render/images";
  std::filesystem::create_directories(dir);
  write_png(dir + "/" + name, im);
}
}  // namespace

TEST(RenderImage, StandingSilhouetteIsWhereTheCameraSaysAndFeetTouchTheGround) {
  Scene sc(flat_model(), MeshMode::Off, bent_knee_pose(0.4));
  const Mask m = sc.silhouette();
  save(sc.render({}), "standing_flat_primitives.png");

  // 640x480, 4 m away, 40 deg vertical field: ~165 px per metre, so a 1.8 m,
  // ~0.3 m wide humanoid from the side covers roughly 10-20 thousand pixels.
  EXPECT_GT(m.count, 6000);
  EXPECT_LT(m.count, 40000);

  const Camera cam = FrameRenderer::follow_camera(sc.links, RenderOptions{});
  // The pelvis origin is inside the pelvis: its projection is on the silhouette.
  const Eigen::Vector2d pelvis = cam.project(sc.links[0].translation());
  EXPECT_TRUE(m.at(static_cast<int>(pelvis.x()), static_cast<int>(pelvis.y())))
      << "pelvis projects to " << pelvis.transpose();
  // and the silhouette is centred on it horizontally (within 40 px ~ 0.25 m).
  EXPECT_NEAR(0.5 * (m.min_x + m.max_x), pelvis.x(), 40.0);

  // Feet on the ground: the lowest robot pixel is where the camera puts the
  // lowest projected sole contact point (all at z = 0), within 3 px.
  double sole_bottom = 0.0;
  for (const hm::ContactPoint& c : sc.model.contacts)
    sole_bottom = std::max(sole_bottom, cam.project(sc.links[c.link] * c.sole_point()).y());
  EXPECT_NEAR(m.max_y, sole_bottom, 3.0);
  // Head at the top: about 1.75 m above the soles (165 px/m), within 25 px.
  EXPECT_NEAR(m.max_y - m.min_y, 1.75 * kH / (2 * 4.0 * std::tan(20.0 * M_PI / 180.0)), 30.0);
}

TEST(RenderImage, SameStateTwiceGivesIdenticalPixels) {
  Scene sc(flat_model(), MeshMode::Auto, bent_knee_pose(0.3));
  RenderOptions o;
  o.camera.view = View::ThreeQuarter;
  o.joint_axes = true;
  const Image a = sc.render(o);
  const Image b = sc.render(o);
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  EXPECT_TRUE(a.rgb == b.rgb);
  save(a, "standing_flat_three_quarter.png");
}

TEST(RenderImage, MeshesLandWhereThePrimitivesAre) {
  if (!MeshLibrary::loader_available()) GTEST_SKIP() << "built without assimp";
  MeshLibrary probe;
  if (!probe.resolve("package://atlas_description/meshes_v3/pelvis.stl"))
    GTEST_SKIP() << "Atlas meshes not installed (dart-doc)";
  Scene boxes(flat_model(), MeshMode::Off);
  Scene meshes(flat_model(), MeshMode::On);
  EXPECT_EQ(meshes.renderer->drawables().links_with_meshes(), 28);  // every link but the head
  const Mask a = boxes.silhouette(), b = meshes.silhouette();
  int both = 0, either = 0;
  for (size_t i = 0; i < a.on.size(); ++i) {
    both += a.on[i] && b.on[i];
    either += a.on[i] || b.on[i];
  }
  // Boxes are the meshes' bounding boxes, so they cover more, but a mesh in
  // the wrong frame would drop the overlap far below this.
  EXPECT_GT(static_cast<double>(both) / either, 0.55);
  EXPECT_GT(b.count, 0.5 * a.count);
  EXPECT_NEAR(b.max_y, a.max_y, 3.0);  // the mesh soles are on the ground too
  save(meshes.render({}), "standing_flat_meshes.png");
}

TEST(RenderImage, ToeColourOnlyOnTheToeModel) {
  for (MeshMode mode : {MeshMode::Off, MeshMode::Auto}) {
    Scene flat(flat_model(), mode);
    for (View v : {View::Side, View::ThreeQuarter}) {
      RenderOptions o;
      o.camera.view = v;
      EXPECT_EQ(count_toe_pixels(flat.render(o)), 0) << "flat model, view " << view_name(v);
    }
  }
  if (!have_toe_model()) GTEST_SKIP() << toe_model() << " not there yet";
  for (MeshMode mode : {MeshMode::Off, MeshMode::Auto}) {
    Scene toe(toe_model(), mode);
    ASSERT_TRUE(toe.model.has_toes());
    RenderOptions o;
    o.camera.view = View::ThreeQuarter;
    const Image im = toe.render(o);
    save(im, mode == MeshMode::Off ? "standing_toe_primitives.png" : "standing_toe_auto.png");
    // Two toe links, each ~0.065 x 0.13 m seen obliquely at ~165 px/m: a few
    // hundred pixels at least.
    EXPECT_GT(count_toe_pixels(im), 150);
    // and they are at the front of the feet: every toe pixel is in the lower
    // eighth of the image's robot (near the ground).
    const Mask m = toe.silhouette(o);
    int high = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        if (is_toe_colour(im.at(x, y)) && y < m.max_y - (m.max_y - m.min_y) / 8) ++high;
    EXPECT_EQ(high, 0);
  }
}

TEST(RenderImage, UnknownJointNameIsAClearError) {
  hm::RobotModel model = hm::load_urdf(flat_model());
  hallux::robot_state_t s = standing_state(model);
  s.joint_name[3] = "l_leg_toe_typo";
  StatePoser poser(model);
  std::vector<Eigen::Isometry3d> links;
  try {
    poser.link_poses(s, links);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("l_leg_toe_typo"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--model"), std::string::npos) << e.what();
  }
  // A NaN state is skipped with a reason, not thrown.
  s = standing_state(model);
  s.q[0] = NAN;
  std::string why;
  EXPECT_FALSE(poser.link_poses(s, links, &why));
  EXPECT_NE(why.find("not finite"), std::string::npos);
}

TEST(RenderImage, ToeLinkTurnsWithItsJoint) {
  if (!have_toe_model()) GTEST_SKIP() << toe_model() << " not there yet";
  // Close side view of the feet: ~480 px per metre, so the 6.6 cm toe link
  // is ~30 px long.  Bending it 0.75 rad (tip down; the robot is lifted onto
  // the tip) must move the toe pixels: their overlap with the flat toe's
  // pixels drops clearly below 1 (an unmoved toe gives exactly 1).
  RenderOptions o;
  o.camera.distance = 1.3;
  o.camera.target_height = 0.15;
  o.overlays = false;
  auto toe_box = [](const Image& im) {
    int lo = im.height, hi = -1, n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        if (is_toe_colour(im.at(x, y))) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
          ++n;
        }
    return std::pair{n, hi - lo + 1};
  };
  for (MeshMode mode : {MeshMode::Off, MeshMode::Auto}) {
    Scene flat(toe_model(), mode);
    Scene bent(toe_model(), mode, {{"l_leg_toe", 0.75}, {"r_leg_toe", 0.75}});
    const Image im0 = flat.render(o), im1 = bent.render(o);
    const auto [n0, h0] = toe_box(im0);
    const auto [n1, h1] = toe_box(im1);
    if (mode == MeshMode::Auto) {
      save(im0, "toe_flat_close.png");
      save(im1, "toe_bent_close.png");
    }
    EXPECT_GT(n0, 200) << "mode " << int(mode);
    EXPECT_GT(n1, 200) << "mode " << int(mode);
    int both = 0, either = 0;
    for (int y = 0; y < im0.height; ++y)
      for (int x = 0; x < im0.width; ++x) {
        const bool a = is_toe_colour(im0.at(x, y)), b = is_toe_colour(im1.at(x, y));
        both += a && b;
        either += a || b;
      }
    const double iou = static_cast<double>(both) / either;
    EXPECT_LT(iou, 0.85) << "toe masks overlap " << iou << "; heights " << h0 << ", " << h1 << " px";
    EXPECT_GT(h1, h0) << "a tilted toe link is taller in the picture";
  }
}

TEST(RenderImage, StandsOnATerrainBlock) {
  // The standing state 0.2 m up, on a block wide enough to fill the view's foreground.
  Scene sc(flat_model(), MeshMode::Off);
  sc.state.base_position[2] += 0.2;
  StatePoser poser(sc.model);
  ASSERT_TRUE(poser.link_poses(sc.state, sc.links));
  const Image ground = sc.render({});
  sc.renderer->set_terrain(hallux::terrain::Terrain({{-3.0, 3.0, -3.0, 3.0, 0.2}}, "block"));
  const Image block = sc.render({});
  save(block, "standing_on_block.png");
  // The foreground is the block's top colour now, the ground's before.
  // Colour distance of a pixel from a palette colour, in units of 1/255.
  const auto distance = [](const Image& im, int x, int y, const Rgb& c) {
    const size_t i = 3 * (static_cast<size_t>(y) * im.width + x);
    return std::abs(im.rgb[i] - 255.0 * c.r) + std::abs(im.rgb[i + 1] - 255.0 * c.g) +
           std::abs(im.rgb[i + 2] - 255.0 * c.b);
  };
  // Rows are top-down: row kH - 5 is near the bottom of the picture.
  EXPECT_LT(distance(block, kW / 2, kH - 5, palette::kBlock), 6.0);
  EXPECT_LT(distance(ground, kW / 2, kH - 5, palette::kGround), 6.0);
  // The feet rest on the block: the silhouette's lowest pixel is the soles' projection.
  const Mask m = sc.silhouette();
  const Camera cam = FrameRenderer::follow_camera(sc.links, RenderOptions{});
  double sole_bottom = 0.0;
  for (const hm::ContactPoint& c : sc.model.contacts)
    sole_bottom = std::max(sole_bottom, cam.project(sc.links[c.link] * c.sole_point()).y());
  EXPECT_NEAR(m.max_y, sole_bottom, 3.0);
}
