// Small URDF/XML helpers shared by the toe split (internal to the library).
#pragma once

#include <tinyxml2.h>
#include <Eigen/Core>
#include <string>

namespace hallux::toes::xml {

// %.12g: far below every tolerance that matters (1e-12 relative) yet
// readable; "-0" is written as "0".
std::string format_number(double value);
std::string format_vector(const Eigen::Vector3d& v);

// "x y z"; throws ToeError naming `what` if it is not three numbers.
Eigen::Vector3d parse_vector(const char* text, const std::string& what);
// A number attribute; throws ToeError naming `what` if absent or malformed.
double number_attribute(const tinyxml2::XMLElement& el, const char* name, const std::string& what);

// URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

struct Origin {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};
// The <origin> child of `el` (URDF default: identity when absent).
Origin read_origin(const tinyxml2::XMLElement& el, const std::string& what);
// Sets the <origin> child's xyz (creating it, rpy "0 0 0", if absent).
void write_origin_xyz(tinyxml2::XMLElement& el, const Eigen::Vector3d& xyz);

tinyxml2::XMLElement* find_named_child(tinyxml2::XMLElement& parent, const char* tag, const std::string& name);
// The <geometry><shape> grandchild of `el`, or nullptr.
tinyxml2::XMLElement* geometry_shape(tinyxml2::XMLElement& el, const char* shape);

}  // namespace hallux::toes::xml
