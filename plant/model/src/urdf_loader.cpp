// URDF -> RobotModel with urdfdom.  Fixed joints are merged into the parent
// link so every simulator sees the same tree of revolute joints.
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "hallux/model/robot_model.hpp"

namespace hallux::model {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

Inertial to_inertial(const urdf::InertialSharedPtr& in) {
  Inertial out;
  if (!in) return out;
  out.mass = in->mass;
  const Eigen::Isometry3d T = to_isometry(in->origin);
  out.com = T.translation();
  Eigen::Matrix3d I;
  I << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
  out.inertia = T.linear() * I * T.linear().transpose();
  return out;
}

Geometry to_geometry(const std::string& name, const urdf::Pose& origin, const urdf::GeometrySharedPtr& g,
                     const std::string& where) {
  Geometry out;
  out.name = name;
  out.origin = to_isometry(origin);
  if (!g) throw ModelError(where + ": geometry element is empty; give it a box, sphere, cylinder or mesh");
  switch (g->type) {
    case urdf::Geometry::BOX: {
      auto b = std::static_pointer_cast<urdf::Box>(g);
      out.type = GeometryType::Box;
      out.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      out.type = GeometryType::Sphere;
      out.radius = std::static_pointer_cast<urdf::Sphere>(g)->radius;
      break;
    case urdf::Geometry::CYLINDER: {
      auto c = std::static_pointer_cast<urdf::Cylinder>(g);
      out.type = GeometryType::Cylinder;
      out.radius = c->radius;
      out.length = c->length;
      break;
    }
    case urdf::Geometry::MESH: {
      auto m = std::static_pointer_cast<urdf::Mesh>(g);
      out.type = GeometryType::Mesh;
      out.mesh_filename = m->filename;
      out.mesh_scale = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
      break;
    }
  }
  return out;
}

// Add `child`'s inertial, rigidly attached at pose T (child in parent), to `parent`.
void merge_inertial(Inertial& parent, const Inertial& child, const Eigen::Isometry3d& T) {
  const double m = parent.mass + child.mass;
  if (m <= 0.0) return;
  const Eigen::Vector3d c_child = T * child.com;
  const Eigen::Vector3d c = (parent.mass * parent.com + child.mass * c_child) / m;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  parent.inertia = parent.inertia + shift(parent.mass, parent.com - c) +
                   T.linear() * child.inertia * T.linear().transpose() + shift(child.mass, c_child - c);
  parent.com = c;
  parent.mass = m;
}

struct Builder {
  const urdf::ModelInterface& urdf;
  const std::string& source;
  RobotModel model;

  void add_geometry(Link& link, const urdf::Link& ul, const Eigen::Isometry3d& T) {
    const std::string where = source + ": link '" + ul.name + "'";
    for (const auto& v : ul.visual_array) {
      Geometry g = to_geometry(v->name, v->origin, v->geometry, where + " visual");
      g.origin = T * g.origin;
      link.visuals.push_back(g);
    }
    for (const auto& c : ul.collision_array) {
      Geometry g = to_geometry(c->name, c->origin, c->geometry, where + " collision");
      g.origin = T * g.origin;
      link.collisions.push_back(g);
    }
  }

  // Visit ul, which is rigidly part of model link `into` at pose T.
  void visit(const urdf::Link& ul, int into, const Eigen::Isometry3d& T) {
    Link& link = model.links[into];
    merge_inertial(link.inertial, to_inertial(ul.inertial), T);
    add_geometry(model.links[into], ul, T);
    for (const auto& child : ul.child_links) {
      const urdf::Joint& uj = *child->parent_joint;
      const Eigen::Isometry3d X = T * to_isometry(uj.parent_to_joint_origin_transform);
      if (uj.type == urdf::Joint::FIXED) {
        visit(*child, into, X);
        continue;
      }
      if (uj.type != urdf::Joint::REVOLUTE && uj.type != urdf::Joint::CONTINUOUS)
        throw ModelError(source + ": joint '" + uj.name +
                         "' is neither revolute, continuous nor fixed; hallux simulates only those");
      Joint j;
      j.name = uj.name;
      j.parent_link = into;
      j.origin = X;
      Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
      if (axis.norm() < 1e-9)
        throw ModelError(source + ": joint '" + uj.name + "' has a zero axis; give <axis xyz=...>");
      j.axis = axis.normalized();
      if (uj.type == urdf::Joint::REVOLUTE && uj.limits) {
        j.lower = uj.limits->lower;
        j.upper = uj.limits->upper;
        if (j.lower > j.upper) throw ModelError(source + ": joint '" + uj.name + "' has lower limit > upper limit");
      } else {
        j.lower = -1e10;
        j.upper = 1e10;
      }
      if (uj.limits) {
        j.effort = uj.limits->effort;
        j.velocity = uj.limits->velocity;
      }
      if (uj.dynamics) j.damping = uj.dynamics->damping;
      Link child_link;
      child_link.name = child->name;
      child_link.parent_joint = static_cast<int>(model.joints.size());
      j.child_link = static_cast<int>(model.links.size());
      model.joints.push_back(j);
      model.links.push_back(child_link);
      visit(*child, j.child_link, Eigen::Isometry3d::Identity());
    }
  }
};

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// Sole contacts are the sphere collisions named sole_contact_*.  A link with
// sole contacts whose parent link also has them is a toe link.
void find_feet(RobotModel& model) {
  std::vector<bool> has_sole(model.links.size(), false);
  for (size_t i = 0; i < model.links.size(); ++i)
    for (const Geometry& g : model.links[i].collisions)
      if (g.type == GeometryType::Sphere && starts_with(g.name, "sole_contact")) has_sole[i] = true;

  for (size_t i = 0; i < model.links.size(); ++i) {
    if (!has_sole[i]) continue;
    const Link& link = model.links[i];
    const int pj = link.parent_joint;
    const bool is_toe = pj >= 0 && has_sole[model.joints[pj].parent_link];
    const int foot_link = is_toe ? model.joints[pj].parent_link : static_cast<int>(i);
    const std::string& foot_name = model.links[foot_link].name;
    int side;
    if (starts_with(foot_name, "l_") || starts_with(foot_name, "left"))
      side = 0;
    else if (starts_with(foot_name, "r_") || starts_with(foot_name, "right"))
      side = 1;
    else
      throw ModelError(model.source + ": foot link '" + foot_name +
                       "' has sole contacts but its name does not start with l_/r_ or left/right");
    if (is_toe) {
      model.toe_link[side] = static_cast<int>(i);
      model.toe_joint[side] = pj;
      model.joints[pj].is_toe = true;
    } else {
      if (model.foot_link[side] >= 0)
        throw ModelError(model.source + ": two feet on side " + std::to_string(side) + " ('" +
                         model.links[model.foot_link[side]].name + "', '" + foot_name + "')");
      model.foot_link[side] = static_cast<int>(i);
    }
    for (const Geometry& g : link.collisions) {
      if (g.type != GeometryType::Sphere || !starts_with(g.name, "sole_contact")) continue;
      ContactPoint c;
      c.link = static_cast<int>(i);
      c.foot = side;
      c.on_toe = is_toe;
      c.centre = g.origin.translation();
      c.radius = g.radius;
      model.contacts.push_back(c);
    }
  }
  for (int side = 0; side < 2; ++side)
    if (model.foot_link[side] < 0)
      throw ModelError(model.source + ": no " + std::string(side == 0 ? "left" : "right") +
                       " foot found; a foot is a link with sphere collisions named sole_contact_*");
}

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf)
    throw ModelError(source_name +
                     ": not a valid URDF (urdfdom could not parse it; its message is above). "
                     "Check the XML against the URDF spec.");
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw ModelError(source_name + ": URDF has no root link");
  Builder b{*urdf, source_name, {}};
  b.model.name = urdf->getName();
  b.model.source = source_name;
  Link root_link;
  root_link.name = root->name;
  b.model.links.push_back(root_link);
  b.visit(*root, 0, Eigen::Isometry3d::Identity());
  for (const Link& link : b.model.links)
    if (link.inertial.mass <= 0.0)
      throw ModelError(source_name + ": link '" + link.name +
                       "' has no mass; every moving link needs an <inertial> with mass > 0");
  find_feet(b.model);
  return b.model;
}

RobotModel load_urdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError("cannot read URDF '" + path + "': check the path (see --help for the default models)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_urdf(ss.str(), path);
}

}  // namespace hallux::model
