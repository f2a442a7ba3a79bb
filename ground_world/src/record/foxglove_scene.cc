#include <string>

#include "foxglove_json.h"
#include "hexswarm/record/foxglove.h"

namespace hexswarm::foxglove {
namespace {

constexpr int kLineList = 2;  // foxglove.LineType

nlohmann::json Entity(const SceneFrame& scene, const std::string& id) {
  return {{"timestamp", Time(scene.time_ns)},
          {"frame_id", scene.frame_id},
          {"id", id},
          {"lifetime", Time(0)},  // until replaced
          {"frame_locked", false},
          {"metadata", nlohmann::json::array()}};
}

nlohmann::json Lines(nlohmann::json points, double thickness, nlohmann::json color) {
  return {{"type", kLineList},        {"pose", Pose(0, 0, 0)},
          {"thickness", thickness},   {"scale_invariant", false},
          {"points", std::move(points)}, {"color", std::move(color)},
          {"colors", nlohmann::json::array()}, {"indices", nlohmann::json::array()}};
}

nlohmann::json Drones(const SceneFrame& scene) {
  nlohmann::json e = Entity(scene, "drones");
  nlohmann::json spheres = nlohmann::json::array();
  nlohmann::json texts = nlohmann::json::array();
  nlohmann::json targets = nlohmann::json::array();
  const double s = scene.drone_size;
  for (const DroneMarker& d : scene.drones) {
    spheres.push_back({{"pose", Pose(d.x, d.y, s / 2)},
                       {"size", Vec3(s, s, s)},
                       {"color", d.link_up ? Color(0.1, 0.4, 1.0, 1.0) : Color(1.0, 0.1, 0.1, 1.0)}});
    texts.push_back({{"pose", Pose(d.x, d.y, s * 1.5)},
                     {"billboard", true},
                     {"font_size", 14.0},
                     {"scale_invariant", true},
                     {"color", Color(1, 1, 1, 1)},
                     {"text", std::to_string(d.id)}});
    if (d.has_target) {
      targets.push_back(Vec3(d.x, d.y, s / 2));
      targets.push_back(Vec3(d.target_x, d.target_y, s / 2));
    }
  }
  e["spheres"] = std::move(spheres);
  e["texts"] = std::move(texts);
  e["lines"] = nlohmann::json::array();
  if (!targets.empty()) e["lines"].push_back(Lines(std::move(targets), s / 8, Color(1, 0.8, 0, 0.8)));
  return e;
}

nlohmann::json Borders(const SceneFrame& scene) {
  nlohmann::json e = Entity(scene, "borders");
  nlohmann::json points = nlohmann::json::array();
  for (const Segment& g : scene.borders) {
    points.push_back(Vec3(g.x0, g.y0, 0.05));
    points.push_back(Vec3(g.x1, g.y1, 0.05));
  }
  e["lines"] = nlohmann::json::array();
  if (!points.empty()) e["lines"].push_back(Lines(std::move(points), 0.08, Color(0.9, 0.9, 0.9, 0.9)));
  return e;
}

}  // namespace

std::string EncodeScene(const SceneFrame& scene) {
  const nlohmann::json j = {{"deletions", nlohmann::json::array()},
                            {"entities", {Drones(scene), Borders(scene)}}};
  return j.dump();
}

}  // namespace hexswarm::foxglove
