#include "hallux/render/shapes.hpp"

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hallux::render::shapes {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
}  // namespace

void box(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  // Each face: normal axis, sign; corners in counter-clockwise order seen from outside.
  glBegin(GL_QUADS);
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      glNormal3d(n.x(), n.y(), n.z());
      const double ua[4] = {-1, 1, 1, -1}, ub[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        const int kk = sign > 0 ? k : 3 - k;
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[a] = ua[kk] * h[a];
        p[b] = ub[kk] * h[b];
        glVertex3d(p.x(), p.y(), p.z());
      }
    }
  }
  glEnd();
}

void sphere(double radius, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    const double t0 = kPi * i / stacks - kPi / 2, t1 = kPi * (i + 1) / stacks - kPi / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double p = kTwoPi * j / slices;
      for (double t : {t1, t0}) {
        const double x = std::cos(t) * std::cos(p), y = std::cos(t) * std::sin(p), z = std::sin(t);
        glNormal3d(x, y, z);
        glVertex3d(radius * x, radius * y, radius * z);
      }
    }
    glEnd();
  }
}

void cylinder(double radius, double length, int slices) {
  const double h = 0.5 * length;
  glBegin(GL_QUAD_STRIP);
  for (int j = 0; j <= slices; ++j) {
    const double p = kTwoPi * j / slices, c = std::cos(p), s = std::sin(p);
    glNormal3d(c, s, 0);
    glVertex3d(radius * c, radius * s, h);
    glVertex3d(radius * c, radius * s, -h);
  }
  glEnd();
  for (int sign = -1; sign <= 1; sign += 2) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, sign);
    glVertex3d(0, 0, sign * h);
    for (int j = 0; j <= slices; ++j) {
      const double p = sign * kTwoPi * j / slices;
      glVertex3d(radius * std::cos(p), radius * std::sin(p), sign * h);
    }
    glEnd();
  }
}

void cone(double radius, double length, int slices) {
  const double slope = radius / length;
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < slices; ++j) {
    const double p0 = kTwoPi * j / slices, p1 = kTwoPi * (j + 1) / slices;
    const double pm = 0.5 * (p0 + p1);
    glNormal3d(std::cos(pm), std::sin(pm), slope);
    glVertex3d(0, 0, length);
    glNormal3d(std::cos(p0), std::sin(p0), slope);
    glVertex3d(radius * std::cos(p0), radius * std::sin(p0), 0);
    glNormal3d(std::cos(p1), std::sin(p1), slope);
    glVertex3d(radius * std::cos(p1), radius * std::sin(p1), 0);
  }
  glEnd();
  glPushMatrix();
  glScaled(1, 1, -1);  // base cap facing -z
  disc(radius, slices);
  glPopMatrix();
}

void disc(double radius, int slices) {
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, 1);
  glVertex3d(0, 0, 0);
  for (int j = 0; j <= slices; ++j) {
    const double p = kTwoPi * j / slices;
    glVertex3d(radius * std::cos(p), radius * std::sin(p), 0);
  }
  glEnd();
}

void ring(double inner, double outer, int slices) {
  glBegin(GL_QUAD_STRIP);
  glNormal3d(0, 0, 1);
  for (int j = 0; j <= slices; ++j) {
    const double p = kTwoPi * j / slices, c = std::cos(p), s = std::sin(p);
    glVertex3d(outer * c, outer * s, 0);
    glVertex3d(inner * c, inner * s, 0);
  }
  glEnd();
}

void arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaft_radius) {
  const Eigen::Vector3d d = to - from;
  const double len = d.norm();
  if (len < 1e-3) return;
  // Rotate +z onto the arrow direction.
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / len);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = from;
  const double head = std::min(0.35 * len, 6.0 * shaft_radius);
  glPushMatrix();
  glMultMatrixd(T.data());
  glPushMatrix();
  glTranslated(0, 0, 0.5 * (len - head));
  cylinder(shaft_radius, len - head, 12);
  glPopMatrix();
  glTranslated(0, 0, len - head);
  cone(2.5 * shaft_radius, head, 16);
  glPopMatrix();
}

}  // namespace hallux::render::shapes
