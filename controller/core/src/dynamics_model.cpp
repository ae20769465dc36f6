// DynamicsModel (the tree and its Simbody reference system) and
// RobotDynamics's Simbody reference queries.
#include <stdexcept>
#include <string>

#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/model/simbody_frames.hpp"

namespace hallux::controller {
using model::to_eigen;
using model::to_mass_properties;
using model::to_vec3;

DynamicsModel::DynamicsModel(const model::RobotModel& model, double gravity)
    : model_(model), gravity_(gravity), matter_(system_) {
  using namespace SimTK;
  bodies_.resize(model_.links.size());
  bodies_[0] = MobilizedBody::Free(matter_.Ground(), Transform(),
                                   Body::Rigid(to_mass_properties(model_.links[0].inertial)), Transform());
  // Exactly the plant's mobilizers (model::pin_frames), so q and u agree.
  for (const model::Joint& j : model_.joints) {
    const model::PinFrames frames = model::pin_frames(j);
    bodies_[j.child_link] =
        MobilizedBody::Pin(bodies_[j.parent_link], frames.inboard,
                           Body::Rigid(to_mass_properties(model_.links[j.child_link].inertial)), frames.outboard);
  }
  default_state_ = system_.realizeTopology();
  system_.realizeModel(default_state_);
  nv_ = default_state_.getNU();
  joint_v_.resize(model_.joints.size());
  for (int j = 0; j < model_.num_joints(); ++j)
    joint_v_[j] = bodies_[model_.joints[j].child_link].getFirstUIndex(default_state_);
  chain_.assign(model_.links.size(), {});
  for (size_t l = 1; l < model_.links.size(); ++l) {
    std::vector<int> c;
    for (int link = static_cast<int>(l); model_.links[link].parent_joint >= 0;
         link = model_.joints[model_.links[link].parent_joint].parent_link)
      c.insert(c.begin(), model_.links[link].parent_joint);
    chain_[l] = c;
  }
  // Parent before child: by the length of the chain from the root.
  for (size_t depth = 1; depth < model_.links.size(); ++depth)
    for (size_t l = 1; l < model_.links.size(); ++l)
      if (chain_[l].size() == depth) link_order_.push_back(static_cast<int>(l));
  for (size_t l = 1; l < model_.links.size(); ++l)
    if (chain_[l].empty())
      throw std::invalid_argument("DynamicsModel: link '" + model_.links[l].name +
                                  "' hangs from no joint; every link but the root needs a parent joint");
  mobility_link_.assign(nv_, 0);
  for (int j = 0; j < model_.num_joints(); ++j) mobility_link_[joint_v_[j]] = model_.joints[j].child_link;
  ancestor_.assign(static_cast<size_t>(nv_) * nv_, 0);
  for (int i = 0; i < nv_; ++i) {
    for (int k = 0; k < 6; ++k) ancestor_[static_cast<size_t>(i) * nv_ + k] = 1;
    if (i >= 6)
      for (int j : chain_[mobility_link_[i]]) ancestor_[static_cast<size_t>(i) * nv_ + joint_v_[j]] = 1;
  }
  mass_ = model_.total_mass();
}

const SimTK::State& RobotDynamics::state() const {
  if (!state_current_) {
    const Eigen::Quaterniond qb(base_.linear());
    dm_->body(0).setQToFitTransform(state_,
                                    SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(qb.w(), qb.x(), qb.y(), qb.z())),
                                                     to_vec3(base_.translation())));
    for (int j = 0; j < model().num_joints(); ++j) dm_->body(model().joints[j].child_link).setOneQ(state_, 0, q_[j]);
    SimTK::Vector& u = state_.updU();
    for (int i = 0; i < nv_; ++i) u[i] = v_[i];
    dm_->system().realize(state_, SimTK::Stage::Velocity);
    state_current_ = true;
  }
  return state_;
}

void RobotDynamics::simbody_frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const {
  SimTK::Matrix m;
  dm_->matter().calcFrameJacobian(state(), dm_->body(link).getMobilizedBodyIndex(), to_vec3(point), m);
  J.resize(6, nv_);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < nv_; ++c) J(r, c) = m(r, c);
}

Vector6 RobotDynamics::centroidal_momentum() const {
  const SimTK::SpatialVec h = dm_->matter().calcSystemCentralMomentum(state());
  Vector6 out;
  out << to_eigen(h[0]), to_eigen(h[1]);
  return out;
}

}  // namespace hallux::controller
