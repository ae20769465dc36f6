#include "hallux/plant/sphere_ground_contact.hpp"

#include <cmath>

namespace hallux::plant {
namespace {

// Both surfaces have the same modulus E, so the combined Hertz constant is
// that of Simbody's CompliantContactSubsystem for two equal materials:
// k = E^(2/3) / 2, f = (4/3) k^(3/2) sqrt(R x) x.
double hertz_constant(double modulus) { return (4.0 / 3.0) * std::pow(0.5, 1.5) * modulus; }

}  // namespace

SphereGroundContact::SphereGroundContact(const SimTK::SimbodyMatterSubsystem& matter,
                                         std::vector<ContactSphere> spheres, const ContactOptions& options)
    : matter_(matter),
      spheres_(std::move(spheres)),
      options_(options),
      hertz_(hertz_constant(options.stiffness)),
      anchors_(spheres_.size()) {}

SphereForce SphereGroundContact::sphere_force(const SimTK::State& s, int i, SimTK::Vec3* spring) const {
  const ContactSphere& sp = spheres_[i];
  const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(sp.body);
  const SimTK::Transform& X = mb.getBodyTransform(s);
  const SimTK::Vec3 centre = X * sp.centre;
  const double depth = sp.radius - centre[2];
  SphereForce out;
  *spring = SimTK::Vec3(0);
  if (!(depth > 0.0)) return out;
  out.touching = true;
  out.point = SimTK::Vec3(centre[0], centre[1], -0.5 * depth);
  const SimTK::SpatialVec& V = mb.getBodyVelocity(s);
  const SimTK::Vec3 v = V[1] + V[0] % (out.point - X.p());
  out.hertz = hertz_ * std::sqrt(sp.radius * depth) * depth;
  const double normal = out.hertz * (1.0 + 1.5 * options_.dissipation * -v[2]);
  if (!(normal > 0.0)) return out;  // pulling away faster than the material recovers
  const ContactAnchor& a = anchors_[i];
  if (a.engaged) {
    (*spring)[0] = options_.tangential_stiffness * (a.x - out.point[0]);
    (*spring)[1] = options_.tangential_stiffness * (a.y - out.point[1]);
  }
  SimTK::Vec3 tangent(*spring - options_.tangential_damping * SimTK::Vec3(v[0], v[1], 0.0));
  const double cap = friction_cap(i, normal);
  const double size = tangent.norm();
  if (size > cap) tangent *= cap / size;
  out.force = SimTK::Vec3(tangent[0], tangent[1], normal);
  return out;
}

void SphereGroundContact::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  SimTK::Vec3 spring;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) {
    const SphereForce f = sphere_force(s, i, &spring);
    if (!f.touching) continue;
    const SimTK::Vec3 r = f.point - matter_.getMobilizedBody(spheres_[i].body).getBodyOriginLocation(s);
    body_forces[spheres_[i].body] += SimTK::SpatialVec(r % f.force, f.force);
  }
}

SimTK::Real SphereGroundContact::calcPotentialEnergy(const SimTK::State& s) const {
  double energy = 0.0;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) {
    const ContactSphere& sp = spheres_[i];
    const SimTK::Vec3 centre = matter_.getMobilizedBody(sp.body).getBodyTransform(s) * sp.centre;
    const double depth = sp.radius - centre[2];
    if (!(depth > 0.0)) continue;
    energy += 0.4 * hertz_ * std::sqrt(sp.radius * depth) * depth * depth;
    const ContactAnchor& a = anchors_[i];
    if (a.engaged) {
      const double dx = a.x - centre[0], dy = a.y - centre[1];
      energy += 0.5 * options_.tangential_stiffness * (dx * dx + dy * dy);
    }
  }
  return energy;
}

void SphereGroundContact::sphere_forces(const SimTK::State& s, std::vector<SphereForce>& out) const {
  out.resize(spheres_.size());
  SimTK::Vec3 spring;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) out[i] = sphere_force(s, i, &spring);
}

void SphereGroundContact::update_anchors(const SimTK::State& s) {
  SimTK::Vec3 spring;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) {
    ContactAnchor& a = anchors_[i];
    const SphereForce f = sphere_force(s, i, &spring);
    if (!f.touching) {
      a = ContactAnchor{};
      continue;
    }
    const double normal = f.force[2];
    if (!a.engaged || !(normal > 0.0)) {  // new contact, or no load: anchor where it is
      a = ContactAnchor{true, false, f.point[0], f.point[1]};
      continue;
    }
    const double stretch = spring.norm();
    const double cap_static = options_.static_friction * normal;
    const double cap_dynamic = options_.dynamic_friction * normal;
    // The spring alone decides stick or slip: the damper's share is rate, not load.
    a.sliding = stretch > (a.sliding ? cap_dynamic : cap_static);
    if (a.sliding) {
      // Drag the anchor so the spring carries the sliding friction.
      const double keep = cap_dynamic / stretch;
      a.x = f.point[0] + keep * spring[0] / options_.tangential_stiffness;
      a.y = f.point[1] + keep * spring[1] / options_.tangential_stiffness;
    }
  }
}

double SphereGroundContact::normal_damping(const SphereForce& f) const { return 1.5 * options_.dissipation * f.hertz; }

double SphereGroundContact::friction_cap(int i, double normal) const {
  return (anchors_[i].sliding ? options_.dynamic_friction : options_.static_friction) * normal;
}

bool SphereGroundContact::add_toe_rate_damping(const SimTK::State& s, int foot, const SimTK::Vec3& axis,
                                               const SimTK::Vec3& origin, SimTK::SpatialVec& body_force) const {
  bool loaded = false;
  SimTK::Vec3 spring;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) {
    const ContactSphere& sp = spheres_[i];
    if (sp.foot != foot || !sp.on_toe) continue;
    const SphereForce f = sphere_force(s, i, &spring);
    if (!f.touching || !(f.force[2] > 0.0)) continue;
    const SimTK::Vec3 r = f.point - origin;
    const SimTK::Vec3 je = axis % r;  // contact point velocity per unit toe rate
    const double normal_slope = normal_damping(f);
    SimTK::Vec3 d(0.0, 0.0, normal_slope * je[2]);
    const double tangential = std::sqrt(f.force[0] * f.force[0] + f.force[1] * f.force[1]);
    const double cap = friction_cap(i, f.force[2]);
    if (tangential < cap * (1.0 - 1e-12)) {  // stuck: the damper acts
      d[0] = options_.tangential_damping * je[0];
      d[1] = options_.tangential_damping * je[1];
    } else if (tangential > 0.0) {
      // Capped: the tangential force follows the normal one along its direction.
      const double share = cap / f.force[2] * normal_slope * je[2] / tangential;
      d[0] = share * f.force[0];
      d[1] = share * f.force[1];
    }
    body_force += SimTK::SpatialVec(r % d, d);
    loaded = true;
  }
  return loaded;
}

bool SphereGroundContact::add_contact_damping(const SimTK::State& s, SimTK::MobilizedBodyIndex body,
                                              const SimTK::Vec3& origin, Eigen::Matrix<double, 6, 6>& D) const {
  bool loaded = false;
  SimTK::Vec3 spring;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) {
    if (spheres_[i].body != body) continue;
    const SphereForce f = sphere_force(s, i, &spring);
    if (!f.touching || !(f.force[2] > 0.0)) continue;
    const SimTK::Vec3 r = f.point - origin;
    // The spatial direction (r x e; e) of a force along world axis e at r.
    auto add = [&](int axis, double d) {
      SimTK::Vec3 e(0);
      e[axis] = 1.0;
      const SimTK::Vec3 m = r % e;
      Eigen::Matrix<double, 6, 1> a;
      a << m[0], m[1], m[2], e[0], e[1], e[2];
      D.selfadjointView<Eigen::Lower>().rankUpdate(a, d);
    };
    add(2, normal_damping(f));
    const double tangential = std::sqrt(f.force[0] * f.force[0] + f.force[1] * f.force[1]);
    if (tangential < friction_cap(i, f.force[2]) *
                         (1.0 - 1e-12)) {  // stuck: the damper acts; capped, the force follows the normal one
      add(0, options_.tangential_damping);
      add(1, options_.tangential_damping);
    }
    loaded = true;
  }
  D.triangularView<Eigen::StrictlyUpper>() = D.transpose();
  return loaded;
}

void SphereGroundContact::reset_anchors() { anchors_.assign(spheres_.size(), ContactAnchor{}); }

}  // namespace hallux::plant
