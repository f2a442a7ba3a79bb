#include <cstdio>

#include "hexswarm/record/foxglove.h"
#include "json_writer.h"

namespace hexswarm::foxglove {

std::string EncodePositions(const PositionsSample& sample) {
  JsonWriter j;
  j.BeginObject().Key("timestamp");
  WriteTime(j, sample.time_ns);
  j.Key("step").Integer(sample.step).Key("cells").BeginArray();
  for (const std::int32_t c : sample.cells) j.Integer(c);
  j.EndArray().Key("link_up").BeginArray();
  for (const char up : sample.link_up) j.Bool(up != 0);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(sample.trajectory_hash));
  j.EndArray().Key("trajectory_hash").String(hash).EndObject();
  return j.Take();
}

}  // namespace hexswarm::foxglove
