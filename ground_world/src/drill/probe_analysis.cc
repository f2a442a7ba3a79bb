#include "hexswarm/drill/probe_analysis.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "hexswarm/core/errors.h"

namespace hexswarm::drill {

std::map<std::string, KindLoss> ComputeLoss(const std::vector<ProbeIncarnation>& probes,
                                            std::int64_t warmup_ms) {
  std::map<std::string, KindLoss> out = {{"map_delta", {}}, {"intent", {}}};
  for (const auto& receiver : probes) {
    // What this receiver got, by (kind, sender, sequence).
    std::set<std::tuple<std::string, int, std::uint32_t>> got;
    for (const auto& r : receiver.receipts) got.insert({r.kind, r.sender, r.sequence});
    for (const auto& sender : probes) {
      if (sender.id == receiver.id) continue;
      const std::int64_t from = std::max(receiver.start_ms, sender.start_ms) + warmup_ms;
      for (std::size_t k = 0; k < sender.sent_ms.size(); ++k) {
        const std::int64_t t = sender.sent_ms[k];
        if (t < from || t > receiver.end_ms) continue;
        const auto seq = static_cast<std::uint32_t>(sender.first_sequence + k);
        for (auto& [kind, loss] : out) {
          ++loss.expected;
          if (got.count({kind, sender.id, seq}) != 0) ++loss.received;
        }
      }
    }
  }
  return out;
}

std::optional<std::int64_t> RecoveryMs(const std::vector<ProbeIncarnation>& probes,
                                       std::int64_t heal_ms) {
  std::int64_t worst = 0;
  for (const auto& receiver : probes) {
    if (receiver.end_ms <= heal_ms) continue;
    for (const auto& sender : probes) {
      if (sender.id == receiver.id) continue;
      // Only senders that sent after the heal while the receiver still ran.
      const bool sends = std::any_of(sender.sent_ms.begin(), sender.sent_ms.end(), [&](std::int64_t t) {
        return t >= heal_ms && t >= receiver.start_ms && t <= receiver.end_ms;
      });
      if (!sends) continue;
      std::optional<std::int64_t> first;
      for (const auto& r : receiver.receipts) {
        if (r.sender != sender.id || r.sent_ms < heal_ms) continue;
        if (!first || r.received_ms < *first) first = r.received_ms;
      }
      if (!first) return std::nullopt;
      worst = std::max(worst, *first - heal_ms);
    }
  }
  return worst;
}

ProbeIncarnation ParseProbeOutput(const std::string& text) {
  ProbeIncarnation p;
  std::istringstream lines(text);
  std::string line;
  bool header = false;
  std::int64_t last_ms = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      break;  // a line cut short by kill -9: the end of what was written
    }
    try {
      if (j.is_object() && j.contains("start_ms")) {
        p.id = j.at("id").get<int>();
        p.start_ms = j.at("start_ms").get<std::int64_t>();
        p.first_sequence = j.at("first_sequence").get<std::uint32_t>();
        last_ms = p.start_ms;
        header = true;
      } else if (j.is_object() && j.contains("end_ms")) {
        last_ms = j.at("end_ms").get<std::int64_t>();
      } else if (j.is_array() && j.at(0) == "s") {
        p.sent_ms.push_back(j.at(2).get<std::int64_t>());
        last_ms = std::max(last_ms, p.sent_ms.back());
      } else if (j.is_array() && j.at(0) == "r") {
        p.receipts.push_back({j.at(1).get<std::string>(), j.at(2).get<int>(), j.at(3).get<std::uint32_t>(),
                              j.at(4).get<std::int64_t>(), j.at(5).get<std::int64_t>()});
        last_ms = std::max(last_ms, p.receipts.back().received_ms);
      }
    } catch (const nlohmann::json::exception& e) {
      throw Error(std::string("drill: bad probe output line '") + line + "': " + e.what());
    }
  }
  if (!header) throw Error("drill: probe output has no header line");
  p.end_ms = last_ms;
  return p;
}

}  // namespace hexswarm::drill
