// Orocos KDL 1.5, for serial chains only (its dynamics solvers take a Chain),
// built from eom's model the way kdl_parser builds one from a URDF: each
// segment's joint sits at the joint origin with its axis in the parent frame,
// and the segment's tip is the child link frame.
#include "peers/peer.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

namespace eom::bench {
namespace {

KDL::Vector vec(const Vec3<double>& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
KDL::Frame frame(const Transform<double>& X) {
  const Mat3<double>& R = X.R;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)), vec(X.p));
}

class KdlPeer : public Peer {
 public:
  KdlPeer(const Model& model, const KDL::Chain& chain, std::vector<int> index, const State& s)
      : nv_(model.nv), chain_(chain), index_(std::move(index)),
        dynamics_(chain_, vec(model.gravity)), id_(chain_, vec(model.gravity)), fd_(chain_, vec(model.gravity)),
        q_(nv_), v_(nv_), a_(nv_), tau_(nv_), out_(nv_), zero_(nv_), H_(nv_),
        wrenches_(chain_.getNrOfSegments(), KDL::Wrench::Zero()) {
    for (int k = 0; k < nv_; ++k) {
      q_(index_[k]) = s.q[k];
      v_(index_[k]) = s.v[k];
      a_(index_[k]) = s.a[k];
      tau_(index_[k]) = s.tau[k];
    }
  }
  std::string name() const override { return "KDL"; }
  bool has(Quantity k) const override { return k != Quantity::kCoriolisMatrix; }
  void run(Quantity k) override {
    switch (k) {
      case Quantity::kMassMatrix: dynamics_.JntToMass(q_, H_); break;
      case Quantity::kGravity: dynamics_.JntToGravity(q_, out_); break;
      case Quantity::kCoriolisVector: dynamics_.JntToCoriolis(q_, v_, out_); break;
      case Quantity::kInverseDynamics: id_.CartToJnt(q_, v_, a_, wrenches_, out_); break;
      case Quantity::kForwardDynamics: fd_.CartToJnt(q_, v_, tau_, wrenches_, out_); break;
      case Quantity::kCoriolisMatrix: break;
    }
  }
  Eigen::MatrixXd result(Quantity k) const override {
    if (k == Quantity::kMassMatrix) {
      Eigen::MatrixXd D(nv_, nv_);
      for (int r = 0; r < nv_; ++r) {
        for (int c = 0; c < nv_; ++c) D(r, c) = H_(index_[r], index_[c]);
      }
      return D;
    }
    Eigen::VectorXd x(nv_);
    for (int r = 0; r < nv_; ++r) x[r] = out_(index_[r]);
    return x;
  }

 private:
  int nv_;
  KDL::Chain chain_;
  std::vector<int> index_;  // KDL joint of eom velocity k
  KDL::ChainDynParam dynamics_;
  KDL::ChainIdSolver_RNE id_;
  KDL::ChainFdSolver_RNE fd_;
  KDL::JntArray q_, v_, a_, tau_, out_, zero_;
  KDL::JntSpaceInertiaMatrix H_;
  KDL::Wrenches wrenches_;
};

}  // namespace

std::unique_ptr<Peer> make_kdl_peer(const Model& model, const State& state) {
  // a chain: every link hangs from the one before it, no free joint
  for (int i = 0; i < model.nlink; ++i) {
    if (model.link_parent[i] != i - 1 || model.joint_type[i] == JointType::kFree) return nullptr;
  }
  KDL::Chain chain;
  std::vector<int> index(model.nv, -1);
  int next = 0;
  for (int i = 0; i < model.nlink; ++i) {
    const Transform<double>& X = model.joint_placement[i];
    const KDL::Vector axis = vec(X.R * model.joint_axis[i]);
    KDL::Joint joint("j_" + model.link_name[i], KDL::Joint::None);
    if (model.joint_type[i] == JointType::kRevolute) joint = KDL::Joint("j_" + model.link_name[i], vec(X.p), axis, KDL::Joint::RotAxis);
    if (model.joint_type[i] == JointType::kPrismatic) joint = KDL::Joint("j_" + model.link_name[i], vec(X.p), axis, KDL::Joint::TransAxis);
    if (model.joint_type[i] != JointType::kFixed) index[model.joint_v_index[i]] = next++;
    const Mat3<double>& I = model.link_inertia[i];
    const KDL::RigidBodyInertia inertia(model.link_mass[i], vec(model.link_com[i]),
                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(model.link_name[i], joint, frame(X), inertia));
  }
  return std::make_unique<KdlPeer>(model, chain, index, state);
}

}  // namespace eom::bench
