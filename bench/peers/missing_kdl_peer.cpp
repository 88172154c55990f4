// Stands in where kdl is not installed: the benchmark runs without it.
#include "peers/peer.hpp"

namespace eom::bench {
std::unique_ptr<Peer> make_kdl_peer(const Model&, const State&) { return nullptr; }
}  // namespace eom::bench
