// Stands in where mujoco is not installed: the benchmark runs without it.
#include "peers/peer.hpp"

namespace eom::bench {
std::unique_ptr<Peer> make_mujoco_peer(const Model&, const State&) { return nullptr; }
std::unique_ptr<TransitionPeer> make_mujoco_transition_peer(const Model&, const State&) { return nullptr; }
}  // namespace eom::bench
