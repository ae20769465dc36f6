// The camera model the tests and overlays rely on.
#include <gtest/gtest.h>

#include "hallux/render/camera.hpp"
#include "hallux/render/image.hpp"

using namespace hallux::render;

TEST(Camera, TargetProjectsToImageCentre) {
  for (View v : {View::Side, View::Front, View::ThreeQuarter}) {
    CameraParams p;
    p.view = v;
    const Camera c = Camera::following(p, Eigen::Vector3d(1.0, 0.2, 0.9), 640, 480);
    const Eigen::Vector2d px = c.project(Eigen::Vector3d(1.0, 0.2, p.target_height));
    EXPECT_NEAR(px.x(), 320.0, 1e-9) << view_name(v);
    EXPECT_NEAR(px.y(), 240.0, 1e-9) << view_name(v);
    EXPECT_NEAR((c.eye - c.target).norm(), p.distance, 1e-12);
  }
}

TEST(Camera, SideViewWalkingRunsLeftToRightAndUpIsUp) {
  CameraParams p;
  const Camera c = Camera::following(p, Eigen::Vector3d::Zero(), 640, 480);
  const Eigen::Vector2d o = c.project(Eigen::Vector3d(0, 0, 0.85));
  EXPECT_GT(c.project(Eigen::Vector3d(0.5, 0, 0.85)).x(), o.x() + 50);
  EXPECT_LT(c.project(Eigen::Vector3d(0, 0, 1.5)).y(), o.y() - 50);
  // 40 degree vertical field: a 1 m pole at the target spans ~ 480 / (2 * 4 tan 20deg) px.
  const double span = c.project(Eigen::Vector3d(0, 0, 0.35)).y() - c.project(Eigen::Vector3d(0, 0, 1.35)).y();
  EXPECT_NEAR(span, 480.0 / (2 * 4.0 * std::tan(20.0 * M_PI / 180.0)), 8.0);
}

TEST(Camera, ParseView) {
  EXPECT_EQ(parse_view("three-quarter"), View::ThreeQuarter);
  EXPECT_THROW(parse_view("top"), RenderError);
}
