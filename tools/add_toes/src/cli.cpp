#include "hallux/toes/cli.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <ostream>

#include "hallux/toes/toe_split.hpp"

namespace hallux::toes {

namespace {

constexpr const char* kUsage = R"(usage: hallux-add-toes --in FLAT.urdf --out TOE.urdf [options]

Gives a humanoid URDF toe joints: each foot link is cut across its sole box
at (1 - fraction) of its length; the front part becomes a toe link on a
revolute joint about the foot's y axis at the cut, at the sole box's
mid-height.  Mass, CoM and inertia of each foot are shared so that at toe
angle 0 heel + toe equal the original foot (rule: plant/models/README.md).

options:
  --in FILE             input URDF (feet need a <collision name="sole"> box)
  --out FILE            output URDF
  --foot LINK           foot link to split; repeatable (default: every link
                        with a sole box collision)
  --toe-fraction F      toe length / foot length, 0 < F < 1 (default 0.25)
  --flexion-deg D       upper limit, toe tip down (default 45)
  --extension-deg D     lower limit is -D, toe tip up (default 70)
  --damping B           <dynamics damping> in N m s/rad (default 0.1)
  --robot-name NAME     <robot name> of the output (default: the input's name + "_toe")
  --effort T            <limit effort> in N m (default 0: passive joint)
  --velocity W          <limit velocity> in rad/s (default 12)
  -h, --help            this text

names: foot "l_foot" gives link "l_toe" and joint "l_leg_toe"; a foot name
without a "foot" suffix, e.g. "LF", gives "LF_toe" and "LF_leg_toe".
joint sign: axis +y of the foot frame, positive = flexion (toe tip down).
)";

struct UsageError {
  std::string message;
};

double parse_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw UsageError{option + " needs a number, got \"" + text + "\""};
  }
  return v;
}

}  // namespace

int run_add_toes(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ToeOptions options;
  std::string in_path, out_path;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "-h" || a == "--help") {
        out << kUsage;
        return 0;
      }
      if (i + 1 >= args.size())
        throw UsageError{a.rfind("--", 0) == 0 ? a + " needs a value" : "unexpected argument \"" + a + "\""};
      const std::string& v = args[++i];
      if (a == "--in")
        in_path = v;
      else if (a == "--out")
        out_path = v;
      else if (a == "--foot")
        options.feet.push_back(v);
      else if (a == "--toe-fraction")
        options.toe_fraction = parse_number(a, v);
      else if (a == "--flexion-deg")
        options.flexion_deg = parse_number(a, v);
      else if (a == "--extension-deg")
        options.extension_deg = parse_number(a, v);
      else if (a == "--damping")
        options.damping = parse_number(a, v);
      else if (a == "--robot-name")
        options.robot_name = v;
      else if (a == "--effort")
        options.effort = parse_number(a, v);
      else if (a == "--velocity")
        options.velocity = parse_number(a, v);
      else
        throw UsageError{"unknown option \"" + a + "\""};
    }
    if (in_path.empty() || out_path.empty()) throw UsageError{"both --in and --out are required"};
    validate(options);
  } catch (const UsageError& e) {
    err << "hallux-add-toes: error: " << e.message << "\n(see hallux-add-toes --help)\n";
    return 2;
  } catch (const ToeError& e) {
    err << "hallux-add-toes: error: " << e.what() << "\n";
    return 2;
  }

  try {
    std::vector<FootReport> reports;
    const std::string text = add_toes_to_file(in_path, options, &reports);
    std::ofstream file(out_path, std::ios::binary);
    if (!(file << text) || !file.flush()) {
      throw ToeError("cannot write output '" + out_path + "': check that its folder exists and is writable");
    }
    for (const FootReport& r : reports) {
      out << r.foot << ": length " << r.foot_length << " m, split at x = " << r.split_x << " m; " << r.toe.link << " "
          << r.toe_mass << " kg, heel " << r.heel_mass << " kg (foot " << r.foot_mass << " kg); joint " << r.toe.joint;
      if (r.toe_mass_scale < 1.0) {
        out << "; toe mass reduced to " << r.toe_mass_scale
            << " of the uniform share to keep the heel inertia physical";
      }
      out << "\n";
    }
    out << "wrote " << out_path << "\n";
  } catch (const ToeError& e) {
    err << "hallux-add-toes: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace hallux::toes
