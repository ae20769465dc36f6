#include "joint_forces.hpp"

#include <algorithm>
#include <stdexcept>

namespace hallux::plant {

void JointForces::bind(const SimTK::State& s) {
  matter_ = joints_.empty() ? nullptr : &joints_.front().body.getMatterSubsystem();
  q_index_.clear();
  u_index_.clear();
  for (const JointElement& j : joints_) {
    if (j.body.getNumQ(s) != 1 || j.body.getNumU(s) != 1)
      throw std::logic_error("JointForces: joint element on a mobilizer that is not one-q one-u");
    q_index_.push_back(j.body.getFirstQIndex(s));
    u_index_.push_back(j.body.getFirstUIndex(s));
  }
}

void JointForces::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                            SimTK::Vector& mobility_forces) const {
  if (q_index_.size() != joints_.size()) throw std::logic_error("JointForces: bind() was not called");
  if (joints_.empty()) return;
  const SimTK::Vector& q = matter_->getQ(s);  // the matter subsystem's own q, u numbering
  const SimTK::Vector& u = matter_->getU(s);
  for (size_t i = 0; i < joints_.size(); ++i) {
    const JointElement& j = joints_[i];
    const double qi = q[q_index_[i]], ui = u[u_index_[i]];
    double f = -j.spring_stiffness * qi - j.damping * ui;
    // Simbody's MobilityLinearStop law: linear in the violation x with
    // Hunt-Crossley dissipation, never pulling the joint into the stop.
    if (j.has_stop) {
      if (qi > j.upper) {
        const double x = qi - j.upper;
        f += std::min(0.0, -j.stop_stiffness * x * (1.0 + j.stop_dissipation * ui));
      } else if (qi < j.lower) {
        const double x = qi - j.lower;
        f += std::max(0.0, -j.stop_stiffness * x * (1.0 - j.stop_dissipation * ui));
      }
    }
    mobility_forces[u_index_[i]] += f;
  }
}

int JointForces::find(SimTK::MobilizedBodyIndex body) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].body.getMobilizedBodyIndex() == body) return static_cast<int>(i);
  return -1;
}

double JointForces::rate_slope(const SimTK::State& s, int i) const {
  const JointElement& j = joints_[i];
  double c = j.damping;
  if (j.has_stop) {
    const double qi = matter_->getQ(s)[q_index_[i]], ui = matter_->getU(s)[u_index_[i]];
    // the same branches as calcForce; a clamped (zero) stop force has no slope
    if (qi > j.upper) {
      const double x = qi - j.upper;
      if (-j.stop_stiffness * x * (1.0 + j.stop_dissipation * ui) < 0.0) c += j.stop_stiffness * x * j.stop_dissipation;
    } else if (qi < j.lower) {
      const double x = qi - j.lower;
      if (-j.stop_stiffness * x * (1.0 - j.stop_dissipation * ui) > 0.0) c -= j.stop_stiffness * x * j.stop_dissipation;
    }
  }
  return c;
}

double JointForces::angle_slope(const SimTK::State& s, int i) const {
  const JointElement& j = joints_[i];
  double k = j.spring_stiffness;
  if (j.has_stop) {
    const double qi = matter_->getQ(s)[q_index_[i]], ui = matter_->getU(s)[u_index_[i]];
    if (qi > j.upper) {
      const double factor = 1.0 + j.stop_dissipation * ui;
      if (-j.stop_stiffness * (qi - j.upper) * factor < 0.0) k += j.stop_stiffness * factor;
    } else if (qi < j.lower) {
      const double factor = 1.0 - j.stop_dissipation * ui;
      if (-j.stop_stiffness * (qi - j.lower) * factor > 0.0) k += j.stop_stiffness * factor;
    }
  }
  return k;
}

SimTK::Real JointForces::calcPotentialEnergy(const SimTK::State& s) const {
  if (q_index_.size() != joints_.size()) throw std::logic_error("JointForces: bind() was not called");
  if (joints_.empty()) return 0.0;
  const SimTK::Vector& q = matter_->getQ(s);
  double pe = 0.0;
  for (size_t i = 0; i < joints_.size(); ++i) {
    const JointElement& j = joints_[i];
    const double qi = q[q_index_[i]];
    pe += 0.5 * j.spring_stiffness * qi * qi;
    if (j.has_stop) {
      const double x = qi > j.upper ? qi - j.upper : (qi < j.lower ? qi - j.lower : 0.0);
      pe += 0.5 * j.stop_stiffness * x * x;
    }
  }
  return pe;
}

}  // namespace hallux::plant
