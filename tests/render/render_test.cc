// Map pictures drawn by hexswarm::render: read back from the PNG, each cell
// has its colour (obstacle black, unvisited white, visited heat) and a drone
// is drawn where it is; SVG is a vector file; other kinds are refused.
#include <cairo.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/render/map_picture.h"

namespace hexswarm::render {
namespace {

namespace fs = std::filesystem;

// A 4 x 3 square grid, two subareas (columns 0-1 and 2-3); cell 5 is an
// obstacle, cell 0 unvisited, the others visited once, cell 11 ten times.
MapPicture Small(CellShape shape = CellShape::kSquare) {
  MapPicture p;
  p.shape = shape;
  p.width = 4;
  p.height = 3;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      p.centres.push_back({static_cast<double>(x), static_cast<double>(y)});
      p.subarea_of.push_back(x < 2 ? 0 : 1);
      p.visits.push_back(1);
      p.obstacle.push_back(0);
    }
  }
  p.obstacle[5] = 1;
  p.visits[5] = 0;
  p.visits[0] = 0;
  p.visits[11] = 10;
  p.drones.push_back({7, {3, 1}, {{3, 0}, {3, 1}}, true});
  p.title = "title";
  p.subtitle = "subtitle";
  return p;
}

struct Pixel {
  int r, g, b;
};

class Png {
 public:
  explicit Png(const std::string& path) : s_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(s_); }
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  Pixel At(double x, double y) const {
    cairo_surface_flush(s_);
    const unsigned char* data = cairo_image_surface_get_data(s_);
    const int stride = cairo_image_surface_get_stride(s_);
    const auto* px = reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(y) * stride) +
                     static_cast<int>(x);
    return {static_cast<int>((*px >> 16) & 0xff), static_cast<int>((*px >> 8) & 0xff),
            static_cast<int>(*px & 0xff)};
  }

 private:
  cairo_surface_t* s_;
};

// Where a cell centre lands in the picture: the layout is linear in the
// cell coordinates, so two reference points fix it. Cells are 1 apart and
// the picture keeps 0.6 of a cell around the outermost centres.
struct Mapping {
  double x0, y0, scale;
  double X(double x) const { return x0 + x * scale; }
  double Y(double y) const { return y0 + y * scale; }
};

Mapping MappingOf(const MapPicture& p, const PictureSize& size) {
  // Top 52 px of title, bottom 34 px of legend; the map is centred across.
  const double span_y = (p.height - 1) + 1.2;
  const double scale = (size.height_px - 52.0 - 34.0) / span_y;
  const double span_x = (p.width - 1) + 1.2;
  const double left = (size.width_px - span_x * scale) / 2;
  return {left + 0.6 * scale, 52.0 + 0.6 * scale, scale};
}

std::string TempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("hexswarm_render_" + name)).string();
}

TEST(RenderTest, EachCellHasItsColourAndTheDroneIsWhereItIs) {
  const MapPicture p = Small();
  const std::string path = TempPath("small.png");
  const PictureSize size = RenderMap(p, path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), size.width_px);
  EXPECT_EQ(png.height(), size.height_px);
  const Mapping m = MappingOf(p, size);
  // Sample a quarter cell off the centre, away from the labels.
  const auto cell = [&](int x, int y) { return png.At(m.X(x) - m.scale / 4, m.Y(y) - m.scale / 4); };
  const Pixel obstacle = cell(1, 1);
  EXPECT_LT(obstacle.r + obstacle.g + obstacle.b, 30);
  const Pixel unvisited = cell(0, 0);
  EXPECT_GT(unvisited.r + unvisited.g + unvisited.b, 740);
  const Pixel once = cell(2, 2);  // light yellow
  EXPECT_GT(once.r, 240);
  EXPECT_GT(once.b + 40, 0);
  EXPECT_LT(once.b, once.r);
  const Pixel most = cell(3, 2);  // the darkest red
  EXPECT_LT(most.g, 60);
  EXPECT_GT(most.r, 100);
  const Pixel drone = png.At(m.X(3), m.Y(1) + m.scale * 0.2);  // below its id label
  EXPECT_GT(drone.b, 200);
  EXPECT_LT(drone.r, 80);
  std::remove(path.c_str());
}

TEST(RenderTest, ADroneWhoseLinkIsDownIsRed) {
  MapPicture p = Small();
  p.drones[0].link_up = false;
  const std::string path = TempPath("down.png");
  const PictureSize size = RenderMap(p, path);
  Png png(path);
  const Mapping m = MappingOf(p, size);
  const Pixel drone = png.At(m.X(3), m.Y(1) + m.scale * 0.2);
  EXPECT_GT(drone.r, 200);
  EXPECT_LT(drone.b, 80);
  std::remove(path.c_str());
}

TEST(RenderTest, SubareaBordersSeparateTheSubareas) {
  const auto borders = SubareaBorders(Small());
  ASSERT_EQ(borders.size(), 3u);  // between columns 1 and 2, one per row
  for (const Segment& s : borders) {
    EXPECT_DOUBLE_EQ(s.a.x, 1.5);
    EXPECT_DOUBLE_EQ(s.b.x, 1.5);
    EXPECT_DOUBLE_EQ(std::abs(s.b.y - s.a.y), 1.0);
  }
}

TEST(RenderTest, SvgIsAVectorPictureOfTheSameSize) {
  const std::string path = TempPath("small.svg");
  const PictureSize size = RenderMap(Small(CellShape::kHex), path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  EXPECT_NE(text.str().find("width=\"" + std::to_string(size.width_px)), std::string::npos);
  std::remove(path.c_str());
}

TEST(RenderTest, OtherKindsAndBadShapesAreRefused) {
  EXPECT_THROW(RenderMap(Small(), TempPath("x.jpg")), ConfigError);
  MapPicture bad = Small();
  bad.visits.pop_back();
  EXPECT_THROW(RenderMap(bad, TempPath("bad.png")), ConfigError);
  EXPECT_FALSE(fs::exists(TempPath("x.jpg")));
  EXPECT_THROW(RenderMap(Small(), "/nonexistent-dir/x.png"), Error);
}

}  // namespace
}  // namespace hexswarm::render
