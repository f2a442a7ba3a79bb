#include "hexswarm/record/foxglove.h"
#include "json_writer.h"

namespace hexswarm::foxglove {

std::string EncodeEvent(const Event& event) {
  JsonWriter j;
  j.BeginObject().Key("timestamp");
  WriteTime(j, event.time_ns);
  j.Key("level").Integer(static_cast<int>(event.level)).Key("message").String(event.text);
  j.Key("name").String(event.kind).Key("file").String("").Key("line").Integer(0).EndObject();
  return j.Take();
}

std::string EncodeMetrics(const MetricsSample& sample) {
  JsonWriter j;
  j.BeginObject().Key("timestamp");
  WriteTime(j, sample.time_ns);
  j.Key("step").Integer(sample.step).Key("coverage_percent").Number(sample.coverage_percent);
  j.Key("visited_cells")
      .Unsigned(sample.visited_cells)
      .Key("free_cells")
      .Unsigned(sample.free_cells);
  j.Key("redundant_visits").Unsigned(sample.redundant_visits);
  j.Key("messages").Unsigned(sample.messages).Key("bytes").Unsigned(sample.bytes);
  j.Key("live_drones").Unsigned(sample.live_drones).EndObject();
  return j.Take();
}

}  // namespace hexswarm::foxglove
