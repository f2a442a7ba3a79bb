// A run's map as a picture, as the paper's Figs. 5 and 6: obstacles, visited
// and unvisited cells with each cell's visit count, subarea borders, and the
// drones where they are with their recent paths. Drawn natively (cairo) to
// PNG or SVG, from a plain description: square cells are squares, hex cells
// real flat-topped hexagons. Knows nothing of the simulator; the caller fills
// MapPicture (ground_world's sim layer does, from a run or a recording).
#ifndef HEXSWARM_RENDER_MAP_PICTURE_H_
#define HEXSWARM_RENDER_MAP_PICTURE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace hexswarm::render {

enum class CellShape { kSquare, kHex };

struct Point {
  double x = 0;
  double y = 0;
};

struct DroneMark {
  int id = 0;
  Point at;                 // the centre of its cell
  std::vector<Point> path;  // its recent positions, oldest first (may be empty)
  bool link_up = true;
};

struct MapPicture {
  CellShape shape = CellShape::kHex;
  int width = 0;
  int height = 0;
  // Per cell (width * height, row-major), in cell units: adjacent centres
  // are 1 apart; y grows downwards (row 0, North, at the top).
  std::vector<Point> centres;
  std::vector<int> subarea_of;
  std::vector<std::uint32_t> visits;
  std::vector<std::uint8_t> obstacle;
  std::vector<DroneMark> drones;
  std::string title;     // first line above the map
  std::string subtitle;  // second line
  // Visit counts written in the cells when there are at most this many.
  int max_labelled_cells = 3600;
};

// The picture's size in pixels, as RenderMap draws it.
struct PictureSize {
  int width_px = 0;
  int height_px = 0;
};
PictureSize SizeOf(const MapPicture& picture);

// Draws the picture to `path`, a .png or .svg file, and returns its size.
// Throws ConfigError for another extension or vectors that do not hold
// width x height cells, Error when the file cannot be written.
PictureSize RenderMap(const MapPicture& picture, const std::string& path);

// The segments between neighbouring cells of different subareas.
struct Segment {
  Point a;
  Point b;
};
std::vector<Segment> SubareaBorders(const MapPicture& picture);

}  // namespace hexswarm::render

#endif  // HEXSWARM_RENDER_MAP_PICTURE_H_
