#include "foxglove_json.h"
#include "hexswarm/record/foxglove.h"

namespace hexswarm::foxglove {

std::string EncodeEvent(const Event& event) {
  const nlohmann::json j = {{"timestamp", Time(event.time_ns)},
                            {"level", static_cast<int>(event.level)},
                            {"message", event.text},
                            {"name", event.kind},
                            {"file", ""},
                            {"line", 0}};
  return j.dump();
}

std::string EncodeMetrics(const MetricsSample& sample) {
  const nlohmann::json j = {{"timestamp", Time(sample.time_ns)},
                            {"step", sample.step},
                            {"coverage_percent", sample.coverage_percent},
                            {"visited_cells", sample.visited_cells},
                            {"free_cells", sample.free_cells},
                            {"redundant_visits", sample.redundant_visits},
                            {"messages", sample.messages},
                            {"bytes", sample.bytes},
                            {"live_drones", sample.live_drones}};
  return j.dump();
}

}  // namespace hexswarm::foxglove
