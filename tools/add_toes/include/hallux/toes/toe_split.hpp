// Giving a humanoid URDF toe joints: each foot link is cut across at a
// fraction of its sole length and the front part becomes a toe link hinged
// to the rest.  The rules are described in plant/models/README.md.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tinyxml2 {
class XMLDocument;
}

namespace hallux::toes {

// An input or option the tool cannot work with; what() says what is wrong
// and how to fix it.
class ToeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ToeOptions {
  std::vector<std::string> feet;  // empty: every link with a "sole" box collision
  double toe_fraction = 0.25;     // toe length / foot (sole box) length
  double flexion_deg = 45.0;      // upper limit, toe tip down
  double extension_deg = 70.0;    // -lower limit, toe tip up
  double damping = 0.1;           // N m s / rad, written to <dynamics>
  double effort = 0.0;            // N m; 0 = passive joint
  double velocity = 12.0;         // rad/s, as the Atlas v3 leg joints
  // <robot name> of the output; empty: the input's name + "_toe", so a
  // ROBOT_STATE's model_name tells the two models apart.
  std::string robot_name;
};

// Names the tool gives a foot's toe link and joint.  A trailing "foot" is
// replaced (case of its first letter kept): "l_foot" -> link "l_toe", joint
// "l_leg_toe", "LeftFoot" -> "LeftToe", "Left_leg_toe" (side = what precedes
// "foot", without the underscore); a name without that suffix gets
// "<foot>_toe" and "<foot>_leg_toe".
struct ToeNames {
  std::string link;
  std::string joint;
};
ToeNames toe_names_for(const std::string& foot);

struct FootReport {
  std::string foot;
  ToeNames toe;
  double foot_length = 0.0;  // m, sole box along foot x
  double split_x = 0.0;      // m, foot frame
  double foot_mass = 0.0;
  double heel_mass = 0.0;
  double toe_mass = 0.0;
  double toe_mass_scale = 1.0;  // < 1 when the uniform split had to be reduced
};

// Throws ToeError if an option is out of range.
void validate(const ToeOptions& options);

// Links of `doc` that have a <collision name="sole"> with a box.
std::vector<std::string> links_with_sole_box(const tinyxml2::XMLDocument& doc);

// Edits `doc` in place; throws ToeError (doc then partially edited).
std::vector<FootReport> add_toes(tinyxml2::XMLDocument& doc, const ToeOptions& options);

// The URDF text as the tool writes it (two-space indentation).
std::string print_urdf(const tinyxml2::XMLDocument& doc);

// Reads `in_path`, adds toes, returns the output text; throws ToeError.
std::string add_toes_to_file(const std::string& in_path, const ToeOptions& options,
                             std::vector<FootReport>* reports = nullptr);

}  // namespace hallux::toes
