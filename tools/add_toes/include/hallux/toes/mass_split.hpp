// Dividing a rigid foot's mass properties between a heel part and a toe link
// so that, at toe angle 0, the pair is dynamically identical to the foot.
#pragma once

#include <Eigen/Core>

namespace hallux::toes {

// Mass properties of one body, all in one frame: CoM position in that frame,
// inertia about the CoM with that frame's axes.
struct RigidInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// Axis-aligned box given by its corners.
struct AlignedBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d size() const { return max - min; }
  Eigen::Vector3d centre() const { return 0.5 * (min + max); }
};

struct MassSplit {
  RigidInertia heel;  // foot frame
  RigidInertia toe;   // foot frame
  // Toe mass / (length fraction * foot mass): 1 when the uniform-density
  // split is physically valid, less when the toe mass had to be reduced.
  double toe_mass_scale = 1.0;
};

// The heel must keep at least this fraction of the foot's RMS mass spread
// along every direction (see split_mass).  A uniform heel of 75 % of the foot's
// length would keep 0.75 along x and 1.0 across, so 0.5 only rejects heels
// whose mass would be squeezed towards a plane or a line.
inline constexpr double kMinHeelSpread = 0.5;

// Second moment of mass about the CoM, S = sum m r r^T, from the inertia
// I = tr(S) E - S; S is what must stay positive semi-definite for the
// inertia to belong to a real mass distribution (that is the triangle
// inequalities plus positivity).
Eigen::Matrix3d second_moment(const Eigen::Matrix3d& inertia);
Eigen::Matrix3d inertia_from_second_moment(const Eigen::Matrix3d& second_moment);

// True if `inertia` is symmetric and realisable by a non-negative mass
// distribution, i.e. positive definite with the triangle inequalities.
bool is_physical_inertia(const Eigen::Matrix3d& inertia, double tolerance = 1e-12);

// Solid box inertia about its centre, box axes.
Eigen::Matrix3d solid_box_inertia(double mass, const Eigen::Vector3d& size);

// Two bodies as one (same frame).
RigidInertia combine(const RigidInertia& a, const RigidInertia& b);

// The rule.  The toe is the part of `sole` with x > split_x.
//  1. Uniform density along x: toe mass = fraction * foot mass, fraction =
//     (max.x - split_x) / length; toe CoM x at the centre of its box part,
//     toe CoM y and z equal to the foot's (the source CoM is not at the mesh
//     box centre, so the measured CoM is the only data on the lateral and
//     vertical distribution); toe inertia = solid box of its part.
//  2. Heel = foot minus toe: mass m - m_t, CoM from the CoM balance, and
//     second moment S_h = S - S_t - m_t d_t d_t^T - m_h d_h d_h^T
//     (d = part CoM - foot CoM), so mass, CoM and inertia about the CoM of the
//     pair equal the foot's exactly.
//  3. Validity: S_h >= kMinHeelSpread^2 * (m_h / m) * S, i.e. the heel's RMS
//     spread along every direction is at least kMinHeelSpread times the
//     foot's.  If step 1 breaks it, the toe mass (and with it the toe's box
//     inertia, which is proportional to it) is scaled down to the largest
//     value that satisfies it, rounded down to whole grams.  Shrinking only the
//     toe's own inertia cannot help when, as for Atlas v3, the parallel-axis
//     terms of a 25 % toe alone exceed the foot's pitch inertia.
MassSplit split_mass(const RigidInertia& foot, const AlignedBox& sole, double split_x,
                     double min_heel_spread = kMinHeelSpread);

}  // namespace hallux::toes
