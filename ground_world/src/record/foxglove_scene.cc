#include <string>

#include "hexswarm/record/foxglove.h"
#include "json_writer.h"

namespace hexswarm::foxglove {
namespace {

constexpr int kLineList = 2;  // foxglove.LineType

// Opens an entity and writes its common fields; the caller adds primitives.
void BeginEntity(JsonWriter& j, const SceneFrame& scene, const char* id) {
  j.BeginObject().Key("timestamp");
  WriteTime(j, scene.time_ns);
  j.Key("frame_id").String(scene.frame_id).Key("id").String(id).Key("lifetime");
  WriteTime(j, 0);  // until replaced
  j.Key("frame_locked").Bool(false).Key("metadata").BeginArray().EndArray();
}

struct Rgba {
  double r, g, b, a;
};

// A LINE_LIST of the given points (x, y pairs at height z).
template <typename ForEachPoint>
void WriteLines(JsonWriter& j, double z, double thickness, Rgba c, ForEachPoint&& points) {
  j.BeginObject().Key("type").Integer(kLineList).Key("pose");
  WritePose(j, 0, 0, 0);
  j.Key("thickness").Number(thickness).Key("scale_invariant").Bool(false);
  j.Key("points").BeginArray();
  points([&](double x, double y) { WriteVec3(j, x, y, z); });
  j.EndArray().Key("color");
  WriteColor(j, c.r, c.g, c.b, c.a);
  j.Key("colors").BeginArray().EndArray().Key("indices").BeginArray().EndArray().EndObject();
}

void WriteDrones(JsonWriter& j, const SceneFrame& scene) {
  const double s = scene.drone_size;
  BeginEntity(j, scene, "drones");
  j.Key("spheres").BeginArray();
  for (const DroneMarker& d : scene.drones) {
    j.BeginObject().Key("pose");
    WritePose(j, d.x, d.y, s / 2);
    j.Key("size");
    WriteVec3(j, s, s, s);
    j.Key("color");
    if (d.link_up) {
      WriteColor(j, 0.1, 0.4, 1.0, 1.0);
    } else {
      WriteColor(j, 1.0, 0.1, 0.1, 1.0);  // link down
    }
    j.EndObject();
  }
  j.EndArray().Key("texts").BeginArray();
  for (const DroneMarker& d : scene.drones) {
    j.BeginObject().Key("pose");
    WritePose(j, d.x, d.y, s * 1.5);
    j.Key("billboard").Bool(true).Key("font_size").Number(14).Key("scale_invariant").Bool(true);
    j.Key("color");
    WriteColor(j, 1, 1, 1, 1);
    j.Key("text").String(std::to_string(d.id)).EndObject();
  }
  j.EndArray().Key("lines").BeginArray();
  bool any_target = false;
  for (const DroneMarker& d : scene.drones) any_target = any_target || d.has_target;
  if (any_target) {
    WriteLines(j, s / 2, s / 8, Rgba{1, 0.8, 0, 0.8}, [&](auto&& point) {
      for (const DroneMarker& d : scene.drones) {
        if (!d.has_target) continue;
        point(d.x, d.y);
        point(d.target_x, d.target_y);
      }
    });
  }
  j.EndArray().EndObject();
}

void WriteBorders(JsonWriter& j, const SceneFrame& scene) {
  BeginEntity(j, scene, "borders");
  j.Key("lines").BeginArray();
  if (!scene.borders.empty()) {
    WriteLines(j, 0.05, 0.08, Rgba{0.9, 0.9, 0.9, 0.9}, [&](auto&& point) {
      for (const Segment& g : scene.borders) {
        point(g.x0, g.y0);
        point(g.x1, g.y1);
      }
    });
  }
  j.EndArray().EndObject();
}

}  // namespace

std::string EncodeScene(const SceneFrame& scene) {
  JsonWriter j;
  j.BeginObject().Key("deletions").BeginArray().EndArray().Key("entities").BeginArray();
  WriteDrones(j, scene);
  if (!scene.borders.empty()) WriteBorders(j, scene);
  j.EndArray().EndObject();
  return j.Take();
}

std::string EncodeBorders(const SceneFrame& scene) {
  JsonWriter j;
  j.BeginObject().Key("deletions").BeginArray().EndArray().Key("entities").BeginArray();
  WriteBorders(j, scene);
  j.EndArray().EndObject();
  return j.Take();
}

}  // namespace hexswarm::foxglove
