// Writes a recording the way the integration will (CDR channels of our wire
// messages under the IDL, Foxglove JSON channels, metadata, a step clock),
// and beside it a JSON file of what it wrote, for verify_mcap.mjs to check
// with Foxglove's own reader.
//   mcap_cross_check_writer OUT.mcap EXPECTED.json zstd|lz4|none
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "hexswarm/record/cdr.h"
#include "hexswarm/record/foxglove.h"
#include "hexswarm/record/mcap_writer.h"
#include "hexswarm/record/step_clock.h"

namespace hexswarm::mcap {
namespace {

using nlohmann::json;

constexpr int kDrones = 8;
constexpr int kSteps = 30;
constexpr int kWidth = 12;

struct Recorder {
  McapWriter* writer;
  json expected;
  std::map<std::uint16_t, std::uint32_t> sequences;

  std::uint16_t Schema(const std::string& name, const std::string& encoding,
                       std::string_view text) {
    const ByteView data(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    const std::uint16_t id = writer->AddSchema(name, encoding, data);
    expected["schemas"].push_back({{"id", id},
                                   {"name", name},
                                   {"encoding", encoding},
                                   {"data", foxglove::Base64(data.data, data.size)}});
    return id;
  }
  std::uint16_t Channel(std::uint16_t schema, const std::string& topic, const std::string& encoding,
                        const KeyValues& metadata) {
    const std::uint16_t id = writer->AddChannel(schema, topic, encoding, metadata);
    expected["channels"].push_back({{"id", id},
                                    {"schema_id", schema},
                                    {"topic", topic},
                                    {"message_encoding", encoding},
                                    {"metadata", metadata}});
    return id;
  }
  void Message(std::uint16_t channel, std::uint64_t t, const std::vector<std::uint8_t>& data) {
    writer->Write(channel, t, t, data);
    expected["messages"].push_back({{"channel_id", channel},
                                    {"sequence", sequences[channel]++},
                                    {"log_time", std::to_string(t)},
                                    {"publish_time", std::to_string(t)},
                                    {"data", foxglove::Base64(data.data(), data.size())}});
  }
  void Message(std::uint16_t channel, std::uint64_t t, const std::string& text) {
    Message(channel, t, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  void Metadata(const mcap::Metadata& m) {
    writer->WriteMetadata(m);
    expected["metadata"].push_back({{"name", m.name}, {"values", m.values}});
  }
};

template <typename T>
std::uint16_t CdrChannel(Recorder& r, const std::string& topic, const KeyValues& metadata) {
  const std::uint16_t schema = r.Schema(cdr::TypeName<T>(), cdr::kSchemaEncoding, cdr::IdlText());
  return r.Channel(schema, topic, cdr::kMessageEncoding, metadata);
}

std::uint16_t JsonChannel(Recorder& r, const foxglove::JsonSchema& s, const std::string& topic) {
  return r.Channel(r.Schema(s.name, foxglove::kSchemaEncoding, s.text), topic,
                   foxglove::kMessageEncoding, {});
}

void RecordStep(Recorder& r, const std::uint16_t (&ch)[7], int step, std::uint64_t t) {
  Tick tick{42, step, {}};
  for (int d = 0; d < kDrones; ++d)
    tick.sent.push_back(SentCount{d, d % 2, 1, 1, std::uint32_t(step), std::uint32_t(step)});
  r.Message(ch[0], t, cdr::Encode(tick));
  for (int d = 0; d < kDrones; ++d) {
    MapDelta delta{d, std::uint32_t(step), step, d * kWidth + step % kWidth, -1, {}};
    for (int k = 0; k < 1 + (d + step) % 5; ++k)
      delta.cells.push_back(CellUpdate{k * 7 + d, CellState::kVisited});
    r.Message(ch[1 + d % 2], t, cdr::Encode(delta));
    r.Message(ch[3], t, cdr::Encode(MoveReport{Move{d, step, d + step}, tick.sent[d], 40, 44, 0}));
  }
  foxglove::GridFrame grid;
  grid.time_ns = t;
  grid.width = grid.height = kWidth;
  grid.visits.assign(kWidth * kWidth, std::uint32_t(step));
  grid.obstacle.assign(kWidth * kWidth, 0);
  grid.obstacle[step % (kWidth * kWidth)] = 1;
  r.Message(ch[4], t, foxglove::EncodeGrid(grid));
  foxglove::SceneFrame scene;
  scene.time_ns = t;
  for (int d = 0; d < kDrones; ++d)
    scene.drones.push_back({d, double(d), double(step), true, 0.0, 0.0, true});
  scene.borders.push_back({0, 0, double(kWidth), 0});
  r.Message(ch[5], t, foxglove::EncodeScene(scene));
  foxglove::MetricsSample m;
  m.time_ns = t;
  m.step = step;
  m.coverage_percent = 100.0 * step / kSteps;
  r.Message(ch[6], t, foxglove::EncodeMetrics(m));
}

int Run(const std::string& out, const std::string& expected_path, const std::string& compression) {
  McapWriterOptions options;
  options.compression = compression == "lz4"    ? Compression::kLz4
                        : compression == "none" ? Compression::kNone
                                                : Compression::kZstd;
  options.chunk_size = 16 * 1024;
  options.library = "hexswarm cross-check";
  McapWriter writer(std::make_unique<FileSink>(out), options);
  Recorder r{&writer,
             {{"schemas", json::array()},
              {"channels", json::array()},
              {"metadata", json::array()},
              {"messages", json::array()}},
             {}};
  r.Metadata(mcap::Metadata{
      "hexswarm", {{"scenario", "cross-check"}, {"seed", "1"}, {"algorithm", "whrnn-src"}}});
  const std::uint16_t ch[7] = {
      CdrChannel<Tick>(r, "/hexswarm/tick", {{"domain", "2"}, {"vendor", "inprocess"}}),
      CdrChannel<MapDelta>(r, "/hexswarm/map_delta/zone0", {{"partition", "zone0"}}),
      CdrChannel<MapDelta>(r, "/hexswarm/map_delta/zone1", {{"partition", "zone1"}}),
      CdrChannel<MoveReport>(r, "/hexswarm/move", {}),
      JsonChannel(r, foxglove::GridSchema(), "/world/grid"),
      JsonChannel(r, foxglove::SceneUpdateSchema(), "/world/scene"),
      JsonChannel(r, foxglove::MetricsSchema(), "/world/metrics")};
  const std::uint16_t events = JsonChannel(r, foxglove::LogSchema(), "/world/events");
  const StepClock clock;
  for (int step = 0; step < kSteps; ++step) {
    const std::uint64_t t = clock.LogTime(step);
    RecordStep(r, ch, step, t);
    if (step % 10 == 0) {
      r.Message(events, t,
                foxglove::EncodeEvent(
                    {t, foxglove::EventLevel::kInfo, "run", "step " + std::to_string(step)}));
    }
  }
  r.Metadata(mcap::Metadata{"result", {{"steps", std::to_string(kSteps)}}});
  writer.Close();
  r.expected["library"] = options.library;
  r.expected["compression"] = compression == "none" ? "" : compression;
  r.expected["chunk_count"] = writer.statistics().chunk_count;
  std::ofstream(expected_path) << r.expected.dump(1);
  return 0;
}

}  // namespace
}  // namespace hexswarm::mcap

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: mcap_cross_check_writer OUT.mcap EXPECTED.json zstd|lz4|none\n";
    return 2;
  }
  try {
    return hexswarm::mcap::Run(argv[1], argv[2], argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "mcap_cross_check_writer: " << e.what() << "\n";
    return 1;
  }
}
