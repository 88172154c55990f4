// The headers `eom codegen` wrote for this build (bench/CMakeLists.txt), as
// a peer: the same quantities, straight-line (forward dynamics by D's factor
// along the tree). The Coriolis matrix is not generated.
#include "peers/peer.hpp"

#include <map>

#include "generated_headers.hpp"  // written by CMake: includes every generated header

namespace eom::bench {
namespace {

struct Generated {
  void (*D)(const double*, double*);
  void (*Cqd)(const double*, const double*, double*);
  void (*G)(const double*, double*);
  void (*tau)(const double*, const double*, const double*, double*);
  void (*qdd)(const double*, const double*, const double*, double*);
};

class CodegenPeer : public Peer {
 public:
  CodegenPeer(Generated g, const Model& model, const State& s)
      : g_(g), s_(s), D_(model.nv, model.nv), out_(model.nv) {}
  std::string name() const override { return "codegen"; }
  bool has(Quantity k) const override { return k != Quantity::kCoriolisMatrix; }
  void run(Quantity k) override {
    switch (k) {
      case Quantity::kMassMatrix: g_.D(s_.q.data(), D_.data()); break;
      case Quantity::kGravity: g_.G(s_.q.data(), out_.data()); break;
      case Quantity::kCoriolisVector: g_.Cqd(s_.q.data(), s_.v.data(), out_.data()); break;
      case Quantity::kInverseDynamics: g_.tau(s_.q.data(), s_.v.data(), s_.a.data(), out_.data()); break;
      case Quantity::kForwardDynamics: g_.qdd(s_.q.data(), s_.v.data(), s_.tau.data(), out_.data()); break;
      default: break;
    }
  }
  Eigen::MatrixXd result(Quantity k) const override {
    if (k == Quantity::kMassMatrix) return D_;
    return out_;
  }

 private:
  Generated g_;
  State s_;
  Eigen::MatrixXd D_;
  Eigen::VectorXd out_;
};

#define EOM_GENERATED(ns)                                                                                      \
  Generated {                                                                                                  \
    static_cast<void (*)(const double*, double*)>(&ns::mass_matrix),                                           \
        static_cast<void (*)(const double*, const double*, double*)>(&ns::coriolis_vector),                    \
        static_cast<void (*)(const double*, double*)>(&ns::gravity),                                           \
        static_cast<void (*)(const double*, const double*, const double*, double*)>(&ns::inverse_dynamics), \
        static_cast<void (*)(const double*, const double*, const double*, double*)>(&ns::forward_dynamics)  \
  }

}  // namespace

std::unique_ptr<Peer> make_codegen_peer(const std::string& case_name, const Model& model, const State& state) {
  static const std::map<std::string, Generated> generated = {EOM_GENERATED_LIST};
  const auto it = generated.find(case_name);
  if (it == generated.end()) return nullptr;
  return std::make_unique<CodegenPeer>(it->second, model, state);
}

}  // namespace eom::bench
