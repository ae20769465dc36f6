#include "hallux/plant/simbody_robot.hpp"

#include <algorithm>
#include <stdexcept>

#include "eigen_simbody.hpp"
#include "hallux/plant/sphere_ground_contact.hpp"
#include "joint_forces.hpp"

namespace hallux::plant {
namespace {

SimTK::ContactMaterial to_material(const ContactOptions& c) {
  return SimTK::ContactMaterial(c.stiffness, c.dissipation, c.static_friction, c.dynamic_friction, c.viscous_friction);
}

// Sliding friction above static friction is not physical and Simbody's
// contact rejects it: the plant clamps it (the programs' --dynamic-friction
// says "at most --friction").
PlantOptions with_consistent_friction(PlantOptions o) {
  o.contact.dynamic_friction = std::min(o.contact.dynamic_friction, o.contact.static_friction);
  return o;
}

}  // namespace

SimbodyRobot::SimbodyRobot(const model::RobotModel& model, const PlantOptions& options)
    : model_(model),
      options_(with_consistent_friction(options)),
      matter_(system_),
      forces_(system_),
      tracker_(system_),
      contact_(system_, tracker_),
      discrete_(forces_, matter_) {
  if (!options_.terrain.flat() && options_.contact.friction != FrictionModel::Stiction)
    throw std::invalid_argument("terrain '" + options_.terrain.source() +
                                "' needs the stiction contact (--friction-model stiction): the stribeck contact "
                                "knows only the flat ground");
  add_bodies();
  add_forces();
}

void SimbodyRobot::add_bodies() {
  using namespace SimTK;
  const ContactMaterial material = to_material(options_.contact);
  const bool stribeck = options_.contact.friction == FrictionModel::Stribeck;
  // Ground: HalfSpace fills x > 0 of its frame; turn it so the solid is z < 0.
  if (stribeck)
    matter_.Ground().updBody().addContactSurface(Transform(Rotation(Pi / 2, YAxis)),
                                                 ContactSurface(ContactGeometry::HalfSpace(), material));

  const ContactCliqueId robot_clique = ContactSurface::createNewContactClique();
  bodies_.resize(model_.links.size());
  auto make_body = [&](int link_index) {
    Body::Rigid body(model::to_mass_properties(model_.links[link_index].inertial));
    for (const model::ContactPoint& c : model_.contacts) {
      if (c.link != link_index) continue;
      int ordinal = -1;
      if (stribeck) {
        ContactSurface surface(ContactGeometry::Sphere(c.radius), material);
        surface.joinClique(robot_clique);  // no robot self-contact
        ordinal = body.addContactSurface(Transform(to_vec3(c.centre)), surface);
      }
      contact_surfaces_.emplace_back(MobilizedBodyIndex(), ordinal);
      spheres_.push_back({MobilizedBodyIndex(), to_vec3(c.centre), c.radius, c.foot, c.on_toe});
    }
    return body;
  };
  auto claim_surfaces = [&](size_t from, MobilizedBodyIndex index) {
    for (size_t i = from; i < contact_surfaces_.size(); ++i) contact_surfaces_[i].first = spheres_[i].body = index;
  };

  size_t first = contact_surfaces_.size();
  bodies_[0] = MobilizedBody::Free(matter_.Ground(), Transform(), make_body(0), Transform());
  claim_surfaces(first, bodies_[0].getMobilizedBodyIndex());
  for (const model::Joint& j : model_.joints) {
    const model::PinFrames frames = model::pin_frames(j);
    first = contact_surfaces_.size();
    bodies_[j.child_link] =
        MobilizedBody::Pin(bodies_[j.parent_link], frames.inboard, make_body(j.child_link), frames.outboard);
    claim_surfaces(first, bodies_[j.child_link].getMobilizedBodyIndex());
  }
}

void SimbodyRobot::add_forces() {
  using namespace SimTK;
  Force::Gravity(forces_, matter_, -ZAxis, options_.gravity);
  contact_.setTransitionVelocity(options_.contact.transition_velocity);
  // Limit stops, URDF damping and the toe spring-damper of every joint in one
  // element (see joint_forces.hpp): same laws as Simbody's MobilityLinearStop,
  // MobilityLinearDamper and MobilityLinearSpring.
  std::vector<JointElement> elements;
  for (int i = 0; i < model_.num_joints(); ++i) {
    const model::Joint& j = model_.joints[i];
    JointElement e;
    e.body = joint_body(i);
    e.has_stop = j.upper - j.lower < 1e9;
    e.lower = j.lower;
    e.upper = j.upper;
    e.stop_stiffness = options_.limit_stiffness;
    e.stop_dissipation = options_.limit_dissipation;
    if (j.is_toe) {
      // The toe is a passive torsional spring-damper at rest with the foot flat.
      e.spring_stiffness = options_.toe_stiffness;
      e.damping = options_.toe_damping;
    } else if (options_.joint_damping_from_urdf && j.damping > 0.0) {
      e.damping = j.damping;
    }
    if (e.has_stop || e.spring_stiffness != 0.0 || e.damping != 0.0) elements.push_back(e);
  }
  joint_forces_ = new JointForces(std::move(elements));
  Force::Custom(forces_, joint_forces_);
  if (options_.contact.friction == FrictionModel::Stiction) {
    sphere_contact_ = new SphereGroundContact(matter_, spheres_, options_.contact, options_.terrain);
    Force::Custom(forces_, sphere_contact_);
  }
}

SimTK::State SimbodyRobot::initial_state() {
  SimTK::State s = system_.realizeTopology();
  system_.realizeModel(s);
  joint_forces_->bind(s);
  owner_by_index_.assign(tracker_.getNumSurfaces(), SurfaceOwner{});
  for (size_t i = 0; i < contact_surfaces_.size() && !sphere_contact_; ++i) {
    const auto index = tracker_.getContactSurfaceIndex(contact_surfaces_[i].first, contact_surfaces_[i].second);
    owner_by_index_[index] = SurfaceOwner{spheres_[i].foot, spheres_[i].on_toe};
  }
  return s;
}

double SimbodyRobot::joint_rate_slope(const SimTK::State& s, int joint) const {
  const int i = joint_forces_->find(joint_body(joint).getMobilizedBodyIndex());
  return i < 0 ? 0.0 : joint_forces_->rate_slope(s, i);
}

double SimbodyRobot::joint_angle_slope(const SimTK::State& s, int joint) const {
  const int i = joint_forces_->find(joint_body(joint).getMobilizedBodyIndex());
  return i < 0 ? 0.0 : joint_forces_->angle_slope(s, i);
}

SurfaceOwner SimbodyRobot::surface_owner(SimTK::ContactSurfaceIndex index) const {
  if (index < 0 || index >= static_cast<int>(owner_by_index_.size())) return {};
  return owner_by_index_[index];
}

}  // namespace hallux::plant
