// Stands in where dart is not installed: the benchmark runs without it.
#include "peers/peer.hpp"

namespace eom::bench {
std::unique_ptr<Peer> make_dart_peer(const Model&, const State&) { return nullptr; }
}  // namespace eom::bench
