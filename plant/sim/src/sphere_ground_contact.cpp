#include "hallux/plant/sphere_ground_contact.hpp"

#include <cmath>

#include "hallux/terrain/sphere_contact.hpp"

namespace hallux::plant {
namespace {

// Both surfaces have the same modulus E, so the combined Hertz constant is
// that of Simbody's CompliantContactSubsystem for two equal materials:
// k = E^(2/3) / 2, f = (4/3) k^(3/2) sqrt(R x) x.
double hertz_constant(double modulus) { return (4.0 / 3.0) * std::pow(0.5, 1.5) * modulus; }

// Written out, term by term in axis order, so that with n = +z they reduce
// to exactly the plane z = 0's expressions (a * 0 adds nothing).
double dot(const SimTK::Vec3& a, const SimTK::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
SimTK::Vec3 in_plane(const SimTK::Vec3& v, const SimTK::Vec3& n) {
  const double along = dot(v, n);
  return SimTK::Vec3(v[0] - n[0] * along, v[1] - n[1] * along, v[2] - n[2] * along);
}
double length(const SimTK::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
// Two unit tangents of the plane normal to n: x and y on a top face.
void tangents(const SimTK::Vec3& n, SimTK::Vec3& t1, SimTK::Vec3& t2) {
  if (n[0] == 0.0 && n[1] == 0.0) {
    t1 = SimTK::Vec3(1, 0, 0);
    t2 = SimTK::Vec3(0, 1, 0);
    return;
  }
  t1 = n % SimTK::Vec3(0, 0, 1);
  t1 /= length(t1);
  t2 = n % t1;
}

}  // namespace

SphereGroundContact::SphereGroundContact(const SimTK::SimbodyMatterSubsystem& matter,
                                         std::vector<ContactSphere> spheres, const ContactOptions& options,
                                         terrain::Terrain terrain)
    : matter_(matter),
      spheres_(std::move(spheres)),
      options_(options),
      terrain_(std::move(terrain)),
      hertz_(hertz_constant(options.stiffness)),
      anchors_(spheres_.size()) {}

SphereForce SphereGroundContact::sphere_force(const SimTK::State& s, int i, SimTK::Vec3* spring) const {
  const ContactSphere& sp = spheres_[i];
  const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(sp.body);
  const SimTK::Transform& X = mb.getBodyTransform(s);
  const SimTK::Vec3 centre = X * sp.centre;
  const terrain::SphereContact c =
      terrain::sphere_contact(terrain_, Eigen::Vector3d(centre[0], centre[1], centre[2]), sp.radius);
  SphereForce out;
  *spring = SimTK::Vec3(0);
  if (!c.touching) return out;
  const double depth = c.depth;
  out.touching = true;
  out.depth = depth;
  out.point = SimTK::Vec3(c.point.x(), c.point.y(), c.point.z());
  out.normal = SimTK::Vec3(c.normal.x(), c.normal.y(), c.normal.z());
  out.feature = c.feature;
  const SimTK::Vec3& n = out.normal;
  const SimTK::SpatialVec& V = mb.getBodyVelocity(s);
  const SimTK::Vec3 v = V[1] + V[0] % (out.point - X.p());
  out.hertz = hertz_ * std::sqrt(sp.radius * depth) * depth;
  const double normal = out.hertz * (1.0 + 1.5 * options_.dissipation * -dot(v, n));
  if (!(normal > 0.0)) return out;  // pulling away faster than the material recovers
  const ContactAnchor& a = anchors_[i];
  if (a.engaged && a.feature == c.feature) {
    const double k = options_.tangential_stiffness;
    *spring = in_plane(SimTK::Vec3(k * (a.x - out.point[0]), k * (a.y - out.point[1]), k * (a.z - out.point[2])), n);
  }
  SimTK::Vec3 tangent(*spring - options_.tangential_damping * in_plane(v, n));
  const double cap = friction_cap(i, normal);
  const double size = tangent.norm();
  if (size > cap) tangent *= cap / size;
  out.force = tangent + normal * n;
  out.normal_force = normal;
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
    const terrain::SphereContact c =
        terrain::sphere_contact(terrain_, Eigen::Vector3d(centre[0], centre[1], centre[2]), sp.radius);
    if (!c.touching) continue;
    const double depth = c.depth;
    energy += 0.4 * hertz_ * std::sqrt(sp.radius * depth) * depth * depth;
    const ContactAnchor& a = anchors_[i];
    if (a.engaged && a.feature == c.feature) {
      const SimTK::Vec3 n(c.normal.x(), c.normal.y(), c.normal.z());
      const SimTK::Vec3 d = in_plane(SimTK::Vec3(a.x - centre[0], a.y - centre[1], a.z - centre[2]), n);
      energy += 0.5 * options_.tangential_stiffness * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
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
    const double normal = f.normal_force;
    if (!a.engaged || a.feature != f.feature || !(normal > 0.0)) {
      // New contact (or on another face), or no load: anchor where it is.
      a = ContactAnchor{true, false, f.feature, f.point[0], f.point[1], f.point[2]};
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
      a.z = f.point[2] + keep * spring[2] / options_.tangential_stiffness;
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
    if (!f.touching || !(f.normal_force > 0.0)) continue;
    const SimTK::Vec3& n = f.normal;
    const SimTK::Vec3 r = f.point - origin;
    const SimTK::Vec3 je = axis % r;  // contact point velocity per unit toe rate
    const double je_n = dot(je, n);
    const double normal_slope = normal_damping(f);
    SimTK::Vec3 d = (normal_slope * je_n) * n;
    const SimTK::Vec3 friction = in_plane(f.force, n);
    const double tangential = length(friction);
    const double cap = friction_cap(i, f.normal_force);
    if (tangential < cap * (1.0 - 1e-12)) {  // stuck: the damper acts
      d += options_.tangential_damping * in_plane(je, n);
    } else if (tangential > 0.0) {
      // Capped: the tangential force follows the normal one along its direction.
      const double share = cap / f.normal_force * normal_slope * je_n / tangential;
      d += share * friction;
    }
    body_force += SimTK::SpatialVec(r % d, d);
    loaded = true;
  }
  return loaded;
}

bool SphereGroundContact::add_contact_damping(const SimTK::State& s, SimTK::MobilizedBodyIndex body,
                                              const SimTK::Vec3& origin, Eigen::Matrix<double, 6, 6>& D,
                                              Eigen::Matrix<double, 6, 6>* K) const {
  bool loaded = false;
  SimTK::Vec3 spring;
  for (int i = 0; i < static_cast<int>(spheres_.size()); ++i) {
    if (spheres_[i].body != body) continue;
    const SphereForce f = sphere_force(s, i, &spring);
    if (!f.touching || !(f.normal_force > 0.0)) continue;
    const SimTK::Vec3 r = f.point - origin;
    // The spatial direction (r x e; e) of a force along world direction e at r.
    auto add = [&](Eigen::Matrix<double, 6, 6>& to, const SimTK::Vec3& e, double d) {
      const SimTK::Vec3 m = r % e;
      Eigen::Matrix<double, 6, 1> a;
      a << m[0], m[1], m[2], e[0], e[1], e[2];
      to.selfadjointView<Eigen::Lower>().rankUpdate(a, d);
    };
    SimTK::Vec3 t1, t2;
    tangents(f.normal, t1, t2);
    add(D, f.normal, normal_damping(f));
    if (K && f.depth > 0.0) add(*K, f.normal, 1.5 * f.normal_force / f.depth);  // f ~ depth^1.5
    const double tangential = length(in_plane(f.force, f.normal));
    if (tangential < friction_cap(i, f.normal_force) *
                         (1.0 - 1e-12)) {  // stuck: the damper acts; capped, the force follows the normal one
      add(D, t1, options_.tangential_damping);
      add(D, t2, options_.tangential_damping);
      const ContactAnchor& a = anchors_[i];
      if (K && a.engaged && a.feature == f.feature) {  // the spring acts from the anchor already set
        add(*K, t1, options_.tangential_stiffness);
        add(*K, t2, options_.tangential_stiffness);
      }
    }
    loaded = true;
  }
  D.triangularView<Eigen::StrictlyUpper>() = D.transpose();
  if (K) K->triangularView<Eigen::StrictlyUpper>() = K->transpose();
  return loaded;
}

void SphereGroundContact::reset_anchors() { anchors_.assign(spheres_.size(), ContactAnchor{}); }

}  // namespace hallux::plant
