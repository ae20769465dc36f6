#include "hallux/render/scene.hpp"

#include <GL/gl.h>

#include <cmath>

#include "hallux/terrain/terrain_cells.hpp"

namespace hallux::render {
namespace {
// Key light direction (towards the light), world: high, in front and to the
// robot's right, so the side view is lit and the shadow falls behind-left.
const Eigen::Vector3d kKeyLight = Eigen::Vector3d(0.35, -0.45, 1.0).normalized();
// Fill light fixed to the camera (eye coordinates: slightly above the eye),
// so whatever faces the camera is lit in every view.
const Eigen::Vector3d kHeadLight = Eigen::Vector3d(0.2, 0.5, 1.0).normalized();

void set_colour(const Rgb& c, float fade = 0.0f) {
  const Rgb& s = palette::kSky;
  glColor3f(c.r + fade * (s.r - c.r), c.g + fade * (s.g - c.g), c.b + fade * (s.b - c.b));
}
}  // namespace

void begin_frame(const Camera& camera) {
  glClearColor(palette::kSky.r, palette::kSky.g, palette::kSky.b, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glViewport(0, 0, camera.width, camera.height);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d P = camera.projection_matrix();
  glLoadMatrixd(P.data());
  glMatrixMode(GL_MODELVIEW);
  // The headlight is placed with an identity modelview: eye coordinates.
  glLoadIdentity();
  const GLfloat head_pos[] = {float(kHeadLight.x()), float(kHeadLight.y()), float(kHeadLight.z()), 0.0f};
  const GLfloat head_col[] = {0.50f, 0.50f, 0.52f, 1.0f};
  const GLfloat no_spec[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, head_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, head_col);
  glLightfv(GL_LIGHT1, GL_SPECULAR, no_spec);
  glEnable(GL_LIGHT1);
  const Eigen::Matrix4d V = camera.view_matrix();
  glLoadMatrixd(V.data());

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // meshes' winding is not trusted; two-sided lighting instead
  glShadeModel(GL_SMOOTH);
  glEnable(GL_NORMALIZE);  // mesh scale and the arrow's matrices are not all rigid

  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ambient[] = {0.28f, 0.28f, 0.28f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  // The key light is placed with the view matrix loaded: a world direction.
  const GLfloat key_pos[] = {float(kKeyLight.x()), float(kKeyLight.y()), float(kKeyLight.z()), 0.0f};
  const GLfloat key_col[] = {0.60f, 0.60f, 0.57f, 1.0f};
  const GLfloat spec[] = {0.25f, 0.25f, 0.25f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_col);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glEnable(GL_LIGHT0);

  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat mat_spec[] = {0.3f, 0.3f, 0.3f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

void draw_ground(const Eigen::Vector3d& centre, const terrain::Terrain& terrain, double half_extent, double spacing) {
  // Snap to the grid so lines stay fixed in the world as the camera follows.
  const double cx = std::round(centre.x() / spacing) * spacing;
  const double cy = std::round(centre.y() / spacing) * spacing;
  const terrain::CellMap map =
      terrain::terrain_cells(terrain, cx - half_extent, cx + half_extent, cy - half_extent, cy + half_extent);

  glDisable(GL_LIGHTING);
  // Push the floor back a little in depth so lines, shadow and markers drawn
  // on it win the depth test without z-fighting.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 2.0f);
  glBegin(GL_QUADS);
  for (const terrain::Cell& c : map.cells) {
    set_colour(c.box < 0 ? palette::kGround : palette::kBlock);
    glVertex3d(c.x0, c.y0, c.height);
    glVertex3d(c.x1, c.y0, c.height);
    glVertex3d(c.x1, c.y1, c.height);
    glVertex3d(c.x0, c.y1, c.height);
  }
  set_colour(palette::kBlockSide);
  for (const terrain::Wall& w : map.walls) {
    glVertex3d(w.x0, w.y0, w.low);
    glVertex3d(w.x1, w.y1, w.low);
    glVertex3d(w.x1, w.y1, w.high);
    glVertex3d(w.x0, w.y0, w.high);
  }
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);

  // World-fixed grid lines on every cell's top.
  set_colour(palette::kGrid);
  glLineWidth(1.0f);
  glBegin(GL_LINES);
  for (const terrain::Cell& c : map.cells) {
    for (double x = std::ceil(c.x0 / spacing - 1e-9) * spacing; x <= c.x1 + 1e-9; x += spacing) {
      glVertex3d(x, c.y0, c.height);
      glVertex3d(x, c.y1, c.height);
    }
    for (double y = std::ceil(c.y0 / spacing - 1e-9) * spacing; y <= c.y1 + 1e-9; y += spacing) {
      glVertex3d(c.x0, y, c.height);
      glVertex3d(c.x1, y, c.height);
    }
  }
  glEnd();
  glEnable(GL_LIGHTING);
}

void draw_robot(const model::RobotModel& model, const RobotDrawables& drawables, const RobotPose& pose) {
  glEnable(GL_LIGHTING);
  for (size_t i = 0; i < model.links.size(); ++i) {
    const int link = static_cast<int>(i);
    const bool toe = link == model.toe_link[0] || link == model.toe_link[1];
    set_colour(toe ? palette::kToe : palette::kBody, pose.fade);
    drawables.draw_link(link, pose.links[i]);
  }
}

void draw_shadow(const model::RobotModel& model, const RobotDrawables& drawables, const RobotPose& pose,
                 double ground) {
  // Projection onto the plane z = g along the key light: p' = p - ((p_z - g) / l_z) l.
  const Eigen::Vector3d& l = kKeyLight;
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  S(0, 2) = -l.x() / l.z();
  S(1, 2) = -l.y() / l.z();
  S(2, 2) = 0.0;
  S(0, 3) = ground * l.x() / l.z();
  S(1, 3) = ground * l.y() / l.z();
  S(2, 3) = ground;
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glDepthMask(GL_FALSE);
  glColor4f(0.0f, 0.0f, 0.0f, 0.28f * (1.0f - pose.fade));
  glPushMatrix();
  glMultMatrixd(S.data());
  for (size_t i = 0; i < model.links.size(); ++i) drawables.draw_link(static_cast<int>(i), pose.links[i]);
  glPopMatrix();
  glDepthMask(GL_TRUE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_LIGHTING);
}

void draw_joint_axes(const model::RobotModel& model, const RobotPose& pose, double length) {
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);  // axes sit inside the links; show them through
  glLineWidth(2.0f);
  set_colour(palette::kJointAxis);
  glBegin(GL_LINES);
  for (const model::Joint& j : model.joints) {
    const Eigen::Isometry3d X = pose.links[j.parent_link] * j.origin;
    const Eigen::Vector3d a = X.linear() * j.axis;
    const Eigen::Vector3d p0 = X.translation() - 0.5 * length * a;
    const Eigen::Vector3d p1 = X.translation() + 0.5 * length * a;
    glVertex3d(p0.x(), p0.y(), p0.z());
    glVertex3d(p1.x(), p1.y(), p1.z());
  }
  glEnd();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
}

}  // namespace hallux::render
