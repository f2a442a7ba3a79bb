// The geometry of a map picture, in cell units: cell outlines, the picture's
// bounds, and the scale from cell units to pixels.
#ifndef HEXSWARM_RENDER_MAP_GEOMETRY_H_
#define HEXSWARM_RENDER_MAP_GEOMETRY_H_

#include <array>
#include <vector>

#include "hexswarm/render/map_picture.h"

namespace hexswarm::render {

// Circumradius of a hex cell whose neighbours' centres are 1 apart.
inline constexpr double kHexRadius = 0.57735026918962576;  // 1 / sqrt(3)

// The corners of a cell around its centre: 4 for a square, 6 for a hexagon.
std::vector<Point> CellOutline(CellShape shape, Point centre);

struct Layout {
  double min_x = 0;
  double min_y = 0;
  double scale = 1;      // pixels per cell unit
  double top_px = 0;     // space above the map (title)
  double bottom_px = 0;  // space below the map (legend)
  double margin_px = 0;
  PictureSize size;

  Point ToPixels(Point p) const {
    return {margin_px + (p.x - min_x) * scale, top_px + (p.y - min_y) * scale};
  }
};
Layout LayoutOf(const MapPicture& picture);

// Throws ConfigError when the per-cell vectors do not hold width x height.
void CheckShape(const MapPicture& picture);

}  // namespace hexswarm::render

#endif  // HEXSWARM_RENDER_MAP_GEOMETRY_H_
