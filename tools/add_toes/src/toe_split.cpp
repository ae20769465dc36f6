#include "hallux/toes/toe_split.hpp"

#include <tinyxml2.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>
#include <vector>

#include "hallux/toes/mass_split.hpp"
#include "urdf_xml.hpp"

namespace hallux::toes {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using xml::format_number;
using xml::format_vector;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kContactPrefix = "sole_contact_";

// Prints in the flat model's layout (two spaces per level, " />" for empty
// elements, as Python's ElementTree writes) so that a diff of flat and toe
// models shows only what the tool changed; tinyxml2 would use four spaces
// and "/>".
class UrdfPrinter : public tinyxml2::XMLPrinter {
 public:
  UrdfPrinter() : tinyxml2::XMLPrinter(nullptr, false, 0) {}

 protected:
  void PrintSpace(int depth) override {
    for (int i = 0; i < depth; ++i) Write("  ");
  }
  // tinyxml2 closes an empty element with Write("/>"); nothing else writes
  // exactly that (text and attribute values have '>' escaped).
  void Write(const char* data, std::size_t size) override {
    if (size == 2 && data[0] == '/' && data[1] == '>') {
      tinyxml2::XMLPrinter::Write(" />", 3);
    } else {
      tinyxml2::XMLPrinter::Write(data, size);
    }
  }
  using tinyxml2::XMLPrinter::Write;
};

bool has_suffix_no_case(const std::string& s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const auto a = static_cast<unsigned char>(s[s.size() - suffix.size() + i]);
    if (std::tolower(a) != suffix[i]) return false;
  }
  return true;
}

XMLElement* find_link(XMLElement& robot, const std::string& name) { return xml::find_named_child(robot, "link", name); }

bool is_contact_sphere(XMLElement& collision) {
  const char* name = collision.Attribute("name");
  return name != nullptr && std::string_view(name).rfind(kContactPrefix, 0) == 0 &&
         xml::geometry_shape(collision, "sphere") != nullptr;
}

// The box of a visual/collision element in its link's frame; requires an
// axis-aligned origin (every box the Atlas generator writes is).
AlignedBox read_box(XMLElement& el, const std::string& what) {
  XMLElement* box = xml::geometry_shape(el, "box");
  if (box == nullptr) throw ToeError(what + " has no <geometry><box>");
  const xml::Origin origin = xml::read_origin(el, what);
  if (origin.rpy.cwiseAbs().maxCoeff() > 1e-12) {
    throw ToeError(what + " is rotated (origin rpy " + format_vector(origin.rpy) +
                   "); the tool splits axis-aligned boxes only: give the box rpy=\"0 0 0\"");
  }
  const Eigen::Vector3d size = xml::parse_vector(box->Attribute("size"), what + " box size");
  if (size.minCoeff() <= 0.0) throw ToeError(what + " box size must be positive");
  return {origin.xyz - 0.5 * size, origin.xyz + 0.5 * size};
}

void write_box(XMLElement& el, const AlignedBox& box, const Eigen::Vector3d& frame_origin) {
  xml::write_origin_xyz(el, box.centre() - frame_origin);
  xml::geometry_shape(el, "box")->SetAttribute("size", format_vector(box.size()).c_str());
}

// Cuts the box of `el` (foot frame) at split_x.  `el` keeps the part
// x < split_x; the part beyond is returned as a new element in the toe frame,
// or nullptr if there is none.  A box wholly beyond the cut moves to the toe.
XMLElement* cut_box(XMLElement& el, double split_x, const Eigen::Vector3d& joint, const std::string& what) {
  const AlignedBox box = read_box(el, what);
  if (box.max.x() <= split_x) return nullptr;
  auto* front = el.DeepClone(el.GetDocument())->ToElement();
  AlignedBox front_box = box;
  front_box.min.x() = std::max(box.min.x(), split_x);
  write_box(*front, front_box, joint);
  if (box.min.x() >= split_x) {
    el.Parent()->DeleteChild(&el);
  } else {
    AlignedBox rear = box;
    rear.max.x() = split_x;
    write_box(el, rear, Eigen::Vector3d::Zero());
  }
  return front;
}

XMLElement* new_sphere(XMLDocument& doc, const Eigen::Vector3d& centre, const char* radius) {
  XMLElement* collision = doc.NewElement("collision");
  XMLElement* origin = collision->InsertNewChildElement("origin");
  origin->SetAttribute("xyz", format_vector(centre).c_str());
  origin->SetAttribute("rpy", "0 0 0");
  collision->InsertNewChildElement("geometry")->InsertNewChildElement("sphere")->SetAttribute("radius", radius);
  return collision;
}

// Contact spheres: each one stays on its side of the cut, and each gets a
// mirror image on its side at the same inset from the cut as it has from the
// sole end it sits at, so both parts have a full set of corners.  Spheres are
// then numbered per link, rear ones first (the flat model's order).
void split_contacts(XMLElement& foot, XMLElement& toe, const AlignedBox& sole, double split_x,
                    const Eigen::Vector3d& joint, const std::string& what) {
  XMLDocument& doc = *foot.GetDocument();
  std::vector<XMLElement*> heel_spheres, toe_spheres;
  for (XMLElement* c = foot.FirstChildElement("collision"); c != nullptr; c = c->NextSiblingElement("collision")) {
    if (!is_contact_sphere(*c)) continue;
    const double x = xml::read_origin(*c, what + " " + c->Attribute("name")).xyz.x();
    (x <= split_x ? heel_spheres : toe_spheres).push_back(c);
  }
  XMLElement* last_heel = heel_spheres.empty() ? xml::find_named_child(foot, "collision", "sole") : heel_spheres.back();
  std::vector<XMLElement*> heel_new;
  for (XMLElement* s : heel_spheres) {
    Eigen::Vector3d c = xml::read_origin(*s, what).xyz;
    c.x() = split_x - (c.x() - sole.min.x());
    heel_new.push_back(new_sphere(doc, c, xml::geometry_shape(*s, "sphere")->Attribute("radius")));
  }
  for (XMLElement* s : heel_new) last_heel = foot.InsertAfterChild(last_heel, s)->ToElement();
  heel_spheres.insert(heel_spheres.end(), heel_new.begin(), heel_new.end());

  std::vector<XMLElement*> toe_final;
  for (XMLElement* s : toe_spheres) {
    Eigen::Vector3d c = xml::read_origin(*s, what).xyz;
    c.x() = split_x + (sole.max.x() - c.x());
    toe_final.push_back(new_sphere(doc, c - joint, xml::geometry_shape(*s, "sphere")->Attribute("radius")));
  }
  for (XMLElement* s : toe_spheres) {
    auto* moved = s->DeepClone(&doc)->ToElement();
    xml::write_origin_xyz(*moved, xml::read_origin(*s, what).xyz - joint);
    foot.DeleteChild(s);
    toe_final.push_back(moved);
  }
  for (XMLElement* s : toe_final) toe.InsertEndChild(s);

  int i = 0;
  for (XMLElement* s : heel_spheres) s->SetAttribute("name", (kContactPrefix + std::to_string(i++)).c_str());
  i = 0;
  for (XMLElement* s : toe_final) s->SetAttribute("name", (kContactPrefix + std::to_string(i++)).c_str());
}

RigidInertia read_inertial(XMLElement& link, const std::string& what) {
  XMLElement* inertial = link.FirstChildElement("inertial");
  XMLElement* mass = inertial ? inertial->FirstChildElement("mass") : nullptr;
  XMLElement* inertia = inertial ? inertial->FirstChildElement("inertia") : nullptr;
  if (mass == nullptr || inertia == nullptr) {
    throw ToeError(what +
                   " has no <inertial> with <mass> and <inertia>; the toe's share "
                   "of the mass cannot be computed without them");
  }
  RigidInertia r;
  r.mass = xml::number_attribute(*mass, "value", what + " mass");
  const xml::Origin origin = xml::read_origin(*inertial, what + " inertial");
  r.com = origin.xyz;
  const auto get = [&](const char* n) { return xml::number_attribute(*inertia, n, what + " inertia"); };
  Eigen::Matrix3d local;
  local << get("ixx"), get("ixy"), get("ixz"), get("ixy"), get("iyy"), get("iyz"), get("ixz"), get("iyz"), get("izz");
  const Eigen::Matrix3d rot = xml::rotation_from_rpy(origin.rpy);
  r.inertia = rot * local * rot.transpose();  // into the link frame's axes
  return r;
}

void write_inertial(XMLElement& inertial, const RigidInertia& r, const Eigen::Vector3d& frame_origin) {
  auto child = [&](const char* tag) {
    XMLElement* c = inertial.FirstChildElement(tag);
    return c ? c : inertial.InsertNewChildElement(tag);
  };
  child("mass")->SetAttribute("value", format_number(r.mass).c_str());
  XMLElement* origin = child("origin");
  origin->SetAttribute("xyz", format_vector(r.com - frame_origin).c_str());
  origin->SetAttribute("rpy", "0 0 0");
  XMLElement* inertia = child("inertia");
  const char* names[3][3] = {{"ixx", "ixy", "ixz"}, {nullptr, "iyy", "iyz"}, {nullptr, nullptr, "izz"}};
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) inertia->SetAttribute(names[i][j], format_number(r.inertia(i, j)).c_str());
  }
}

XMLElement* new_inertial(XMLDocument& doc) {
  XMLElement* inertial = doc.NewElement("inertial");
  inertial->InsertNewChildElement("mass");
  inertial->InsertNewChildElement("origin");
  inertial->InsertNewChildElement("inertia");
  return inertial;
}

XMLElement* parent_joint_of(XMLElement& robot, const std::string& link) {
  for (XMLElement* j = robot.FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const XMLElement* child = j->FirstChildElement("child");
    const char* name = child ? child->Attribute("link") : nullptr;
    if (name != nullptr && link == name) return j;
  }
  return nullptr;
}

XMLElement* new_toe_joint(XMLDocument& doc, const std::string& foot, const ToeNames& names,
                          const Eigen::Vector3d& joint, const ToeOptions& o) {
  XMLElement* j = doc.NewElement("joint");
  j->SetAttribute("name", names.joint.c_str());
  j->SetAttribute("type", "revolute");
  XMLElement* origin = j->InsertNewChildElement("origin");
  origin->SetAttribute("xyz", format_vector(joint).c_str());
  origin->SetAttribute("rpy", "0 0 0");
  // +y across the foot: a positive angle turns the toe tip down (flexion).
  j->InsertNewChildElement("axis")->SetAttribute("xyz", "0 1 0");
  j->InsertNewChildElement("parent")->SetAttribute("link", foot.c_str());
  j->InsertNewChildElement("child")->SetAttribute("link", names.link.c_str());
  XMLElement* dynamics = j->InsertNewChildElement("dynamics");
  dynamics->SetAttribute("damping", format_number(o.damping).c_str());
  dynamics->SetAttribute("friction", "0");
  XMLElement* limit = j->InsertNewChildElement("limit");
  limit->SetAttribute("effort", format_number(o.effort).c_str());
  limit->SetAttribute("velocity", format_number(o.velocity).c_str());
  limit->SetAttribute("lower", format_number(-o.extension_deg * kPi / 180.0).c_str());
  limit->SetAttribute("upper", format_number(o.flexion_deg * kPi / 180.0).c_str());
  return j;
}

FootReport split_foot(XMLElement& robot, const std::string& foot_name, const ToeOptions& o) {
  XMLDocument& doc = *robot.GetDocument();
  XMLElement* foot = find_link(robot, foot_name);
  if (foot == nullptr) {
    throw ToeError("foot link '" + foot_name +
                   "' not found; pass --foot with the name of a "
                   "<link> of the model (or omit --foot to use every link with a sole box)");
  }
  const std::string what = "link '" + foot_name + "'";
  FootReport report;
  report.foot = foot_name;
  report.toe = toe_names_for(foot_name);
  if (find_link(robot, report.toe.link) != nullptr ||
      xml::find_named_child(robot, "joint", report.toe.joint) != nullptr) {
    throw ToeError(what + ": the model already has a link '" + report.toe.link + "' or joint '" + report.toe.joint +
                   "'; does it already have toes? Use the flat-foot model as --in");
  }
  XMLElement* sole = xml::find_named_child(*foot, "collision", "sole");
  if (sole == nullptr || xml::geometry_shape(*sole, "box") == nullptr) {
    throw ToeError(what +
                   " has no <collision name=\"sole\"> with a <box>; the tool needs the "
                   "foot's sole box (foot frame, x forward, z up, bottom face = sole) "
                   "to know where to cut: add one or pick another --foot");
  }
  const AlignedBox sole_box = read_box(*sole, what + " sole collision");
  const double length = sole_box.size().x();
  const double split_x = sole_box.min.x() + (1.0 - o.toe_fraction) * length;
  // Hinge at the sole box's mid-height: a toe joint sits inside the foot
  // structure, as the metatarsophalangeal joint does above the sole, and
  // mid-height is the one place that depends only on the box itself.
  const Eigen::Vector3d joint(split_x, sole_box.centre().y(), sole_box.centre().z());

  const RigidInertia mass = read_inertial(*foot, what);
  MassSplit parts;
  try {
    parts = split_mass(mass, sole_box, split_x);
  } catch (const std::invalid_argument& e) {
    throw ToeError(what + ": " + e.what());
  }

  XMLElement* toe = doc.NewElement("link");
  toe->SetAttribute("name", report.toe.link.c_str());
  XMLElement* toe_inertial = toe->InsertEndChild(new_inertial(doc))->ToElement();
  write_inertial(*toe_inertial, parts.toe, joint);
  write_inertial(*foot->FirstChildElement("inertial"), parts.heel, Eigen::Vector3d::Zero());

  if (XMLElement* visual = xml::find_named_child(*foot, "visual", "box");
      visual != nullptr && xml::geometry_shape(*visual, "box") != nullptr) {
    if (XMLElement* front = cut_box(*visual, split_x, joint, what + " box visual")) {
      toe->InsertEndChild(front);
    }
  }
  toe->InsertEndChild(cut_box(*sole, split_x, joint, what + " sole collision"));
  split_contacts(*foot, *toe, sole_box, split_x, joint, what);

  robot.InsertAfterChild(foot, toe);
  robot.InsertAfterChild(
      foot, doc.NewComment((" " + report.toe.link + ": front " + format_number(100.0 * o.toe_fraction) + " % of " +
                            foot_name + ", added by hallux-add-toes ")
                               .c_str()));
  XMLElement* after = parent_joint_of(robot, foot_name);
  if (after == nullptr) after = robot.LastChildElement();
  robot.InsertAfterChild(after, new_toe_joint(doc, foot_name, report.toe, joint, o));

  report.foot_length = length;
  report.split_x = split_x;
  report.foot_mass = mass.mass;
  report.heel_mass = parts.heel.mass;
  report.toe_mass = parts.toe.mass;
  report.toe_mass_scale = parts.toe_mass_scale;
  return report;
}

XMLElement& robot_of(XMLDocument& doc) {
  XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string_view(robot->Name()) != "robot") {
    throw ToeError("the input is not a URDF: its root element must be <robot>");
  }
  return *robot;
}

}  // namespace

ToeNames toe_names_for(const std::string& foot) {
  const bool suffix = has_suffix_no_case(foot, "foot");
  std::string prefix = suffix ? foot.substr(0, foot.size() - 4) : foot + "_";
  // "LeftFoot" -> "LeftToe": keep the case of the replaced word's first letter.
  const bool upper = suffix && std::isupper(static_cast<unsigned char>(foot[foot.size() - 4]));
  std::string side = prefix;
  if (!side.empty() && side.back() == '_') side.pop_back();
  return {prefix + (upper ? "Toe" : "toe"), side.empty() ? std::string("leg_toe") : side + "_leg_toe"};
}

void validate(const ToeOptions& o) {
  if (!(o.toe_fraction > 0.0 && o.toe_fraction < 1.0)) {
    throw ToeError("--toe-fraction must be between 0 and 1 (exclusive), got " + format_number(o.toe_fraction) +
                   "; the paper's value is 0.25");
  }
  const auto angle = [](double v, const char* option) {
    if (!(v >= 0.0 && v <= 180.0)) {
      throw ToeError(std::string(option) + " must be between 0 and 180 degrees, got " + format_number(v));
    }
  };
  angle(o.flexion_deg, "--flexion-deg");
  angle(o.extension_deg, "--extension-deg");
  if (!(o.damping >= 0.0)) throw ToeError("--damping must be >= 0, got " + format_number(o.damping));
  if (!(o.effort >= 0.0)) throw ToeError("--effort must be >= 0, got " + format_number(o.effort));
  if (!(o.velocity > 0.0)) throw ToeError("--velocity must be > 0, got " + format_number(o.velocity));
}

std::vector<std::string> links_with_sole_box(const XMLDocument& doc) {
  std::vector<std::string> links;
  const XMLElement* robot = doc.RootElement();
  if (robot == nullptr) return links;
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    for (const XMLElement* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
      const char* name = c->Attribute("name");
      const XMLElement* g = c->FirstChildElement("geometry");
      if (name && std::string_view(name) == "sole" && g && g->FirstChildElement("box")) {
        links.emplace_back(l->Attribute("name") ? l->Attribute("name") : "");
        break;
      }
    }
  }
  return links;
}

std::vector<FootReport> add_toes(XMLDocument& doc, const ToeOptions& options) {
  validate(options);
  XMLElement& robot = robot_of(doc);
  std::vector<std::string> feet = options.feet.empty() ? links_with_sole_box(doc) : options.feet;
  if (feet.empty()) {
    throw ToeError(
        "no link has a <collision name=\"sole\"> box, so there is no foot to split; "
        "add sole boxes or name the feet with --foot");
  }
  std::vector<FootReport> reports;
  for (const std::string& foot : feet) reports.push_back(split_foot(robot, foot, options));
  const char* old_name = robot.Attribute("name");
  const std::string name =
      options.robot_name.empty() ? std::string(old_name ? old_name : "robot") + "_toe" : options.robot_name;
  robot.SetAttribute("name", name.c_str());
  return reports;
}

std::string print_urdf(const XMLDocument& doc) {
  UrdfPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::string add_toes_to_file(const std::string& in_path, const ToeOptions& options, std::vector<FootReport>* reports) {
  XMLDocument doc;
  const tinyxml2::XMLError err = doc.LoadFile(in_path.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    throw ToeError("cannot open input '" + in_path + "': check the --in path");
  }
  if (err != tinyxml2::XML_SUCCESS) {
    throw ToeError("input '" + in_path + "' is not well-formed XML: " + doc.ErrorStr());
  }
  std::vector<FootReport> r = add_toes(doc, options);
  if (reports != nullptr) *reports = std::move(r);
  return print_urdf(doc);
}

}  // namespace hallux::toes
