// The Foxglove JSON messages conform to the published schemas they are
// recorded under, and carry what the structs say.
#include "hexswarm/record/foxglove.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace hexswarm::foxglove {
namespace {

using nlohmann::json;

// A small JSON Schema check, enough for the Foxglove schemas: object
// properties (no unknown keys), arrays, the primitive types, oneOf consts
// (enums), minimum/maximum.
void Conform(const json& value, const json& schema, const std::string& path) {
  if (schema.contains("oneOf")) {
    bool any = false;
    for (const auto& option : schema["oneOf"]) any = any || option["const"] == value;
    EXPECT_TRUE(any) << path << ": " << value << " is none of the enum's values";
    return;
  }
  const std::string type = schema.value("type", "");
  if (type == "object") {
    ASSERT_TRUE(value.is_object()) << path;
    for (const auto& [key, v] : value.items()) {
      ASSERT_TRUE(schema["properties"].contains(key)) << path << "." << key << " not in the schema";
      Conform(v, schema["properties"][key], path + "." + key);
    }
  } else if (type == "array") {
    ASSERT_TRUE(value.is_array()) << path;
    for (std::size_t i = 0; i < value.size(); ++i) {
      Conform(value[i], schema["items"], path + "[" + std::to_string(i) + "]");
    }
  } else if (type == "integer") {
    EXPECT_TRUE(value.is_number_integer()) << path;
  } else if (type == "number") {
    EXPECT_TRUE(value.is_number()) << path;
  } else if (type == "string") {
    EXPECT_TRUE(value.is_string()) << path;
  } else if (type == "boolean") {
    EXPECT_TRUE(value.is_boolean()) << path;
  }
  if (schema.contains("minimum")) {
    EXPECT_GE(value.get<double>(), schema["minimum"].get<double>()) << path;
  }
  if (schema.contains("maximum")) {
    EXPECT_LE(value.get<double>(), schema["maximum"].get<double>()) << path;
  }
}

void ExpectConforms(const std::string& message, const JsonSchema& schema) {
  const json s = json::parse(schema.text);
  EXPECT_EQ(s["title"], schema.name);
  Conform(json::parse(message), s, schema.name);
}

std::vector<std::uint8_t> Unbase64(const std::string& s) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int n = 0;
  for (char c : s) {
    if (c == '=') break;
    bits = bits << 6 | static_cast<std::uint32_t>(alphabet.find(c));
    if ((n += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (n -= 8)));
  }
  return out;
}

TEST(Foxglove, Base64MatchesRfc4648) {
  const auto b = [](const std::string& s) {
    return Base64(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
  const std::vector<std::uint8_t> all = {0x00, 0xFF, 0xFE, 0x10, 0x80};
  EXPECT_EQ(Unbase64(Base64(all.data(), all.size())), all);
}

GridFrame SampleGrid(bool wide) {
  GridFrame g;
  g.time_ns = 2'500'000'001;
  g.width = 3;
  g.height = 2;
  g.cell_size = 0.5;
  g.origin_x = -1.0;
  g.wide_visits = wide;
  g.visits = {0, 1, 300, 70000, 5, 255};
  g.obstacle = {0, 0, 1, 0, 1, 0};
  return g;
}

TEST(Foxglove, GridPacksVisitsAndObstacles) {
  for (bool wide : {true, false}) {
    const std::string m = EncodeGrid(SampleGrid(wide));
    ExpectConforms(m, GridSchema());
    const json j = json::parse(m);
    const std::size_t stride = wide ? 3 : 2;
    EXPECT_EQ(j["timestamp"]["sec"], 2);
    EXPECT_EQ(j["timestamp"]["nsec"], 500'000'001);
    EXPECT_EQ(j["column_count"], 3);
    EXPECT_EQ(j["cell_stride"], stride);
    EXPECT_EQ(j["row_stride"], 3 * stride);
    EXPECT_EQ(j["cell_size"]["x"], 0.5);
    EXPECT_EQ(j["pose"]["position"]["x"], -1.0);
    EXPECT_EQ(j["fields"][1]["name"], "obstacle");
    EXPECT_EQ(j["fields"][1]["offset"], stride - 1);
    const auto data = Unbase64(j["data"]);
    ASSERT_EQ(data.size(), 6 * stride);
    const std::vector<std::uint32_t> want =
        wide ? std::vector<std::uint32_t>{0, 1, 300, 65535, 5, 255}
             : std::vector<std::uint32_t>{0, 1, 255, 255, 5, 255};
    for (std::size_t i = 0; i < 6; ++i) {
      const std::uint32_t v =
          wide ? data[i * stride] | data[i * stride + 1] << 8 : data[i * stride];
      EXPECT_EQ(v, want[i]) << i;
      EXPECT_EQ(data[i * stride + stride - 1], SampleGrid(wide).obstacle[i]) << i;
    }
  }
  GridFrame bad = SampleGrid(true);
  bad.obstacle.pop_back();
  EXPECT_THROW(EncodeGrid(bad), std::invalid_argument);
}

TEST(Foxglove, SceneDrawsDronesTargetsAndBorders) {
  SceneFrame s;
  s.time_ns = 7;
  s.drones = {DroneMarker{4, 1.5, 2.5, true, 3.5, 4.5, true},
              DroneMarker{9, 0, 0, false, 0, 0, false}};
  s.borders = {Segment{0, 0, 5, 0}, Segment{5, 0, 5, 5}};
  const std::string m = EncodeScene(s);
  ExpectConforms(m, SceneUpdateSchema());
  const json j = json::parse(m);
  const json& drones = j["entities"][0];
  EXPECT_EQ(drones["id"], "drones");
  ASSERT_EQ(drones["spheres"].size(), 2u);
  EXPECT_EQ(drones["spheres"][0]["pose"]["position"]["x"], 1.5);
  EXPECT_EQ(drones["texts"][1]["text"], "9");
  EXPECT_NE(drones["spheres"][0]["color"], drones["spheres"][1]["color"]);  // link down
  ASSERT_EQ(drones["lines"].size(), 1u);
  EXPECT_EQ(drones["lines"][0]["points"].size(), 2u);  // one target
  EXPECT_EQ(drones["lines"][0]["points"][1]["y"], 4.5);
  const json& borders = j["entities"][1];
  EXPECT_EQ(borders["lines"][0]["type"], 2);  // LINE_LIST
  EXPECT_EQ(borders["lines"][0]["points"].size(), 4u);
}

TEST(Foxglove, EventsAndMetricsConform) {
  const std::string e =
      EncodeEvent(Event{3'000'000'000, EventLevel::kWarning, "link", "drone 4 lost its link"});
  ExpectConforms(e, LogSchema());
  EXPECT_EQ(json::parse(e)["name"], "link");
  EXPECT_EQ(json::parse(e)["level"], 3);
  MetricsSample m;
  m.time_ns = 100;
  m.step = 1;
  m.coverage_percent = 12.5;
  m.visited_cells = 10;
  m.free_cells = 80;
  m.messages = 40;
  m.bytes = 1234;
  m.live_drones = 4;
  const std::string ms = EncodeMetrics(m);
  ExpectConforms(ms, MetricsSchema());
  EXPECT_EQ(json::parse(ms)["coverage_percent"], 12.5);
  EXPECT_EQ(json::parse(ms)["bytes"], 1234);
}

TEST(Foxglove, NumbersAreWrittenToSixDecimals) {
  const auto coverage = [](double v) {
    MetricsSample m;
    m.coverage_percent = v;
    const std::string s = EncodeMetrics(m);
    const std::size_t at = s.find("\"coverage_percent\":") + 19;
    return s.substr(at, s.find(',', at) - at);
  };
  EXPECT_EQ(coverage(0.0), "0");
  EXPECT_EQ(coverage(-3.0), "-3");
  EXPECT_EQ(coverage(0.1), "0.1");
  EXPECT_EQ(coverage(-0.5), "-0.5");
  EXPECT_EQ(coverage(0.05), "0.05");
  EXPECT_EQ(coverage(12.3456789), "12.345679");
  EXPECT_EQ(coverage(1.000001), "1.000001");
  EXPECT_EQ(coverage(-0.0000001), "0");
  EXPECT_EQ(coverage(99.9999999), "100");
  EXPECT_EQ(coverage(2.5e12 + 0.5), "2500000000000.5");
  EXPECT_EQ(json::parse(EncodeEvent(Event{0, EventLevel::kInfo, "k", "say \"hi\"\n\\"}))["message"],
            "say \"hi\"\n\\");
}

}  // namespace
}  // namespace hexswarm::foxglove
