// One dynamics library under test, holding one robot at one state. The
// benchmark times run(); result() (in eom's velocity order) lets the harness
// check, before timing, that every library computes the same numbers.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <memory>
#include <string>

#include <Eigen/Core>

#include "eom/eom.hpp"

namespace eom::bench {

enum class Quantity { kMassMatrix, kGravity, kCoriolisVector, kCoriolisMatrix, kInverseDynamics, kForwardDynamics };
inline constexpr Quantity kQuantities[] = {Quantity::kMassMatrix,      Quantity::kGravity,
                                           Quantity::kCoriolisVector,  Quantity::kCoriolisMatrix,
                                           Quantity::kInverseDynamics, Quantity::kForwardDynamics};
inline const char* quantity_name(Quantity k) {
  switch (k) {
    case Quantity::kMassMatrix: return "D";
    case Quantity::kGravity: return "G";
    case Quantity::kCoriolisVector: return "Cqd";
    case Quantity::kCoriolisMatrix: return "C";
    case Quantity::kInverseDynamics: return "ID";
    case Quantity::kForwardDynamics: return "FD";
  }
  return "?";
}

/// The state every library evaluates: eom's q (nq), v, a and tau (nv).
struct State {
  Eigen::VectorXd q, v, a, tau;
};

/// Silences stderr for its lifetime (DART warns once per massless link).
class QuietStderr {
 public:
  QuietStderr() : saved_(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 2);
    ::close(null);
  }
  ~QuietStderr() {
    ::dup2(saved_, 2);
    ::close(saved_);
  }

 private:
  int saved_;
};

class Peer {
 public:
  virtual ~Peer() = default;
  virtual std::string name() const = 0;
  virtual bool has(Quantity k) const = 0;
  /// Computes k at the state (the timed call: state in, result out).
  virtual void run(Quantity k) = 0;
  /// The last result of k, in eom's velocity order and conventions.
  virtual Eigen::MatrixXd result(Quantity k) const = 0;
  /// Why the check against eom is looser or skipped for this robot ("" if exact).
  virtual std::string inexact_reason() const { return ""; }
};

std::unique_ptr<Peer> make_eom_peer(const Model& model, const State& state);
// nullptr where the library is not built in or cannot take the model (KDL: trees)
std::unique_ptr<Peer> make_dart_peer(const Model& model, const State& state);
std::unique_ptr<Peer> make_mujoco_peer(const Model& model, const State& state);
std::unique_ptr<Peer> make_kdl_peer(const Model& model, const State& state);
/// MuJoCo's finite-difference derivatives of one time step (mjd_transitionFD,
/// centred: 4 nv steps), the peer of eom's analytic forward-dynamics partials.
class TransitionPeer {
 public:
  virtual ~TransitionPeer() = default;
  virtual void run() = 0;
  /// d qacc / d q and d qacc / d v read off the last A (its velocity rows are
  /// I + h d qacc/d(q, v)), in eom's order; only for fixed bases, whose
  /// coordinates MuJoCo shares (empty matrices otherwise).
  virtual Eigen::MatrixXd dqdd_dq() const = 0;
  virtual Eigen::MatrixXd dqdd_dv() const = 0;
};
std::unique_ptr<TransitionPeer> make_mujoco_transition_peer(const Model& model, const State& state);
// the header `eom codegen` wrote for this case at build time, if any
std::unique_ptr<Peer> make_codegen_peer(const std::string& case_name, const Model& model, const State& state);

}  // namespace eom::bench
