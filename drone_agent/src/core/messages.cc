#include "hexswarm/core/messages.h"

namespace hexswarm {

// Header: sender, sequence, step, sender cell, resync step, cell count.
std::size_t WireSize(const MapDelta& m) { return 24 + 5 * m.cells.size(); }

// Ten 4-byte fields.
std::size_t WireSize(const Intent& /*m*/) { return 40; }

}  // namespace hexswarm
