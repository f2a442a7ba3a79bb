#include "hexswarm/drill/drill_report.h"

#include <fmt/format.h>

namespace hexswarm::drill {
namespace {

double LostPercent(const KindLoss& loss) {
  return loss.expected ? 100.0 * static_cast<double>(loss.lost()) / static_cast<double>(loss.expected) : 0.0;
}


nlohmann::json ParseOrNull(const std::string& text) {
  if (text.empty()) return nullptr;
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

// Swarm workload: exploration against the fault-free in-process baseline.
nlohmann::json Exploration(const DrillResult& r) {
  const nlohmann::json world = ParseOrNull(r.world_json);
  const nlohmann::json base = ParseOrNull(r.baseline_json);
  if (world.is_null()) return nullptr;
  auto num = [](const nlohmann::json& j, const char* key) -> nlohmann::json {
    return j.is_object() && j.contains(key) ? j.at(key) : nlohmann::json(nullptr);
  };
  nlohmann::json out = {{"finished", num(world, "finished")},
                        {"steps", num(world, "steps")},
                        {"redundant_visits", num(world, "redundant_visits")},
                        {"unvisited_cells", num(world, "unvisited_cells")},
                        {"messages", num(world, "messages")},
                        {"dropped_messages", num(world, "dropped_messages")},
                        {"baseline",
                         {{"finished", num(base, "finished")},
                          {"steps", num(base, "steps")},
                          {"redundant_visits", num(base, "redundant_visits")}}}};
  if (out["steps"].is_number() && out["baseline"]["steps"].is_number()) {
    out["extra_steps"] = out["steps"].get<std::int64_t>() - out["baseline"]["steps"].get<std::int64_t>();
  }
  if (out["redundant_visits"].is_number() && out["baseline"]["redundant_visits"].is_number()) {
    out["extra_reexplored"] = out["redundant_visits"].get<std::int64_t>() -
                              out["baseline"]["redundant_visits"].get<std::int64_t>();
  }
  return out;
}

}  // namespace

nlohmann::json ResultToJson(const DrillResult& r) {
  nlohmann::json messages = nlohmann::json::object();
  for (const auto& [kind, loss] : r.messages) {
    messages[kind] = {{"expected", loss.expected},
                      {"received", loss.received},
                      {"lost", loss.lost()},
                      {"lost_percent", LostPercent(loss)}};
  }
  nlohmann::json faults = nlohmann::json::array();
  for (const auto& f : r.faults) {
    faults.push_back({{"index", f.index},
                      {"kind", f.kind},
                      {"hosts", f.hosts},
                      {"at_s", f.at_s},
                      {"until_s", f.until_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(f.until_s)},
                      {"applied", f.applied},
                      {"healed", f.healed},
                      {"recovered", f.recovery_ms.has_value()},
                      {"recovery_ms", f.recovery_ms ? nlohmann::json(*f.recovery_ms) : nlohmann::json(nullptr)},
                      {"resumed_from_step",
                       f.resumed_from_step ? nlohmann::json(*f.resumed_from_step) : nlohmann::json(nullptr)}});
  }
  return {{"drill", r.drill},     {"hosts", r.hosts},         {"dds", r.dds},
          {"discovery", r.discovery}, {"workload", r.workload}, {"agents", r.agents},
          {"vendors", r.vendors}, {"duration_s", r.duration_s}, {"timeline_s", r.timeline_s},
          {"kept", r.kept}, {"run", r.run},
          {"work_dir", r.work_dir}, {"completed", r.completed}, {"interrupted", r.interrupted},
          {"error", r.error},     {"cleaned_up", r.cleaned_up}, {"messages", messages},
          {"faults", faults},          {"recordings", r.recordings},
          // The probe workload explores nothing (null); the swarm workload fills it.
          {"exploration", Exploration(r)}};
}

std::string ResultTable(const DrillResult& r) {
  std::string out = fmt::format(
      "drill {} on {} hosts ({} discovery), dds {}, {} agents, ran {:.1f} s of at most {:.0f} s: {}\n",
      r.drill, r.hosts, r.discovery, r.dds, r.agents, r.timeline_s, r.duration_s,
      r.completed ? "completed" : (r.interrupted ? "INTERRUPTED" : "FAILED"));
  out += r.kept ? "logs and records kept in " + r.work_dir + "\n"
                : "work folder " + r.work_dir + " removed (--keep keeps it)\n";
  if (!r.error.empty()) out += "error: " + r.error + "\n";
  out += fmt::format("{:<12} {:>9} {:>9} {:>7} {:>7}\n", "messages", "expected", "received", "lost", "lost%");
  for (const auto& [kind, loss] : r.messages) {
    out += fmt::format("{:<12} {:>9} {:>9} {:>7} {:>6.2f}%\n", kind, loss.expected, loss.received, loss.lost(),
                       LostPercent(loss));
  }
  out += fmt::format("{:<3} {:<13} {:<18} {:>6} {:>7} {:>14}\n", "#", "fault", "hosts", "at_s", "until_s",
                     "recovery_ms");
  for (const auto& f : r.faults) {
    const std::string until = f.until_s < 0 ? "end" : fmt::format("{:.1f}", f.until_s);
    const std::string recovery =
        !f.healed ? "-" : (f.recovery_ms ? std::to_string(*f.recovery_ms) : "NOT RECOVERED");
    out += fmt::format("{:<3} {:<13} {:<18} {:>6.1f} {:>7} {:>14}{}\n", f.index, f.kind, f.hosts.substr(0, 18),
                       f.at_s, until, recovery,
                       f.resumed_from_step ? fmt::format("  (resumed from step {})", *f.resumed_from_step) : "");
  }
  const nlohmann::json e = Exploration(r);
  if (!e.is_null()) {
    out += fmt::format("exploration: finished {} in {} steps, {} re-explored; baseline (same seed, no faults): "
                       "finished {} in {} steps, {} re-explored\n",
                       e["finished"].dump(), e["steps"].dump(), e["redundant_visits"].dump(),
                       e["baseline"]["finished"].dump(), e["baseline"]["steps"].dump(),
                       e["baseline"]["redundant_visits"].dump());
  }
  for (const auto& rec : r.recordings) {
    out += "recording: " + rec + (r.kept ? " (ground_world replay / view FILE, or Foxglove)\n" : " (removed)\n");
  }
  out += fmt::format("cleaned up: {}\n", r.cleaned_up ? "yes" : "NO");
  return out;
}

}  // namespace hexswarm::drill
