#include "peers/peer.hpp"

namespace eom::bench {
namespace {

class EomPeer : public Peer {
 public:
  // fixed-joint links merged first, as a controller would load the robot
  EomPeer(const Model& model, const State& state) : model_(lump_fixed_links(model)), data_(model_), s_(state) {}
  std::string name() const override { return "eom"; }
  bool has(Quantity) const override { return true; }
  void run(Quantity k) override {
    switch (k) {
      case Quantity::kMassMatrix: compute_mass_matrix(model_, data_, s_.q); break;
      case Quantity::kGravity: compute_gravity(model_, data_, s_.q); break;
      case Quantity::kCoriolisVector: compute_coriolis_vector(model_, data_, s_.q, s_.v); break;
      case Quantity::kCoriolisMatrix: compute_coriolis_matrix(model_, data_, s_.q, s_.v); break;
      case Quantity::kInverseDynamics: compute_inverse_dynamics(model_, data_, s_.q, s_.v, s_.a); break;
      case Quantity::kForwardDynamics: compute_forward_dynamics_tau(model_, data_, s_.q, s_.v, s_.tau); break;
    }
  }
  Eigen::MatrixXd result(Quantity k) const override {
    switch (k) {
      case Quantity::kMassMatrix: return data_.D;
      case Quantity::kGravity: return data_.G;
      case Quantity::kCoriolisVector: return data_.Cqd;
      case Quantity::kCoriolisMatrix: return data_.C;
      case Quantity::kInverseDynamics: return data_.tau;
      case Quantity::kForwardDynamics: return data_.qdd;
    }
    return {};
  }

 private:
  Model model_;
  Data data_;
  State s_;
};

}  // namespace

std::unique_ptr<Peer> make_eom_peer(const Model& model, const State& state) {
  return std::make_unique<EomPeer>(model, state);
}

}  // namespace eom::bench
