#include "hallux/render/overlays.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "hallux/render/colors.hpp"
#include "hallux/render/shapes.hpp"

namespace hallux::render {

std::optional<Eigen::Vector2d> centre_of_pressure(const double w[6], double min_fz, double h) {
  if (!(w[2] > min_fz)) return std::nullopt;  // also rejects NaN
  return Eigen::Vector2d((h * w[0] - w[4]) / w[2], (w[3] + h * w[1]) / w[2]);
}

std::optional<Eigen::Vector2d> measured_icp(const robot_state_t& s, double g) {
  if (!(s.com[2] > 0.05)) return std::nullopt;  // fallen or bogus: omega undefined
  const double omega = std::sqrt(g / s.com[2]);
  return Eigen::Vector2d(s.com[0] + s.com_velocity[0] / omega, s.com[1] + s.com_velocity[1] / omega);
}

std::optional<Eigen::Vector2d> measured_cop(const robot_state_t& s) {
  double net[6] = {0, 0, 0, 0, 0, 0};
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < 6; ++k) net[k] += s.foot_wrench[side][k] + s.toe_wrench[side][k];
  return centre_of_pressure(net);
}

FootOutline FootOutline::from_model(const model::RobotModel& model) {
  FootOutline out;
  // Sole points of the left foot in its own frame (toe link placed at q = 0).
  const int foot = model.foot_link[0];
  double lo_x = std::numeric_limits<double>::max(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  int n = 0;
  for (const model::ContactPoint& c : model.contacts) {
    if (c.foot != 0) continue;
    Eigen::Vector3d p = c.sole_point();
    if (c.link != foot && model.links[c.link].parent_joint >= 0)
      p = model.joints[model.links[c.link].parent_joint].origin * p;
    lo_x = std::min(lo_x, p.x() - c.radius);
    hi_x = std::max(hi_x, p.x() + c.radius);
    lo_y = std::min(lo_y, p.y() - c.radius);
    hi_y = std::max(hi_y, p.y() + c.radius);
    ++n;
  }
  if (n >= 3) {
    out.length = hi_x - lo_x;
    out.width = hi_y - lo_y;
  }
  return out;
}

OverlayData make_overlays(const robot_state_t* state, const walking_plan_t* plan, const footstep_plan_t* steps,
                          const terrain::Terrain& ground) {
  OverlayData d;
  d.ground = ground;
  if (state) {
    if (std::isfinite(state->com[0]) && std::isfinite(state->com[1]))
      d.com = Eigen::Vector2d(state->com[0], state->com[1]);
    d.icp = measured_icp(*state);
    d.cop = measured_cop(*state);
    for (int side = 0; side < 2; ++side) {
      for (int toe = 0; toe < 2; ++toe) {
        const double* w = toe ? state->toe_wrench[side] : state->foot_wrench[side];
        auto p = centre_of_pressure(w);
        if (!p) continue;
        // On terrain: the CoP on the plane of the ground under it.
        const double h = ground.height(p->x(), p->y());
        if (h != 0.0) p = centre_of_pressure(w, 10.0, h);
        d.grf.push_back(GrfArrow{Eigen::Vector3d(p->x(), p->y(), h), Eigen::Vector3d(w[0], w[1], w[2]), toe == 1});
      }
    }
  }
  if (plan) {
    d.icp_des = Eigen::Vector2d(plan->icp_des[0], plan->icp_des[1]);
    d.cmp_des = Eigen::Vector2d(plan->cmp_des[0], plan->cmp_des[1]);
    d.footsteps = plan->footsteps;
  }
  if (d.footsteps.empty() && steps) d.footsteps = steps->steps;
  return d;
}

namespace {
float g_alpha = 1.0f;  // set per pass by draw_ground_overlays
void colour(const Rgb& c) { glColor4f(c.r, c.g, c.b, g_alpha); }

// Flat marker on the ground, z above it (a hair above the grid).
void marker(const Eigen::Vector2d& p, const Rgb& c, bool filled, double z, const terrain::Terrain& ground) {
  colour(c);
  glPushMatrix();
  glTranslated(p.x(), p.y(), ground.height(p.x(), p.y()) + z);
  if (filled)
    shapes::disc(0.04);
  else
    shapes::ring(0.055, 0.08);
  glPopMatrix();
}

void footstep_outline(const footstep_t& f, const FootOutline& foot) {
  colour(f.side == 0 ? palette::kLeftStep : palette::kRightStep);
  const Eigen::Quaterniond q(f.orientation[0], f.orientation[1], f.orientation[2], f.orientation[3]);
  if (!(q.norm() > 1e-6)) return;
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::Vector3d c(f.position[0], f.position[1], f.position[2] + 0.003);
  const double hx = 0.5 * foot.length, hy = 0.5 * foot.width;
  glBegin(GL_LINE_LOOP);
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const Eigen::Vector3d p = c + R * Eigen::Vector3d(sx * hx, sy * hy, 0.0);
    glVertex3d(p.x(), p.y(), p.z());
  }
  glEnd();
}
}  // namespace

void draw_ground_overlays(const OverlayData& d, const FootOutline& foot, const OverlayStyle& s, bool xray) {
  glDisable(GL_LIGHTING);
  // The x-ray pass runs after the robot: whatever the robot hides shows
  // through faintly instead of vanishing under a foot or the pelvis.
  g_alpha = xray ? 0.35f : 1.0f;
  if (xray) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (s.footsteps) {
    glLineWidth(3.0f);
    for (const footstep_t& f : d.footsteps) footstep_outline(f, foot);
  }
  if (s.markers) {
    // Stacked a millimetre apart so coincident markers still all show, the
    // measured (filled) ones on top of the desired rings.
    if (d.cmp_des) marker(*d.cmp_des, palette::kCmp, false, 0.004, d.ground);
    if (d.icp_des) marker(*d.icp_des, palette::kIcp, false, 0.005, d.ground);
    if (d.com) marker(*d.com, palette::kCom, true, 0.006, d.ground);
    if (d.cop) marker(*d.cop, palette::kCmp, true, 0.007, d.ground);
    if (d.icp) marker(*d.icp, palette::kIcp, true, 0.008, d.ground);
  }
  if (xray) {
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
  }
  g_alpha = 1.0f;
  glEnable(GL_LIGHTING);
}

void draw_grf(const OverlayData& d, const OverlayStyle& s) {
  if (!s.grf) return;
  glEnable(GL_LIGHTING);
  for (const GrfArrow& a : d.grf) {
    colour(a.toe ? palette::kGrfToe : palette::kGrfFoot);
    shapes::arrow(a.origin, a.origin + s.grf_scale * a.force, 0.012);
  }
}

}  // namespace hallux::render
