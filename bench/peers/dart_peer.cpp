// DART 6.12, with the skeleton built from eom's model of the robot (the same
// tree, joint for joint: the agreement test proves eom equals DART's own URDF
// loader). DART orders dofs by joint creation (eom's tree order) and its free
// joint's velocity is (angular; linear) in the child frame.
#include "peers/peer.hpp"

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>

namespace eom::bench {
namespace {

using dart::dynamics::BodyNode;

// one body and the joint to its parent; every joint type gets its name and placement here
template <typename Joint>
BodyNode* add_body(dart::dynamics::Skeleton& skeleton, BodyNode* parent, typename Joint::Properties joint,
                   const std::string& name, const Eigen::Isometry3d& X, const BodyNode::Properties& body) {
  joint.mName = name;
  joint.mT_ParentBodyToJoint = X;
  return skeleton.createJointAndBodyNodePair<Joint>(parent, joint, body).second;
}

class DartPeer : public Peer {
 public:
  DartPeer(const Model& model, const State& s) : nv_(model.nv), index_(model.nv) {
    const QuietStderr quiet;
    skeleton_ = dart::dynamics::Skeleton::create(model.name);
    std::vector<BodyNode*> body(model.nlink, nullptr);
    int next_dof = 0;
    for (int i = 0; i < model.nlink; ++i) {
      BodyNode* parent = model.link_parent[i] >= 0 ? body[model.link_parent[i]] : nullptr;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = model.joint_placement[i].R;
      X.translation() = model.joint_placement[i].p;
      BodyNode::Properties body_properties;
      body_properties.mName = model.link_name[i];
      body_properties.mInertia = dart::dynamics::Inertia(model.link_mass[i], model.link_com[i], model.link_inertia[i]);
      const int v0 = model.joint_v_index[i];
      switch (model.joint_type[i]) {
        case JointType::kRevolute: {
          dart::dynamics::RevoluteJoint::Properties p;
          p.mAxis = model.joint_axis[i];
          body[i] = add_body<dart::dynamics::RevoluteJoint>(*skeleton_, parent, p, "j_" + model.link_name[i], X, body_properties);
          index_[v0] = next_dof++;
          break;
        }
        case JointType::kPrismatic: {
          dart::dynamics::PrismaticJoint::Properties p;
          p.mAxis = model.joint_axis[i];
          body[i] = add_body<dart::dynamics::PrismaticJoint>(*skeleton_, parent, p, "j_" + model.link_name[i], X, body_properties);
          index_[v0] = next_dof++;
          break;
        }
        case JointType::kFixed:
          body[i] = add_body<dart::dynamics::WeldJoint>(*skeleton_, parent, {}, "j_" + model.link_name[i], X, body_properties);
          break;
        case JointType::kFree:
          body[i] = add_body<dart::dynamics::FreeJoint>(*skeleton_, parent, {}, "j_" + model.link_name[i], X, body_properties);
          for (int k = 0; k < 3; ++k) {
            index_[v0 + k] = next_dof + 3 + k;
            index_[v0 + 3 + k] = next_dof + k;
          }
          free_.push_back({model.joint_q_index[i], next_dof});
          next_dof += 6;
          break;
      }
    }
    skeleton_->setGravity(model.gravity);
    positions_.resize(nv_);
    for (int i = 0; i < model.nlink; ++i) {
      if (model.joint_type[i] == JointType::kRevolute || model.joint_type[i] == JointType::kPrismatic) {
        positions_[index_[model.joint_v_index[i]]] = s.q[model.joint_q_index[i]];
      }
    }
    for (const auto& [q0, d0] : free_) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::Quaterniond(s.q[q0 + 6], s.q[q0 + 3], s.q[q0 + 4], s.q[q0 + 5]).normalized().toRotationMatrix();
      X.translation() = s.q.segment<3>(q0);
      positions_.segment<6>(d0) = dart::dynamics::FreeJoint::convertToPositions(X);
    }
    velocities_ = to_dart(s.v);
    accelerations_ = to_dart(s.a);
    forces_ = to_dart(s.tau);
  }

  std::string name() const override { return "DART"; }
  bool has(Quantity k) const override { return k != Quantity::kCoriolisMatrix; }

  void run(Quantity k) override {
    // DART keeps its results while the state is unchanged (setPositions with
    // equal values is a no-op), so alternate between q and q + 1e-12 in the
    // first coordinate: every call recomputes
    flip_ = !flip_;
    positions_[0] += flip_ ? 1e-12 : -1e-12;
    skeleton_->setPositions(positions_);
    switch (k) {
      case Quantity::kMassMatrix: out_ = skeleton_->getMassMatrix(); break;
      case Quantity::kGravity: out_ = skeleton_->getGravityForces(); break;
      case Quantity::kCoriolisVector:
        skeleton_->setVelocities(velocities_);
        out_ = skeleton_->getCoriolisForces();
        break;
      case Quantity::kInverseDynamics:
        skeleton_->setVelocities(velocities_);
        skeleton_->setAccelerations(accelerations_);
        skeleton_->computeInverseDynamics();
        out_ = skeleton_->getForces();
        break;
      case Quantity::kForwardDynamics:
        skeleton_->setVelocities(velocities_);
        skeleton_->setForces(forces_);
        skeleton_->computeForwardDynamics();
        out_ = skeleton_->getAccelerations();
        break;
      case Quantity::kCoriolisMatrix: break;
    }
  }

  Eigen::MatrixXd result(Quantity k) const override {
    if (k == Quantity::kMassMatrix) {
      Eigen::MatrixXd D(nv_, nv_);
      for (int r = 0; r < nv_; ++r) {
        for (int c = 0; c < nv_; ++c) D(r, c) = out_(index_[r], index_[c]);
      }
      return D;
    }
    Eigen::VectorXd x(nv_);
    for (int r = 0; r < nv_; ++r) x[r] = out_(index_[r], 0);
    return x;
  }

 private:
  Eigen::VectorXd to_dart(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y(nv_);
    for (int k = 0; k < nv_; ++k) y[index_[k]] = x[k];
    return y;
  }

  int nv_;
  std::vector<int> index_;                 // DART dof of eom velocity k
  std::vector<std::pair<int, int>> free_;  // (eom q index, DART dof) of free joints
  dart::dynamics::SkeletonPtr skeleton_;
  Eigen::VectorXd positions_, velocities_, accelerations_, forces_;
  Eigen::MatrixXd out_;
  bool flip_ = false;
};

}  // namespace

std::unique_ptr<Peer> make_dart_peer(const Model& model, const State& state) {
  return std::make_unique<DartPeer>(model, state);
}

}  // namespace eom::bench
