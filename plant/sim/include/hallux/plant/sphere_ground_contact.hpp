#pragma once
// The foot spheres against the terrain (the ground plane z = 0 and any boxes
// set into it, terrain/) as one Simbody force element, with a friction law
// that can hold a loaded foot still.
//
// Why not Simbody's CompliantContactSubsystem: its dry friction is
// regularised in the slip velocity (Stribeck, zero at zero slip), so any
// tangential load needs slip: at the walk's toe-off, 0.3-0.5 of the normal
// force on a few spheres, a stance foot crept several centimetres and the toe
// link chattered on the friction slope.  Simbody has no stiction law for
// compliant contact, so this element pairs the same normal law (Hertz sphere
// on a plane with Hunt-Crossley dissipation, the two surfaces of the same
// material, so identical normal forces to the subsystem's) with an elastic
// stiction ("bristle") law: each touching sphere has a ground anchor; the
// tangential force is a spring-damper to the anchor, capped at mu_s N while
// stuck and mu_d N while sliding; when the cap binds, the anchor is dragged
// along (update_anchors(), called by the plant after every step).  Normal
// and tangent are those of the face a sphere touches (terrain::sphere_contact:
// a box's top, its side or edge); on the top faces the arithmetic is the one
// of the plane z = 0, term for term, so flat ground gives the same run.
//
// The anchors are the element's own state outside SimTK::State (the plant
// steps with its own fixed-step loop, see Plant::substep); the plant saves and
// restores them with its q and u.

#include <Simbody.h>
#include <Eigen/Core>

#include <vector>

#include "hallux/plant/plant_options.hpp"
#include "hallux/terrain/terrain.hpp"

namespace hallux::plant {

struct ContactSphere {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 centre;  // body frame
  double radius = 0.0;
  int foot = 0;  // 0 left, 1 right
  bool on_toe = false;
};

// One sphere's contact force now (zero when not touching).
struct SphereForce {
  bool touching = false;
  SimTK::Vec3 point{0};         // world, middle of the overlap
  SimTK::Vec3 normal{0, 0, 1};  // of the face touched, out of the terrain
  int feature = -1;             // which face (terrain::SphereContact::feature)
  SimTK::Vec3 force{0};         // on the sphere, world
  double normal_force = 0.0;    // its component along `normal`, N
  double hertz = 0.0;           // the normal force's elastic part f_H, N
  double depth = 0.0;           // overlap, m
};

struct ContactAnchor {
  bool engaged = false;              // touching at the end of the last step
  bool sliding = false;              // the friction cap bound at the end of the last step
  int feature = -1;                  // the face it is anchored on
  double x = 0.0, y = 0.0, z = 0.0;  // anchor on that face, world
};

class SphereGroundContact : public SimTK::Force::Custom::Implementation {
 public:
  SphereGroundContact(const SimTK::SimbodyMatterSubsystem& matter, std::vector<ContactSphere> spheres,
                      const ContactOptions& options, terrain::Terrain terrain = {});

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

  // Forces of all spheres in state s (needs Stage::Velocity).
  void sphere_forces(const SimTK::State& s, std::vector<SphereForce>& out) const;
  // After a step: anchor newly touching spheres where they touch, release
  // lifted ones, drag the anchors of spheres whose friction cap binds.
  void update_anchors(const SimTK::State& s);
  void reset_anchors();

  // For the plant's semi-implicit toe step: the change of the contact forces
  // on the toe-link spheres of `foot` per unit rate of the toe joint (world
  // axis `axis` through the toe body origin `origin`), as the positive
  // "damping" force D (J e) the step subtracts: the Hunt-Crossley normal
  // term and the tangential damper while stuck (the friction cap's share of
  // the normal term while sliding), along the touched face's normal and
  // tangent plane.  Adds r x f, f to body_force[toe body];
  // returns false if no toe sphere of that foot is loaded.
  bool add_toe_rate_damping(const SimTK::State& s, int foot, const SimTK::Vec3& axis, const SimTK::Vec3& origin,
                            SimTK::SpatialVec& body_force) const;

  // For the plant's implicit contact damping: the damping of `body`'s
  // touching, loaded spheres as a 6x6 spatial matrix D about `origin` (world
  // axes, Simbody's (moment; force) order): the Hunt-Crossley normal term
  // 1.5 c f_H per sphere along its face's normal, and the stiction damper in
  // the face's plane while a sphere is stuck.
  // The force change for a body velocity change dV is -D dV.  D is
  // symmetric; the caller zeroes it.  Returns false if no sphere is loaded.
  // With `K`, also the stiffness the same way (the force change for a small
  // body displacement dX, rotation vector and translation, is -K dX): the
  // Hertz law's slope 1.5 f / depth along the normal, and the stiction
  // spring in the face's plane while a sphere is stuck to its anchor.
  bool add_contact_damping(const SimTK::State& s, SimTK::MobilizedBodyIndex body, const SimTK::Vec3& origin,
                           Eigen::Matrix<double, 6, 6>& D, Eigen::Matrix<double, 6, 6>* K = nullptr) const;

  const std::vector<ContactSphere>& spheres() const { return spheres_; }
  const std::vector<ContactAnchor>& anchors() const { return anchors_; }
  void set_anchors(const std::vector<ContactAnchor>& a) { anchors_ = a; }

 private:
  // Force on sphere i; the tangential spring's unclipped force in *spring.
  SphereForce sphere_force(const SimTK::State& s, int i, SimTK::Vec3* spring) const;
  // -d(normal force)/d(v_z) of a touching sphere: Hunt-Crossley's 1.5 c f_H.
  double normal_damping(const SphereForce& f) const;
  // The tangential force sphere i's friction may carry under `normal` (mu_s
  // stuck, mu_d sliding since the last step).
  double friction_cap(int i, double normal) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<ContactSphere> spheres_;
  ContactOptions options_;
  terrain::Terrain terrain_;
  double hertz_ = 0.0;  // f_H = hertz_ sqrt(R x) x for a sphere of radius R at depth x
  std::vector<ContactAnchor> anchors_;
};

}  // namespace hallux::plant
