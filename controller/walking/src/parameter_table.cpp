#include "hallux/controller/parameter_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace hallux::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& key, const std::string& text) {
  size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(x))
    throw ParameterError(key + " = '" + text + "': not a finite number");
  return x;
}

bool parse_bool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "yes" || v == "on" || v == "1") return true;
  if (v == "false" || v == "no" || v == "off" || v == "0") return false;
  throw ParameterError(key + " = '" + v + "': expected true or false");
}

// The shortest of 15 or 17 digits that reads back as the same double.
std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  if (std::strtod(buf, nullptr) != x) std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The table's rows, bound to one ControllerParameters.
class Builder {
 public:
  explicit Builder(std::vector<ParameterTable::Entry>& out) : out_(out) {}
  void real(const std::string& key, double& f, double lo, double hi, const std::string& unit, const std::string& help) {
    out_.push_back({key, ParameterTable::Type::Real, &f, lo, hi, unit, help});
  }
  void integer(const std::string& key, int& f, double lo, double hi, const std::string& help) {
    out_.push_back({key, ParameterTable::Type::Integer, &f, lo, hi, "", help});
  }
  void boolean(const std::string& key, bool& f, const std::string& help) {
    out_.push_back({key, ParameterTable::Type::Boolean, &f, 0, 1, "", help});
  }
  void text(const std::string& key, std::string& f, const std::string& help) {
    out_.push_back({key, ParameterTable::Type::Text, &f, 0, 0, "", help});
  }
  // weight, kp, kd of a motion task
  void gains(const std::string& section, TaskGains& g, const std::string& what) {
    real(section + ".weight", g.weight, 0, kInf, "", what + ": QP weight");
    real(section + ".kp", g.kp, 0, kInf, "1/s^2", what + ": stiffness");
    real(section + ".kd", g.kd, 0, kInf, "1/s", what + ": damping");
  }
  void balance_set(const std::string& section, BalanceSet& b) {
    real(section + ".k_icp", b.k_icp, 0, 100, "", "ICP feedback gain: the ICP error decays at omega (1 + k)");
    real(section + ".w_momentum_xy", b.w_momentum_xy, 0, kInf, "N^-2", "weight of the horizontal momentum rows");
    real(section + ".w_momentum_z", b.w_momentum_z, 0, kInf, "N^-2", "weight of the vertical momentum row");
    boolean(section + ".hold_height", b.hold_height,
            "PD on the CoM height to the reference; false: the knees set it, its rate is only damped");
    real(section + ".kp_height", b.kp_height, 0, kInf, "1/s^2", "CoM height stiffness (with hold_height)");
    real(section + ".kd_height", b.kd_height, 0, kInf, "1/s", "CoM vertical velocity damping");
    real(section + ".toe_cmp_share", b.toe_cmp_share, 0, 1, "",
         "how far past its hinge a supporting toe link's sole point counts for the CMP (0 hinge, 1 the point)");
  }

 private:
  std::vector<ParameterTable::Entry>& out_;
};

void add_core_and_balance(Builder& b, ControllerParameters& p) {
  b.real("gravity", p.gravity, 0.1, 100, "m/s^2", "gravity of the controller's model");
  b.real("mu", p.core.mu, 0.01, 10, "", "friction coefficient of the QP's cones (below the plant's: a margin)");
  b.boolean("compensate_joint_damping", p.core.compensate_joint_damping,
            "add the URDF's viscous joint damping back onto the torques");
  b.real("null_space_damping", p.core.null_space_damping, 0, 1, "", "damping of the posture's null-space projector");
  b.integer("qp_max_iterations", p.core.qp_max_iterations, 1, 1e6, "active-set iterations before the QP fails");
  b.balance_set("standing", p.balance.standing);
  b.balance_set("walking", p.balance.walking);
  b.real("balance.w_angular_momentum", p.balance.w_angular_momentum, 0, kInf, "(N m)^-2", "angular momentum rows");
  b.real("balance.k_angular", p.balance.k_angular, 0, kInf, "1/s", "angular momentum rate = -k L");
  b.real("balance.cmp_margin", p.balance.cmp_margin, 0, 0.2, "m", "desired CMP kept this far inside the support");
  b.real("w_vdot", p.w_vdot, 0, kInf, "", "joint acceleration regularisation");
  b.real("w_vdot_passive", p.w_vdot_passive, 0, kInf, "", "passive (toe) joint acceleration regularisation");
  b.real("w_rho", p.w_rho, 0, kInf, "N^-2", "contact force multiplier regularisation");
  b.real("rho_min", p.rho_min, 0, kInf, "N", "least force per friction-cone basis vector of a pushing contact");
  b.real("max_effort_ratio", p.max_effort_ratio, 0, kInf, "",
         "a QP answer asking a joint for more than this times its URDF effort limit goes to the fallback hold");
}

void add_body_and_feet(Builder& b, ControllerParameters& p) {
  b.gains("pelvis", p.pelvis, "pelvis orientation");
  b.gains("chest", p.chest, "chest orientation");
  b.gains("posture", p.posture, "privileged posture (null space of the motion tasks)");
  b.text("chest_link", p.chest_link, "link whose orientation the chest task holds");
  b.gains("foot_contact", p.feet.contact, "feet in contact (kp pulls a creeping foot back, kd damps rocking)");
  b.gains("swing", p.feet.swing, "swing foot pose");
  b.real("feet.swing_blend_phase", p.feet.swing_blend_phase, 0, 1, "",
         "swing phase over which the foot blends from its lift-off pose onto the plan");
  b.real("feet.landing_weight_scale", p.feet.landing_weight_scale, 1, 1e3, "",
         "the swing task's weight is this times larger at the swing's end (from feet.landing_phase on)");
  b.real("feet.landing_phase", p.feet.landing_phase, 0, 1, "", "swing phase where the swing weight starts to rise");
  b.real("feet.earliest_touchdown_phase", p.feet.modes.earliest_touchdown_phase, 0, 1, "",
         "swing phase after which measured contact ends the swing");
  b.real("feet.landing_speed", p.feet.modes.landing_speed, 0, 5, "m/s",
         "descent of a foot whose planned swing ended before it touched down");
  b.real("fallback.kp_leg", p.fallback.kp_leg, 0, kInf, "N m/rad", "fallback hold, legs and back");
  b.real("fallback.kd_leg", p.fallback.kd_leg, 0, kInf, "N m s/rad", "fallback hold, legs and back");
  b.real("fallback.kp_arm", p.fallback.kp_arm, 0, kInf, "N m/rad", "fallback hold, arms and neck");
  b.real("fallback.kd_arm", p.fallback.kd_arm, 0, kInf, "N m s/rad", "fallback hold, arms and neck");
}

void add_knee(Builder& b, KneeParameters& k) {
  const char* states[4] = {"straighten", "straight", "collapse", "bent"};
  for (int s = 0; s < 4; ++s)
    b.real(std::string("knee.") + states[s], k.states.knee[s], -1, 3, "rad",
           std::string("desired knee angle in ") + states[s]);
  b.real("knee.straighten_to_straight", k.states.straighten_to_straight, 0, 5, "",
         "Straighten -> Straight after this fraction of the swing time");
  b.real("knee.straight_to_collapse", k.states.straight_to_collapse, 0, 1, "",
         "Straight -> Collapse at this swing phase of the other leg");
  b.real("knee.bent_to_straight", k.states.bent_to_straight, 0, 1, "",
         "Bent -> Straight at this phase of the leg's own swing");
  b.real("knee.limit_margin", k.limit_margin, 0, 1, "rad", "knee target kept this far above its lower limit");
  b.real("knee.weight", k.weight, 0, kInf, "", "privileged row weight of the knees while walking");
  b.real("knee.kp_straight", k.kp_straight, 0, kInf, "1/s^2", "knee stiffness in Straighten and Straight");
  b.real("knee.kd_straight", k.kd_straight, 0, kInf, "1/s", "knee damping in Straighten and Straight");
  b.real("knee.kp_bent", k.kp_bent, 0, kInf, "1/s^2", "knee stiffness in Collapse and Bent");
  b.real("knee.kd_bent", k.kd_bent, 0, kInf, "1/s", "knee damping in Collapse and Bent");
  b.real("knee.target_rate", k.target_rate, 0, kInf, "rad/s", "fastest change of the knee's privileged target");
  b.real("knee.coupling", k.coupling, -10, 10, "",
         "hip and ankle pitch follow this times the knee's privileged acceleration");
}

void add_load(Builder& b, LoadParameters& l) {
  b.boolean("load.enabled", l.enabled, "hand the load over between the feet (force bounds and objectives)");
  b.real("load.unload_start", l.unload_start, 0, 1, "",
         "transfer phase where the trailing foot's bound starts to fall");
  b.real("load.unload_end", l.unload_end, 0, 1, "", "transfer phase where the trailing foot's bound reaches zero");
  b.boolean("load.follow_cmp", l.follow_cmp,
            "hold the unloading at the desired CMP's progress from the trailing to the leading foot");
  b.real("load.cmp_lead", l.cmp_lead, 0, 1, "", "how far the unloading may run ahead of the CMP's progress");
  b.real("load.lag_start", l.lag_start, 0, 1, "m", "ICP lag along the step where the CMP starts to hold the unloading");
  b.real("load.lag_full", l.lag_full, 0, 1, "m", "ICP lag along the step where the CMP holds the unloading fully");
  b.real("load.ramp_in_time", l.ramp_in_time, 0, 1, "s", "time over which a landed foot's force bound rises");
  b.real("load.max_force", l.max_force, 0.1, 10, "BW", "a foot's force bound when not ramped");
  b.real("load.floor", l.floor, 0, 1, "", "share of load.max_force an unloaded or landing foot may still carry");
  b.real("load.force_weight", l.force_weight, 0, kInf, "N^-2", "weight of each foot's force objective");
  b.real("load.cop_weight", l.cop_weight, 0, kInf, "(N m)^-2", "weight of each foot's CoP objective");
  b.boolean("load.toe_tip", l.toe_tip,
            "an unloading toe link too lightly pressed to hold its spring flat pivots on its tip");
  b.real("load.toe_tip_margin", l.toe_tip_margin, 0, 10, "",
         "share of the holdable toe torque (force bound x lever) past which the toe link pivots on its tip");
  b.real("load.heel_share", l.heel_share, 0, 1, "",
         "share of the weight a foot in single support keeps behind its pivot line (least force)");
  b.real("load.heel_release", l.heel_release, 0, 1, "m",
         "the least force fades out as the desired CMP comes this close to the pivot line");
}

void add_toe_off(Builder& b, ToeOffParameters& t) {
  b.boolean("toe_off.enabled", t.enabled, "roll onto the toe link / front edge when the plan hints it");
  b.real("toe_off.cmp_distance", t.cmp_distance, 0, 1, "m",
         "toe-off once the desired CMP is this close to the pivot line");
  b.real("toe_off.min_other_load", t.min_other_load, 0, 1, "",
         "toe-off once the other foot carries this share of the weight");
  b.real("toe_off.max_angle", t.max_angle, 0, 1.6, "rad", "toe angle past which the knee stops bending");
  b.real("toe_off.load_share", t.load_share, 0, 1, "",
         "share of the load-bound toe angle past which the toe is pulled back");
  b.gains("toe_limit", t.limit, "toe-off bound on the toe angle");
  b.real("toe_off.limit_fade", t.limit_fade, 0, 1, "",
         "share of the tip pivot's threshold from which the toe-off bound's weight fades out (1: no fade)");
  b.real(
      "toe_off.front_row_release", t.front_row_release, 0, 1.6, "rad",
      "toe model: the heel part's front row may push in toe-off until the toe bends this far (0: the toe link alone)");
  b.real(
      "toe_off.limit_onset", t.limit_onset, 0, 0.5, "rad",
      "the toe-off bound's weight rises from 0 as the toe angle comes this close to the bound (0: full at the bound)");
  b.real("toe_off.limit_reference_stiffness", t.limit_reference_stiffness, 0, 1e6, "N m/rad",
         "below this toe stiffness the toe-off bound's weight falls in proportion to it (0: off)");
}

}  // namespace

ParameterTable::ParameterTable(ControllerParameters& p) {
  Builder b(entries_);
  add_core_and_balance(b, p);
  add_body_and_feet(b, p);
  add_knee(b, p.knee);
  add_toe_off(b, p.toe_off);
  add_load(b, p.load);
}

const ParameterTable::Entry& ParameterTable::find(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return e;
  throw ParameterError("unknown controller parameter '" + key + "' (hallux-controller --controller-params lists them)");
}

void ParameterTable::set(const std::string& key, const std::string& value) {
  const Entry& e = find(key);
  switch (e.type) {
    case Type::Boolean: *static_cast<bool*>(e.field) = parse_bool(key, value); return;
    case Type::Text:
      if (value.empty()) throw ParameterError(key + ": empty value");
      *static_cast<std::string*>(e.field) = value;
      return;
    case Type::Real:
    case Type::Integer: break;
  }
  const double x = parse_number(key, value);
  if (x < e.lower || x > e.upper)
    throw ParameterError(key + " = " + value + ": outside [" + number_text(e.lower) + ", " + number_text(e.upper) +
                         "]");
  if (e.type == Type::Integer) {
    if (x != std::floor(x)) throw ParameterError(key + " = " + value + ": not a whole number");
    *static_cast<int*>(e.field) = static_cast<int>(x);
  } else {
    *static_cast<double*>(e.field) = x;
  }
}

void ParameterTable::set_assignment(const std::string& key_value) {
  const size_t eq = key_value.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ParameterError("'" + key_value + "': expected KEY=VALUE, e.g. walking.k_icp=2.5");
  set(trim(key_value.substr(0, eq)), trim(key_value.substr(eq + 1)));
}

void ParameterTable::read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParameterError(path + ": cannot open the controller config file");
  std::string line, section;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n) + ": ";
    const std::string body = trim(line.substr(0, line.find('#')));
    if (body.empty()) continue;
    if (body.front() == '[') {
      if (body.back() != ']' || body.size() < 3) throw ParameterError(where + "expected [section], got '" + body + "'");
      section = trim(body.substr(1, body.size() - 2));
      continue;
    }
    const size_t eq = body.find('=');
    if (eq == std::string::npos) throw ParameterError(where + "expected 'key = value', got '" + body + "'");
    const std::string key = trim(body.substr(0, eq));
    try {
      set(section.empty() ? key : section + "." + key, trim(body.substr(eq + 1)));
    } catch (const ParameterError& e) {
      throw ParameterError(where + e.what());
    }
  }
}

std::string ParameterTable::value_text(const Entry& e) const {
  switch (e.type) {
    case Type::Real: return number_text(*static_cast<const double*>(e.field));
    case Type::Integer: return std::to_string(*static_cast<const int*>(e.field));
    case Type::Boolean: return *static_cast<const bool*>(e.field) ? "true" : "false";
    case Type::Text: return *static_cast<const std::string*>(e.field);
  }
  return "";
}

void ParameterTable::write(std::ostream& out) const {
  out << "# hallux controller parameters (key = value; hallux-controller --controller-config FILE)\n";
  for (const Entry& e : entries_) {
    out << e.key << " = " << value_text(e) << "  # " << e.help;
    if (!e.unit.empty()) out << " [" << e.unit << "]";
    out << "\n";
  }
}

}  // namespace hallux::controller
