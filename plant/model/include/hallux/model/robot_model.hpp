#pragma once
// The robot model shared by plant, controller, planner and renderer: what a
// URDF says, in plain Eigen types, with no simulator attached.  Immutable once
// loaded (per-call work goes in the caller's own workspace).

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace hallux::model {

// Thrown for any model that cannot be used; what() names the file, the element
// and the fix.
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Inertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, link axes
};

enum class GeometryType { Box, Sphere, Cylinder, Mesh };

struct Geometry {
  std::string name;
  GeometryType type = GeometryType::Box;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();            // box
  double radius = 0.0;                                       // sphere, cylinder
  double length = 0.0;                                       // cylinder (along z)
  std::string mesh_filename;                                 // as written in the URDF
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

struct Link {
  std::string name;
  Inertial inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  int parent_joint = -1;  // index in RobotModel::joints; -1 for the root
};

struct Joint {
  std::string name;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child joint frame in parent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, joint frame
  double lower = 0.0, upper = 0.0;                           // rad
  double effort = 0.0, velocity = 0.0, damping = 0.0;
  bool is_toe = false;  // the child is a toe link: a passive spring joint
};

// A sole contact point: a collision sphere named "sole_contact_*".
struct ContactPoint {
  int link = -1;
  int foot = 0;                                      // 0 left, 1 right
  bool on_toe = false;                               // on the toe link
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // sphere centre, link frame
  double radius = 0.0;
  // The point where the sphere touches a flat floor when the sole is flat.
  Eigen::Vector3d sole_point() const { return centre - radius * Eigen::Vector3d::UnitZ(); }
};

struct RobotModel {
  std::string name;
  std::string source;         // file it came from
  std::vector<Link> links;    // links[0] is the root (floating base)
  std::vector<Joint> joints;  // revolute joints, parents before children
  std::vector<ContactPoint> contacts;
  int foot_link[2] = {-1, -1};  // heel part (or whole foot) per side
  int toe_link[2] = {-1, -1};   // -1 on a flat-foot model
  int toe_joint[2] = {-1, -1};

  bool has_toes() const { return toe_joint[0] >= 0 && toe_joint[1] >= 0; }
  int num_joints() const { return static_cast<int>(joints.size()); }
  double total_mass() const;
  int find_link(const std::string& name) const;   // -1 when absent
  int find_joint(const std::string& name) const;  // -1 when absent
  std::vector<std::string> joint_names() const;
  // Joints a controller drives (all but the toe springs), in model order.
  std::vector<int> actuated_joints() const;
};

// Parse a URDF.  Accepts revolute and continuous joints (fixed joints are
// merged into their parent link); throws ModelError otherwise.
RobotModel load_urdf(const std::string& path);
RobotModel parse_urdf(const std::string& xml, const std::string& source_name);

}  // namespace hallux::model
