// Composite-rigid-body mass matrix and body Jacobians (tree_inertia.hpp).
//
// Spatial vectors are (angular; linear), ground axes, taken at the ground
// origin O: a velocity is (w, velocity of the body point at O), a force
// (moment about O, force).  A body of mass m, mass centre c and central
// inertia I_c has there the spatial inertia
//   [ I_c - m [c]x [c]x   m [c]x ]
//   [ -m [c]x             m 1    ]
// and M(i, j) = S_j' C_b S_i for mobility i on body b and mobility j on b or
// one of its ancestors, C_b the inertia of b's subtree and S the mobilities'
// spatial axes.
#include "hallux/plant/tree_inertia.hpp"

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

#include "eigen_simbody.hpp"

namespace hallux::plant {
namespace {

Eigen::Matrix3d cross_matrix(const SimTK::Vec3& v) {
  Eigen::Matrix3d x;
  x << 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0;
  return x;
}

bool is_identity(const SimTK::Transform& X) {
  const SimTK::Mat33& R = X.R().asMat33();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (R(r, c) != (r == c ? 1.0 : 0.0)) return false;
  return X.p().norm() == 0.0;
}

}  // namespace

TreeInertia::TreeInertia(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state) : matter_(matter) {
  const int nb = matter.getNumBodies();
  bodies_.resize(nb);
  for (int b = 1; b < nb; ++b) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(b));
    Body& body = bodies_[b];
    const int parent = mb.getParentMobilizedBody().getMobilizedBodyIndex();
    body.parent = parent == 0 ? -1 : parent;
    body.first_u = mb.getFirstUIndex(state);
    body.nu = mb.getNumU(state);
    const SimTK::MassProperties& mp = mb.getBodyMassProperties(state);
    body.mass = mp.getMass();
    body.com_B = mp.getMassCenter();
    body.inertia_c = mp.calcCentralInertia().toMat33();
    const SimTK::Transform& X_BM = mb.getOutboardFrame(state);
    if (SimTK::MobilizedBody::Pin::isInstanceOf(mb)) {
      body.axis_B = X_BM.R().z().asVec3();
      body.point_B = X_BM.p();
    } else if (SimTK::MobilizedBody::Free::isInstanceOf(mb)) {
      const SimTK::Transform& X_PF = mb.getInboardFrame(state);
      if (body.parent != -1 || !is_identity(X_PF) || !is_identity(X_BM))
        throw std::invalid_argument("TreeInertia: body " + std::to_string(b) +
                                    "'s free mobilizer is not on ground with identity frames");
    } else {
      throw std::invalid_argument("TreeInertia: body " + std::to_string(b) +
                                  " has a mobilizer other than Pin or Free; only those are supported");
    }
    n_ += body.nu;
  }
  if (n_ != state.getNU()) throw std::invalid_argument("TreeInertia: mobilities do not add up to the state's");
  axes_.setZero(6, n_);
  composite_.resize(nb);
  origin_.resize(nb);
  m_.setZero(n_, n_);
}

void TreeInertia::update(const SimTK::State& state) {
  const int nb = static_cast<int>(bodies_.size());
  for (int b = 1; b < nb; ++b) {
    const Body& body = bodies_[b];
    const SimTK::Transform& X_GB = matter_.getMobilizedBody(SimTK::MobilizedBodyIndex(b)).getBodyTransform(state);
    const SimTK::Rotation& R = X_GB.R();
    origin_[b] = X_GB.p();
    // The body's own spatial inertia about O.
    const SimTK::Vec3 c = X_GB * body.com_B;
    const SimTK::Mat33 Ic = R * body.inertia_c * ~R;
    Eigen::Matrix3d ic;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) ic(r, k) = Ic(r, k);
    const Eigen::Matrix3d cx = cross_matrix(c);
    Eigen::Matrix<double, 6, 6>& C = composite_[b];
    C.topLeftCorner<3, 3>() = ic - body.mass * cx * cx;
    C.topRightCorner<3, 3>() = body.mass * cx;
    C.bottomLeftCorner<3, 3>() = -body.mass * cx;
    C.bottomRightCorner<3, 3>() = body.mass * Eigen::Matrix3d::Identity();
    // The mobilities' axes about O.
    if (body.nu == 1) {
      const SimTK::Vec3 a = R * body.axis_B, p = X_GB * body.point_B;
      axes_.col(body.first_u) << to_eigen(a), to_eigen(p % a);
    } else {  // free: angular velocity, then the body origin's velocity, ground axes
      for (int k = 0; k < 3; ++k) {
        SimTK::Vec3 e(0.0);
        e[k] = 1.0;
        axes_.col(body.first_u + k) << to_eigen(e), to_eigen(origin_[b] % e);
        axes_.col(body.first_u + 3 + k) << Eigen::Vector3d::Zero(), to_eigen(e);
      }
    }
  }
  // Subtree inertias: children have larger indices than their parents.
  for (int b = nb - 1; b >= 1; --b)
    if (bodies_[b].parent > 0) composite_[bodies_[b].parent] += composite_[b];
  for (int b = 1; b < nb; ++b) {
    const Body& body = bodies_[b];
    for (int i = body.first_u; i < body.first_u + body.nu; ++i) {
      const Vector6 f = composite_[b] * axes_.col(i);
      for (int j = body.first_u; j <= i; ++j) m_(i, j) = m_(j, i) = axes_.col(j).dot(f);
      for (int a = body.parent; a > 0; a = bodies_[a].parent) {
        for (int j = bodies_[a].first_u; j < bodies_[a].first_u + bodies_[a].nu; ++j)
          m_(i, j) = m_(j, i) = axes_.col(j).dot(f);
      }
    }
  }
  llt_.compute(m_);
}

void TreeInertia::jacobian_transpose(SimTK::MobilizedBodyIndex body, const Vector6& f,
                                     Eigen::Ref<Eigen::VectorXd> out) const {
  out.setZero();
  const SimTK::Vec3& p = origin_[body];
  Vector6 at_origin;
  at_origin.head<3>() = f.head<3>() + to_eigen(p).cross(f.tail<3>());
  at_origin.tail<3>() = f.tail<3>();
  for (int a = body; a > 0; a = bodies_[a].parent)
    for (int j = bodies_[a].first_u; j < bodies_[a].first_u + bodies_[a].nu; ++j) out[j] = axes_.col(j).dot(at_origin);
}

}  // namespace hallux::plant
