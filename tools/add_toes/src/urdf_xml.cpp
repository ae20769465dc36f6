#include "urdf_xml.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hallux/toes/toe_split.hpp"

namespace hallux::toes::xml {

std::string format_number(double value) {
  if (value == 0.0) value = 0.0;  // turns -0 into 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", value);
  return buf;
}

std::string format_vector(const Eigen::Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}

Eigen::Vector3d parse_vector(const char* text, const std::string& what) {
  if (text == nullptr) throw ToeError(what + " is missing");
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  Eigen::Vector3d v;
  std::string rest;
  if (!(in >> v.x() >> v.y() >> v.z()) || (in >> rest) || !v.allFinite()) {
    throw ToeError(what + " must be three numbers, got \"" + text + "\"");
  }
  return v;
}

double number_attribute(const tinyxml2::XMLElement& el, const char* name, const std::string& what) {
  double value = 0.0;
  if (el.QueryDoubleAttribute(name, &value) != tinyxml2::XML_SUCCESS || !std::isfinite(value)) {
    throw ToeError(what + ": attribute " + name + " is missing or not a number");
  }
  return value;
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Origin read_origin(const tinyxml2::XMLElement& el, const std::string& what) {
  Origin o;
  const tinyxml2::XMLElement* origin = el.FirstChildElement("origin");
  if (origin == nullptr) return o;
  if (const char* xyz = origin->Attribute("xyz")) o.xyz = parse_vector(xyz, what + " origin xyz");
  if (const char* rpy = origin->Attribute("rpy")) o.rpy = parse_vector(rpy, what + " origin rpy");
  return o;
}

void write_origin_xyz(tinyxml2::XMLElement& el, const Eigen::Vector3d& xyz) {
  tinyxml2::XMLElement* origin = el.FirstChildElement("origin");
  if (origin == nullptr) {
    origin = el.GetDocument()->NewElement("origin");
    el.InsertFirstChild(origin);
    origin->SetAttribute("xyz", "");
    origin->SetAttribute("rpy", "0 0 0");
  }
  origin->SetAttribute("xyz", format_vector(xyz).c_str());
}

tinyxml2::XMLElement* find_named_child(tinyxml2::XMLElement& parent, const char* tag, const std::string& name) {
  for (tinyxml2::XMLElement* c = parent.FirstChildElement(tag); c != nullptr; c = c->NextSiblingElement(tag)) {
    const char* n = c->Attribute("name");
    if (n != nullptr && name == n) return c;
  }
  return nullptr;
}

tinyxml2::XMLElement* geometry_shape(tinyxml2::XMLElement& el, const char* shape) {
  tinyxml2::XMLElement* geometry = el.FirstChildElement("geometry");
  return geometry == nullptr ? nullptr : geometry->FirstChildElement(shape);
}

}  // namespace hallux::toes::xml
