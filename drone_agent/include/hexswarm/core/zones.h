// Short-range zones: the map is tiled into square zones of side
// ceil(radius) + 1 (in cell-centre units), so that every drone within the
// radius of a sender -- before or after that drone's one-cell move -- is in
// the sender's zone or one of the 8 around it. A drone publishes its
// map deltas in its own zone and listens to its zone and the 8 around it.
#ifndef HEXSWARM_CORE_ZONES_H_
#define HEXSWARM_CORE_ZONES_H_

#include "hexswarm/core/grid.h"
#include "hexswarm/core/transport.h"

namespace hexswarm {

class ZoneMap {
 public:
  ZoneMap(const Grid& grid, double radius);

  std::int32_t ZoneOf(CellIndex c) const;
  // The zone of `c` and the 8 around it.
  Neighbourhood NeighbourhoodOf(CellIndex c) const;
  // The same, with the zones ahead: those of the cells within `moves` moves
  // of `c` (obstacles ignored) and the zones around them, less the current
  // ones; each list sorted.
  Neighbourhood NeighbourhoodAhead(CellIndex c, int moves) const;
  int zones_x() const { return zones_x_; }
  int zones_y() const { return zones_y_; }
  double zone_size() const { return size_; }

 private:
  void AddAround(std::int32_t zone, std::vector<std::int32_t>* out) const;

  const Grid* grid_;
  double size_;
  int zones_x_;
  int zones_y_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_ZONES_H_
