// The plant's linearly implicit treatment of its stiff velocity-dependent
// forces: the toe joints' rate forces and the feet's contact damping
// and, by default, the contact and toe springs (Plant::implicit_damping_correction,
// called by Plant::substep).

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "hallux/plant/plant.hpp"

namespace hallux::plant {
namespace {

// The springs' force is taken at the step's midpoint, q0 + (h/2) N u1: the
// least numerical damping at which the linearised step stays stable for any
// stiffness.  Backward Euler's share 1 cut the walk's heel-strike force peaks
// by a fifth at 1 ms and damped the toe's swing; share 0 (the springs
// explicit, only the step's inertia raised) let the toe link ring: 4 BW peaks.
constexpr double kSpringShare = 0.5;

// Simbody's regularised dry friction (CompliantContactSubsystem, Hertz
// contact): mu(s) = mu_s step5(s/vt) up to the transition velocity vt, a
// smooth fall to mu_d by 3 vt, mu_d beyond, plus viscous uv*s; step5(x) =
// 10x^3 - 15x^4 + 6x^5.  Returns mu and dmu/ds (s in m/s).
void stribeck(const ContactOptions& c, double s, double* mu, double* slope) {
  const double vt = c.transition_velocity, x = s / vt;
  auto step5 = [](double t) { return t * t * t * (10.0 + t * (-15.0 + 6.0 * t)); };
  auto step5_slope = [](double t) { return 30.0 * t * t * (1.0 - t) * (1.0 - t); };
  if (x >= 3.0) {
    *mu = c.dynamic_friction;
    *slope = 0.0;
  } else if (x >= 1.0) {
    const double t = (x - 1.0) / 2.0, drop = c.static_friction - c.dynamic_friction;
    *mu = c.static_friction - drop * step5(t);
    *slope = -drop * step5_slope(t) / (2.0 * vt);
  } else {
    *mu = c.static_friction * step5(x);
    *slope = c.static_friction * step5_slope(x) / vt;
  }
  *mu += c.viscous_friction * s;
  *slope += c.viscous_friction;
}

}  // namespace

// Linearly implicit Euler in a few directions of the velocity space.
//
// Why: some forces grow steeply with velocity in directions where the moving
// inertia is small, and explicit Euler on a damper c is stable only for
// c h / m_eff < 2.
//  - The toe link is light (I about its axis ~5.6e-4 kg m^2); the toe damper
//    and its contact's damping (Hunt-Crossley ~1.5 c f_H per sphere a few cm
//    from the axis, the stiction damper, or Simbody's Stribeck slope
//    N dmu/ds, up to 1.875 mu_s N / vt) pass that limit at toe-off loads: the
//    toe link chattered at the step frequency and the feet walked away.
//  - A foot's contact damping: Hunt-Crossley 1.5 c f_H per loaded sphere
//    (several kN s/m at touchdown loads) and the stiction damper (1000 N s/m
//    per stuck sphere, ~40 N m s/rad on a foot's yaw against ~0.01 kg m^2).
//    At a 0.5 ms step, explicitly, a toe-model foot's sole force grew
//    threefold a tick after a touchdown (3 kN to 1.6 MN in 4 ms), and standing
//    feet chattered in roll and yaw with a period of two steps (seen by the
//    1 kHz controller, aliased, as a steady 1.2 rad/s roll: its foot task
//    then asked for 23 rad/s^2 the ankles never made).
//
// What: write the generalised forces as f(u) and keep, of df/du, a low-rank
// part -C = -P Q^T (P, Q n x r):
//  - per toe joint i one column, Q = e_i (its rate) and
//      P = b e_i + J^T (D J e_i),
//    the toe damper b (plus the limit stop's Hunt-Crossley slope while it is
//    engaged) and the change of the toe link's contact forces per unit toe
//    rate (J the contact points' Jacobian, D the contact law's derivative:
//    SphereGroundContact::add_toe_rate_damping, or Stribeck's 2x2 tangential
//    slope at the current slip, negative slope clipped to 0);
//  - with PlantOptions::implicit_contact, per foot body (each body carrying
//    contact spheres but no toe joint's link) the damping of its touching
//    spheres as a 6x6 spatial matrix D about the body origin
//    (SphereGroundContact::add_contact_damping); with D = sum l_k v_k v_k^T,
//    one column per non-zero eigenvalue: Q = J^T v_k
//    (v_k a spatial force on the body), P = l_k Q.
//  - with PlantOptions::implicit_stiffness (the default), the springs too, so
//    that one 1 ms step a tick holds (explicitly the contact springs need
//    h omega < 2: the stiction springs of a foot's yaw or of the toe link
//    reach omega ~ 1400-1800 rad/s, the toe stop ~ 2000): every contact
//    link, toe links included, gets C = D + h K / 2 with K its contact
//    stiffness (SphereGroundContact::add_contact_damping), and each toe
//    column adds h k / 2 of its spring and engaged stop; the toe links'
//    contact is then in their own 6x6 columns, not in the toe columns.
// The step solves (M + h C) du = h f(q0, u0) instead of M du = h f (with
// the springs, h (f(q0, u0) - h K u0 / 2) on the right: the springs' force at
// the step's midpoint q0 + h N u1 / 2, linearised).  With W = M^-1 P and the
// explicit increment du_ex = h M^-1 f, Woodbury gives
//   du = du_ex - h W (I_r + h Q^T W)^-1 Q^T du_ex,
// r M^-1 products and an r x r solve (r <= 2 + 6 per contact link).  M, its
// Cholesky factor and the contact links' J come from TreeInertia, which
// solves all r columns at once (Simbody's operators take one column a call:
// 3 us each, 26 columns a tick in double support).  The
// correction vanishes in steady state (standing loads, spring laws and
// weight unchanged) and is O(h^2) per step otherwise: the method stays
// first-order consistent.  With PlantOptions::implicit_stiffness off the
// springs stay explicit: semi-explicit Euler keeps its energy behaviour
// there, and at a third of a tick the walk needed only the damping implicit.
//
// W and the factorised r x r matrix are built at a tick's first substep and
// reused for the tick's later ones (`refresh` false): a frozen approximate
// Jacobian, as in W-methods, changes only how much the stiff modes are
// damped, not consistency, since du_ex is always the fresh one; a toe joint's
// slope changing (a stop engaging) forces a rebuild.
void Plant::implicit_damping_correction(double h, SimTK::Vector& du, bool refresh) {
  if (toes_.empty() && contact_bodies_.empty()) return;  // --explicit-toe without --implicit-contact
  const int nt = static_cast<int>(toes_.size());
  // A limit stop engaging or leaving changes the joint slope within the tick:
  // rebuild then rather than damp a stop hit with a stale W.
  double slope[2] = {0.0, 0.0}, stiffness[2] = {0.0, 0.0};
  for (int i = 0; i < nt; ++i) {
    slope[i] = robot_.joint_rate_slope(state_, toes_[i].joint);
    if (implicit_stiffness_) {
      stiffness[i] = robot_.joint_angle_slope(state_, toes_[i].joint);
      slope[i] += kSpringShare * h * stiffness[i];
    }
    if (slope[i] != toes_[i].slope) refresh = true;
  }
  if (refresh) {
    implicit_.count = 0;
    const int n = state_.getNU();
    if (implicit_.q.rows() != n) {
      implicit_.p.resize(n, 0);
      implicit_.q.resize(n, 0);
      implicit_.w.resize(n, 0);
    }
    tree_->update(state_);
    for (int i = 0; i < nt; ++i) {
      add_toe_column(toes_[i], slope[i]);
      toes_[i].stiffness = stiffness[i];
    }
    for (ContactBody& body : contact_bodies_) add_contact_body_columns(body, h);
    const int r = implicit_.count;
    if (implicit_.w.cols() < r) implicit_.w.resize(n, r);
    implicit_.w.leftCols(r) = implicit_.p.leftCols(r);
    tree_->solve_in_place(implicit_.w.leftCols(r));  // W = M^-1 P, all columns at once
    implicit_.a.setIdentity(r, r);
    implicit_.a.noalias() += h * implicit_.q.leftCols(r).transpose() * implicit_.w.leftCols(r);
    if (r > 0) implicit_.lu.compute(implicit_.a);
  }
  if (implicit_stiffness_) add_stiffness_prediction(h, du);
  const int r = implicit_.count;
  if (r == 0) return;
  // Simbody's element access is per-element virtual; the products run in Eigen on du's storage.
  Eigen::Map<Eigen::VectorXd> d(du.updContiguousScalarData(), du.size());
  implicit_.b.noalias() = implicit_.q.leftCols(r).transpose() * d;
  implicit_.y = implicit_.lu.solve(implicit_.b);
  d.noalias() -= h * (implicit_.w.leftCols(r) * implicit_.y);
}

// The springs' force change to the step's midpoint at the starting rates,
// -(h/2) K u0, added to the explicit increment: du_ex = h M^-1 (f0 - (h/2) K u0).
void Plant::add_stiffness_prediction(double h, SimTK::Vector& du) {
  const SimTK::SimbodyMatterSubsystem& matter = robot_.matter();
  const SimTK::State& s = state_;
  bool any = false;
  body_force_.resize(matter.getNumBodies());
  body_force_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  for (const ContactBody& body : contact_bodies_) {
    if (!body.stiff) continue;
    const SimTK::SpatialVec& V = matter.getMobilizedBody(body.body).getBodyVelocity(s);
    Eigen::Matrix<double, 6, 1> v;
    v << V[0][0], V[0][1], V[0][2], V[1][0], V[1][1], V[1][2];
    const Eigen::Matrix<double, 6, 1> f = -kSpringShare * h * (body.stiffness * v);
    body_force_[body.body] = SimTK::SpatialVec(SimTK::Vec3(f[0], f[1], f[2]), SimTK::Vec3(f[3], f[4], f[5]));
    any = true;
  }
  if (any) {
    matter.multiplyBySystemJacobianTranspose(s, body_force_, p_col_);
  } else {
    p_col_.resize(s.getNU());
    p_col_ = 0.0;
  }
  for (const ToeJoint& toe : toes_) {
    if (toe.stiffness == 0.0) continue;
    p_col_[toe.u] -= kSpringShare * h * toe.stiffness * s.getU()[toe.u];
    any = true;
  }
  if (!any) return;
  matter.multiplyByMInv(s, p_col_, w_col_);
  du += h * w_col_;
}

// The index of the next column of P and Q, which the caller fills; the
// storage grows to the largest r seen, then is reused.
int Plant::next_implicit_column() {
  const int c = implicit_.count++;
  if (implicit_.q.cols() < implicit_.count) {
    implicit_.p.conservativeResize(Eigen::NoChange, implicit_.count);
    implicit_.q.conservativeResize(Eigen::NoChange, implicit_.count);
  }
  return c;
}

void Plant::add_toe_column(ToeJoint& toe, double slope) {
  const SimTK::SimbodyMatterSubsystem& matter = robot_.matter();
  const SimTK::State& s = state_;
  const int nb = matter.getNumBodies(), n = s.getNU();
  const ContactOptions& c = options().contact;
  const int nf = robot_.sphere_contact() ? 0 : robot_.contact().getNumContactForces(s);
  toe.slope = slope;
  const SimTK::MobilizedBody& mb = matter.getMobilizedBody(toe.body);
  const SimTK::Transform& X = mb.getBodyTransform(s);
  const SimTK::SpatialVec& V = mb.getBodyVelocity(s);
  const SimTK::Vec3 axis = X.R() * toe.axis_B;
  body_force_.resize(nb);
  body_force_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  bool touching = false;
  // With implicit stiffness the toe link is a contact body of its own (add_contact_body_columns).
  const SphereGroundContact* sphere_contact = implicit_stiffness_ ? nullptr : robot_.sphere_contact();
  if (sphere_contact) touching = sphere_contact->add_toe_rate_damping(s, toe.side, axis, X.p(), body_force_[toe.body]);
  // Stribeck friction: Simbody's contact forces (nf is 0 under stiction).
  const SimTK::ContactSnapshot* contacts = nf > 0 ? &robot_.tracker().getActiveContacts(s) : nullptr;
  for (int k = 0; k < nf; ++k) {
    const SimTK::ContactForce& cf = robot_.contact().getContactForce(s, k);
    const SimTK::Contact& contact = contacts->getContactById(cf.getContactId());
    double sign = 1.0;  // the force in ContactForce acts on surface 2
    SurfaceOwner owner = robot_.surface_owner(contact.getSurface2());
    if (owner.foot < 0) {
      owner = robot_.surface_owner(contact.getSurface1());
      sign = -1.0;
    }
    if (owner.foot != toe.side || !owner.on_toe) continue;
    const double normal = sign * cf.getForceOnSurface2()[1][2];  // ground normal is world z
    if (!(normal > 0.0)) continue;
    const SimTK::Vec3 r = cf.getContactPoint() - X.p();
    const SimTK::Vec3 v = V[1] + V[0] % r;  // slip: the ground is still
    const SimTK::Vec3 je = axis % r;        // contact velocity per unit toe rate
    const double vx = v[0], vy = v[1], slip = std::sqrt(vx * vx + vy * vy);
    if (slip < 1e-9) continue;  // the friction law is flat (zero slope) at rest
    double mu = 0.0, dmu = 0.0;
    stribeck(c, slip, &mu, &dmu);
    const double along = normal * std::max(0.0, dmu), across = normal * mu / slip;
    const double tx = vx / slip, ty = vy / slip, jt = tx * je[0] + ty * je[1];
    // D je = along (t t^T) je + across (I - t t^T) je, tangential only
    const SimTK::Vec3 f(along * jt * tx + across * (je[0] - jt * tx), along * jt * ty + across * (je[1] - jt * ty),
                        0.0);
    body_force_[toe.body] += SimTK::SpatialVec(r % f, f);
    touching = true;
  }
  const int col = next_implicit_column(), u = toe.u;
  implicit_.q.col(col).setZero();
  implicit_.q(u, col) = 1.0;
  if (touching) {
    matter.multiplyBySystemJacobianTranspose(s, body_force_, p_col_);
    implicit_.p.col(col) = Eigen::Map<const Eigen::VectorXd>(p_col_.getContiguousScalarData(), n);
  } else {
    implicit_.p.col(col).setZero();
  }
  implicit_.p(u, col) += slope;
}

void Plant::add_contact_body_columns(ContactBody& body, double h) {
  const SphereGroundContact* contact = robot_.sphere_contact();
  const SimTK::SimbodyMatterSubsystem& matter = robot_.matter();
  const SimTK::State& s = state_;
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  body.stiffness.setZero();
  body.stiff = false;
  const SimTK::Vec3 origin = matter.getMobilizedBody(body.body).getBodyOriginLocation(s);
  if (!contact->add_contact_damping(s, body.body, origin, D, implicit_stiffness_ ? &body.stiffness : nullptr)) return;
  if (implicit_stiffness_) {
    body.stiff = true;
    D += kSpringShare * h * body.stiffness;  // the step's C = D + h K / 2
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(D);
  const double largest = eig.eigenvalues().maxCoeff();
  for (int k = 0; k < 6; ++k) {
    const double l = eig.eigenvalues()[k];
    if (!(l > 1e-9 * largest)) continue;  // fewer than three touching spheres: rank below 6
    const int c = next_implicit_column();
    tree_->jacobian_transpose(body.body, eig.eigenvectors().col(k), implicit_.q.col(c));
    implicit_.p.col(c) = l * implicit_.q.col(c);
  }
}

}  // namespace hallux::plant
