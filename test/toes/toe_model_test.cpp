// The toe model against the flat one, read with urdfdom and checked with
// this file's own arithmetic (not the tool's): mass properties, geometry,
// joints and contact points of every foot.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hallux/toes/toe_split.hpp"

namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;
const std::string kModels = std::string(HALLUX_SOURCE_DIR) + "/plant/models/";

Eigen::Vector3d vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Isometry3d pose(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  t.translation() = vec(p.position);
  return t;
}

// Mass properties of a link in a frame `frame_from_link` away.
struct Body {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com
};

Body body(const urdf::Link& link, const Eigen::Isometry3d& frame_from_link) {
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d local;
  local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Isometry3d t = frame_from_link * pose(in.origin);
  return {in.mass, t.translation(), t.linear() * local * t.linear().transpose()};
}

// Two bodies as one, by the parallel-axis theorem.
Body composite(const Body& a, const Body& b) {
  Body c;
  c.mass = a.mass + b.mass;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  for (const Body* p : {&a, &b}) {
    const Eigen::Vector3d d = p->com - c.com;
    c.inertia += p->inertia + p->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return c;
}

bool physical(const Eigen::Matrix3d& inertia) {
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  return e.minCoeff() > 0 && e(0) + e(1) >= e(2) - 1e-15 && e(0) + e(2) >= e(1) - 1e-15 && e(1) + e(2) >= e(0) - 1e-15;
}

struct Box {
  Eigen::Vector3d min, max;
};

// Named box geometry of a link, in `frame_from_link`.
template <class Element>
Box named_box(const std::vector<std::shared_ptr<Element>>& elements, const std::string& name,
              const Eigen::Isometry3d& frame_from_link) {
  for (const auto& e : elements) {
    if (e->name != name || e->geometry->type != urdf::Geometry::BOX) continue;
    const Eigen::Vector3d half = 0.5 * vec(std::static_pointer_cast<urdf::Box>(e->geometry)->dim);
    const Eigen::Vector3d c = frame_from_link * vec(e->origin.position);
    return {c - half, c + half};
  }
  ADD_FAILURE() << "no box named " << name;
  return {};
}

struct Sphere {
  std::string name;
  Eigen::Vector3d centre;
  double radius;
};

std::vector<Sphere> contacts(const urdf::Link& link, const Eigen::Isometry3d& frame_from_link) {
  std::vector<Sphere> out;
  for (const auto& c : link.collision_array) {
    if (c->name.rfind("sole_contact_", 0) != 0) continue;
    EXPECT_EQ(c->geometry->type, urdf::Geometry::SPHERE) << c->name;
    out.push_back({c->name, frame_from_link * vec(c->origin.position),
                   std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius});
  }
  return out;
}

double robot_mass(const urdf::ModelInterface& m) {
  double total = 0;
  for (const auto& [name, link] : m.links_) {
    if (link->inertial) total += link->inertial->mass;
  }
  return total;
}

urdf::ModelInterfaceSharedPtr parse_file(const std::string& path) {
  auto model = urdf::parseURDFFile(path);
  EXPECT_TRUE(model) << path << " does not parse";
  return model;
}

struct Expected {
  double fraction = 0.25, flexion_deg = 45, extension_deg = 70;
};

// Every check of one foot.
void check_foot(const urdf::ModelInterface& flat, const urdf::ModelInterface& toes, const std::string& side,
                const Expected& x) {
  SCOPED_TRACE(side + "_foot");
  const auto foot = flat.getLink(side + "_foot");
  const auto heel = toes.getLink(side + "_foot");
  const auto toe = toes.getLink(side + "_toe");
  const auto joint = toes.getJoint(side + "_leg_toe");
  ASSERT_TRUE(foot && heel && toe && joint);

  // Joint: revolute about +y of the foot, -extension .. +flexion.
  EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
  EXPECT_EQ(joint->parent_link_name, side + "_foot");
  EXPECT_EQ(joint->child_link_name, side + "_toe");
  EXPECT_LT((vec(joint->axis) - Eigen::Vector3d::UnitY()).norm(), kTol);
  ASSERT_TRUE(joint->limits);
  EXPECT_NEAR(joint->limits->lower, -x.extension_deg * kPi / 180, kTol);
  EXPECT_NEAR(joint->limits->upper, x.flexion_deg * kPi / 180, kTol);
  ASSERT_TRUE(joint->dynamics);
  const Eigen::Isometry3d foot_from_toe = pose(joint->parent_to_joint_origin_transform);  // angle 0
  EXPECT_LT((foot_from_toe.linear() - Eigen::Matrix3d::Identity()).norm(), kTol);
  const Eigen::Isometry3d id = Eigen::Isometry3d::Identity();

  // Mass properties: the pair equals the foot at toe angle 0.
  const Body original = body(*foot, id);
  const Body h = body(*heel, id), t = body(*toe, foot_from_toe);
  const Body pair = composite(h, t);
  EXPECT_NEAR(pair.mass, original.mass, kTol);
  EXPECT_LT((pair.com - original.com).cwiseAbs().maxCoeff(), kTol);
  EXPECT_LT((pair.inertia - original.inertia).cwiseAbs().maxCoeff(), kTol);
  EXPECT_TRUE(physical(h.inertia)) << h.inertia;
  EXPECT_TRUE(physical(t.inertia)) << t.inertia;
  EXPECT_GT(t.mass, 0.0);
  EXPECT_LE(t.mass, x.fraction * original.mass + kTol);
  EXPECT_GT(t.com.x(), joint->parent_to_joint_origin_transform.position.x);  // toe CoM in front of the hinge

  // Sole boxes: toe = fraction of the length, the two together = the foot.
  const Box sole = named_box(foot->collision_array, "sole", id);
  const Box heel_sole = named_box(heel->collision_array, "sole", id);
  const Box toe_sole = named_box(toe->collision_array, "sole", foot_from_toe);
  const double length = sole.max.x() - sole.min.x();
  const double split = sole.min.x() + (1 - x.fraction) * length;
  EXPECT_NEAR(toe_sole.max.x() - toe_sole.min.x(), x.fraction * length, kTol);
  EXPECT_NEAR(heel_sole.min.x(), sole.min.x(), kTol);
  EXPECT_NEAR(heel_sole.max.x(), split, kTol);
  EXPECT_NEAR(toe_sole.min.x(), split, kTol);
  EXPECT_NEAR(toe_sole.max.x(), sole.max.x(), kTol);
  for (int k : {1, 2}) {
    for (const Box* b : {&heel_sole, &toe_sole}) {
      EXPECT_NEAR(b->min(k), sole.min(k), kTol);
      EXPECT_NEAR(b->max(k), sole.max(k), kTol);
    }
  }
  // Hinge at the cut, mid-height of the sole box.
  EXPECT_NEAR(foot_from_toe.translation().x(), split, kTol);
  EXPECT_NEAR(foot_from_toe.translation().z(), 0.5 * (sole.min.z() + sole.max.z()), kTol);

  // Box visual split the same way; the mesh stays on the heel.
  const Box vis = named_box(foot->visual_array, "box", id);
  const Box heel_vis = named_box(heel->visual_array, "box", id);
  const Box toe_vis = named_box(toe->visual_array, "box", foot_from_toe);
  EXPECT_NEAR(heel_vis.min.x(), vis.min.x(), kTol);
  EXPECT_NEAR(heel_vis.max.x(), split, kTol);
  EXPECT_NEAR(toe_vis.min.x(), split, kTol);
  EXPECT_NEAR(toe_vis.max.x(), vis.max.x(), kTol);
  auto has_mesh = [](const urdf::Link& l) {
    for (const auto& v : l.visual_array) {
      if (v->geometry->type == urdf::Geometry::MESH) return true;
    }
    return false;
  };
  EXPECT_TRUE(has_mesh(*heel));
  EXPECT_FALSE(has_mesh(*toe));

  // Contact spheres: 4 per part, unique names, on the sole plane, inside
  // the part's footprint; rear and front corners as documented.
  const std::vector<Sphere> flat_c = contacts(*foot, id);
  ASSERT_EQ(flat_c.size(), 4u);
  const double r = flat_c[0].radius;
  const double rear_inset = flat_c[0].centre.x() - sole.min.x();
  const double front_inset = sole.max.x() - flat_c[3].centre.x();
  struct Part {
    const urdf::Link* link;
    Eigen::Isometry3d frame;
    Box box;
    double rear_x, front_x;
  };
  for (const Part& p : {Part{heel.get(), id, heel_sole, flat_c[0].centre.x(), split - rear_inset},
                        Part{toe.get(), foot_from_toe, toe_sole, split + front_inset, flat_c[3].centre.x()}}) {
    SCOPED_TRACE(p.link->name);
    const std::vector<Sphere> c = contacts(*p.link, p.frame);
    ASSERT_EQ(c.size(), 4u);
    std::set<std::string> names;
    for (const Sphere& s : c) {
      names.insert(s.name);
      EXPECT_NEAR(s.radius, r, kTol);
      EXPECT_NEAR(s.centre.z() - s.radius, sole.min.z(), kTol) << s.name;
      EXPECT_GT(s.centre.x(), p.box.min.x());
      EXPECT_LT(s.centre.x(), p.box.max.x());
    }
    EXPECT_EQ(names.size(), 4u);
    // 0, 1 rear; 2, 3 front; y as in the flat foot.
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(c[i].centre.x(), i < 2 ? p.rear_x : p.front_x, kTol) << c[i].name;
      EXPECT_NEAR(c[i].centre.y(), flat_c[i].centre.y(), kTol) << c[i].name;
    }
  }
}

void check_model(const urdf::ModelInterface& flat, const urdf::ModelInterface& toes, const Expected& x) {
  EXPECT_EQ(toes.joints_.size(), flat.joints_.size() + 2);
  EXPECT_EQ(toes.links_.size(), flat.links_.size() + 2);
  EXPECT_NEAR(robot_mass(toes), robot_mass(flat), kTol);
  for (const char* side : {"l", "r"}) check_foot(flat, toes, side, x);
}

}  // namespace

TEST(ToesModel, CommittedToeModelMatchesFlatModel) {
  const auto flat = parse_file(kModels + "atlas_v3_flat.urdf");
  const auto toes = parse_file(kModels + "atlas_v3_toe.urdf");
  ASSERT_TRUE(flat && toes);
  check_model(*flat, *toes, Expected{});
}

// Non-default options reach the model.
TEST(ToesModel, OtherFractionAndRangeOfMotion) {
  hallux::toes::ToeOptions o;
  o.toe_fraction = 0.2;
  o.flexion_deg = 30;
  o.extension_deg = 60;
  const std::string text = hallux::toes::add_toes_to_file(kModels + "atlas_v3_flat.urdf", o);
  const auto flat = parse_file(kModels + "atlas_v3_flat.urdf");
  const auto toes = urdf::parseURDF(text);
  ASSERT_TRUE(flat && toes);
  check_model(*flat, *toes, Expected{0.2, 30, 60});
}

TEST(ToesModel, OneFootOnly) {
  hallux::toes::ToeOptions o;
  o.feet = {"r_foot"};
  const auto toes = urdf::parseURDF(hallux::toes::add_toes_to_file(kModels + "atlas_v3_flat.urdf", o));
  ASSERT_TRUE(toes);
  EXPECT_TRUE(toes->getLink("r_toe"));
  EXPECT_FALSE(toes->getLink("l_toe"));
}
