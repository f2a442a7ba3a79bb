// Pieces of /api/info shared by the replay and the live sources. Internal.
#ifndef HEXSWARM_VIEW_SOURCE_JSON_H_
#define HEXSWARM_VIEW_SOURCE_JSON_H_

#include <vector>

#include <nlohmann/json.hpp>

#include "hexswarm/view/foxglove_server.h"
#include "hexswarm/view/view_channel.h"
#include "hexswarm/view/world_history.h"

namespace hexswarm::view {

inline nlohmann::json ChannelListJson(const std::vector<ViewChannel>& channels) {
  nlohmann::json list = nlohmann::json::array();
  for (const ViewChannel& c : channels) {
    list.push_back({{"id", c.id}, {"topic", c.topic}, {"encoding", c.encoding},
                    {"schema_name", c.schema_name}, {"schema_encoding", c.schema_encoding}});
  }
  return list;
}

inline nlohmann::json ServerStatsJson(const FoxgloveServer* server) {
  if (server == nullptr) return nullptr;
  const ServerStats s = server->stats();
  return {{"clients", s.clients}, {"messages_published", s.messages_published},
          {"frames_sent", s.frames_sent}, {"bytes_sent", s.bytes_sent},
          {"frames_dropped", s.frames_dropped}};
}

// The steps of a history: "step" (at `log_time`), "first_step", "last_step".
inline void AddStepsJson(const WorldHistory& h, std::uint64_t log_time, nlohmann::json* info) {
  const std::optional<StepPoint> now = h.StepAtTime(log_time);
  (*info)["step"] = now ? nlohmann::json(now->step) : nlohmann::json(nullptr);
  (*info)["first_step"] = h.steps().empty() ? nlohmann::json(nullptr) : nlohmann::json(h.steps().front().step);
  (*info)["last_step"] = h.steps().empty() ? nlohmann::json(nullptr) : nlohmann::json(h.steps().back().step);
}

inline std::string DumpJson(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_SOURCE_JSON_H_
