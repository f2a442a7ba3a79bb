#include "map_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hexswarm/core/errors.h"

namespace hexswarm::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTargetPx = 1100;  // the longer side of the map, roughly
constexpr double kMinScale = 4;
constexpr double kMaxScale = 44;
// How far a cell's outline reaches beyond its centre, in cell units.
constexpr double kReach = 0.6;

}  // namespace

std::vector<Point> CellOutline(CellShape shape, Point c) {
  if (shape == CellShape::kSquare) {
    return {{c.x - 0.5, c.y - 0.5}, {c.x + 0.5, c.y - 0.5}, {c.x + 0.5, c.y + 0.5},
            {c.x - 0.5, c.y + 0.5}};
  }
  std::vector<Point> out;
  for (int k = 0; k < 6; ++k) {
    const double a = kPi / 3.0 * k;  // flat-topped: a corner at 0 degrees
    out.push_back({c.x + kHexRadius * std::cos(a), c.y + kHexRadius * std::sin(a)});
  }
  return out;
}

void CheckShape(const MapPicture& p) {
  const auto cells = static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height);
  if (p.width <= 0 || p.height <= 0) {
    throw ConfigError("render", std::to_string(p.width) + "x" + std::to_string(p.height),
                      "a grid of at least one cell");
  }
  for (const std::size_t n : {p.centres.size(), p.subarea_of.size(), p.visits.size(),
                              p.obstacle.size()}) {
    if (n != cells) {
      throw ConfigError("render", std::to_string(n) + " values",
                        std::to_string(cells) + " per-cell values");
    }
  }
}

Layout LayoutOf(const MapPicture& p) {
  double max_x = p.centres.front().x;
  double max_y = p.centres.front().y;
  Layout l;
  l.min_x = max_x;
  l.min_y = max_y;
  for (const Point& c : p.centres) {
    l.min_x = std::min(l.min_x, c.x);
    l.min_y = std::min(l.min_y, c.y);
    max_x = std::max(max_x, c.x);
    max_y = std::max(max_y, c.y);
  }
  l.min_x -= kReach;
  l.min_y -= kReach;
  const double span_x = max_x + kReach - l.min_x;
  const double span_y = max_y + kReach - l.min_y;
  l.scale = std::clamp(kTargetPx / std::max(span_x, span_y), kMinScale, kMaxScale);
  l.margin_px = 12;
  l.top_px = 52;
  l.bottom_px = 34;
  const double width = std::max(span_x * l.scale + 2 * l.margin_px, 640.0);
  l.margin_px = (width - span_x * l.scale) / 2;  // centred when the legend is wider
  l.size.width_px = static_cast<int>(std::ceil(width));
  l.size.height_px = static_cast<int>(std::ceil(l.top_px + span_y * l.scale + l.bottom_px));
  return l;
}

std::vector<Segment> SubareaBorders(const MapPicture& p) {
  CheckShape(p);
  const double side = p.shape == CellShape::kHex ? kHexRadius : 1.0;
  std::vector<Segment> out;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const int a = y * p.width + x;
      for (int dy = 0; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if ((dy == 0 && dx <= 0) || nx < 0 || nx >= p.width || ny >= p.height) continue;
          const int b = ny * p.width + nx;
          const double ex = p.centres[b].x - p.centres[a].x;
          const double ey = p.centres[b].y - p.centres[a].y;
          const double d = std::hypot(ex, ey);
          if (d > 1.01 || p.subarea_of[a] == p.subarea_of[b]) continue;
          const Point m{(p.centres[a].x + p.centres[b].x) / 2, (p.centres[a].y + p.centres[b].y) / 2};
          const double px = -ey / d * side / 2;
          const double py = ex / d * side / 2;
          out.push_back({{m.x - px, m.y - py}, {m.x + px, m.y + py}});
        }
      }
    }
  }
  return out;
}

PictureSize SizeOf(const MapPicture& picture) {
  CheckShape(picture);
  return LayoutOf(picture).size;
}

}  // namespace hexswarm::render
