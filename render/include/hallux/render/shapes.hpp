#pragma once
// Immediate-mode emitters for the few solids the scene needs, with normals,
// in the current GL frame.  Used inside display lists (robot primitives) and
// for overlays (markers, arrows).

#include <Eigen/Core>

namespace hallux::render::shapes {

void box(const Eigen::Vector3d& size);  // centred on the origin
void sphere(double radius, int slices = 16, int stacks = 10);
void cylinder(double radius, double length, int slices = 16);  // along z, centred
void cone(double radius, double length, int slices = 16);      // base at z=0, apex at +z
void disc(double radius, int slices = 24);                     // in z = 0, normal +z
void ring(double inner, double outer, int slices = 32);        // in z = 0, normal +z
// A solid arrow from `from` to `to` (world); nothing when shorter than 1 mm.
void arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaft_radius);

}  // namespace hallux::render::shapes
