// What the installed glyphscan's bench has in place of the peers and the allocation counter: none of them.
// They live in glyphscan-bench (bench/), which the build makes beside glyphscan and cmake --install never
// installs, so that glyphscan links no other rasterizer and keeps the runtime's own operator new.
#include "alloc_count.hpp"
#include "peers.hpp"

namespace glyphscan::cli {

std::vector<std::unique_ptr<Peer>> make_peers() { return {}; }
std::vector<MissingPeer> missing_peers() {
  return {{"every peer", "they are built into glyphscan-bench, beside glyphscan in the build tree, which is never installed"}};
}
bool allocations_counted() { return false; }
unsigned long long allocation_count() { return 0; }

}  // namespace glyphscan::cli
