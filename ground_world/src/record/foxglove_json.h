// Shared pieces of the Foxglove JSON messages. Internal.
#ifndef HEXSWARM_RECORD_FOXGLOVE_JSON_H_
#define HEXSWARM_RECORD_FOXGLOVE_JSON_H_

#include <cstdint>

#include <nlohmann/json.hpp>

namespace hexswarm::foxglove {

inline nlohmann::json Time(std::uint64_t ns) {
  return {{"sec", ns / 1'000'000'000u}, {"nsec", ns % 1'000'000'000u}};
}

inline nlohmann::json Vec3(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

inline nlohmann::json Pose(double x, double y, double z) {
  return {{"position", Vec3(x, y, z)},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}};
}

inline nlohmann::json Color(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

}  // namespace hexswarm::foxglove

#endif  // HEXSWARM_RECORD_FOXGLOVE_JSON_H_
