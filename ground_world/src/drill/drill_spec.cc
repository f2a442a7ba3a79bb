#include "hexswarm/drill/drill_spec.h"

#include <algorithm>
#include <set>

#include <yaml-cpp/yaml.h>

#include "fault_kinds.h"
#include "hexswarm/drill/kernel_check.h"
#include "hexswarm/scenario/input_file.h"
#include "hexswarm/scenario/scenario_loader.h"
#include "hexswarm/scenario/strict_yaml.h"
#include "hexswarm/world/world.h"

namespace hexswarm::drill {
namespace {

std::string Where(std::size_t index, const std::string& key) {
  return "faults[" + std::to_string(index) + "]." + key;
}

void CheckKeys(const YAML::Node& node, const std::string& where,
               const std::set<std::string>& allowed) {
  for (const auto& item : node) {
    const auto key = item.first.as<std::string>();
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(where.empty() ? key : where + "." + key, "(unknown key)", list);
    }
  }
}

std::vector<std::string> HostList(const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) {
    const auto text = node.as<std::string>();
    if (text == "agents") return {};
    return {text};
  }
  return YamlAs<std::vector<std::string>>(node, key, "a host name or a list of them");
}

// A drill lasts at most an hour; every time in it is checked against that
// bound (and a step converted in double, so that at_step x tick_ms cannot
// overflow an int).
constexpr double kMaxDrillSeconds = 3600;

double Seconds(const YAML::Node& entry, const std::string& base, int tick_ms,
               std::size_t index, double fallback) {
  const auto s = entry[base + "_s"];
  const auto step = entry[base + "_step"];
  if (s && step) {
    throw ConfigError(Where(index, base + "_s"), "(and " + base + "_step)", "one of them");
  }
  if (s) {
    const std::string what = "seconds, a number from 0 to 3600";
    const double v = YamlAs<double>(s, Where(index, base + "_s"), what);
    if (!(v >= 0 && v <= kMaxDrillSeconds)) {
      throw ConfigError(Where(index, base + "_s"), "'" + s.Scalar() + "'", what);
    }
    return v;
  }
  if (step) {
    const std::string what = "a step, an integer >= 0 with step x tick_ms at most 3600 s";
    const long long n = YamlAs<long long>(step, Where(index, base + "_step"), what);
    const double v = static_cast<double>(n) * tick_ms / 1000.0;
    if (n < 0 || v > kMaxDrillSeconds) {
      throw ConfigError(Where(index, base + "_step"), "'" + step.Scalar() + "'", what);
    }
    return v;
  }
  return fallback;
}

// A plain text value (a name, a workload): a list or a map is refused.
std::string Text(const YAML::Node& node, const std::string& key, const std::string& what) {
  if (!node.IsScalar()) throw ConfigError(key, "'" + YAML::Dump(node) + "'", what);
  return node.Scalar();
}

// The one fault an entry names (its key).
const FaultHandler& FaultOf(const YAML::Node& entry, std::size_t index) {
  const std::set<std::string> timing = {"at_s", "at_step", "until_s", "until_step"};
  const FaultHandler* found = nullptr;
  for (const auto& item : entry) {
    const auto key = item.first.as<std::string>();
    if (timing.count(key) != 0) continue;
    const FaultHandler* handler = HandlerNamed(key);
    if (handler == nullptr) {
      std::set<std::string> names;
      for (const FaultHandler& h : FaultHandlers()) names.insert(h.name);
      std::string list;
      for (const auto& f : names) list += (list.empty() ? "" : ", ") + f;
      throw ConfigError(Where(index, key), "(unknown fault)", list);
    }
    if (found != nullptr) throw ConfigError(Where(index, key), "(second fault)", "one fault per entry");
    found = handler;
  }
  if (found == nullptr) throw ConfigError("faults[" + std::to_string(index) + "]", "(no fault)", "one fault");
  return *found;
}

// Timing and hosts here; the kind's arguments by its handler (fault_kinds.h).
Fault ParseFault(const YAML::Node& entry, std::size_t index, int tick_ms) {
  if (!entry.IsMap()) {
    throw ConfigError("faults[" + std::to_string(index) + "]", "(not a map)",
                      "a map with one fault and at_s/at_step, until_s/until_step");
  }
  const FaultHandler& handler = FaultOf(entry, index);
  Fault fault;
  fault.kind = handler.kind;
  fault.at_s = Seconds(entry, "at", tick_ms, index, 0);
  fault.until_s = Seconds(entry, "until", tick_ms, index, -1);
  if (fault.until_s >= 0 && fault.until_s <= fault.at_s) {
    throw ConfigError(Where(index, "until_s"), std::to_string(fault.until_s), "> at_s");
  }
  const FaultArgs args(entry[handler.name], index, handler.name);
  if (args.Has("hosts")) fault.hosts = HostList(args.body()["hosts"], args.Key("hosts"));
  handler.parse(args, &fault);
  return fault;
}

// The swarm's scenario (drones = agents, then the drill's keys, as the
// runner passes them) is checked by the scenario loader and its map built
// now, not when the hosts are up: a bad value names its key as
// scenario.<key>.
void CheckScenario(const DrillSpec& spec) {
  Overrides overrides = {{"drones", std::to_string(spec.agents)}};
  overrides.insert(overrides.end(), spec.scenario.begin(), spec.scenario.end());
  try {
    const Scenario s = LoadScenarioFromText("", overrides);
    const Grid grid(s.grid);
    World(grid, s.obstacles, s.seed).PlaceDrones(s.drones, s.seed);
  } catch (const ConfigError& e) {
    throw ConfigError("scenario." + e.key(), e.value(), e.allowed());
  }
}

}  // namespace

std::string ToString(DomainName domain) {
  switch (domain) {
    case DomainName::kShortRange: return "short_range";
    case DomainName::kLongRange: return "long_range";
    case DomainName::kControl: return "control";
  }
  return "?";
}

std::string ToString(FaultKind kind) { return HandlerFor(kind).name; }

std::vector<std::string> DrillSpec::AgentHosts() const {
  std::vector<std::string> hosts;
  for (int i = 0; i < agents; ++i) hosts.push_back("a" + std::to_string(i));
  return hosts;
}

DrillSpec ParseDrill(const std::string& yaml_text) {
  const YAML::Node root = LoadStrictYaml(yaml_text, "drill", "(drill file)");
  if (!root.IsMap()) throw ConfigError("drill", "(not a map)", "a YAML map");
  CheckKeys(root, "", {"name", "description", "agents", "duration_s", "workload", "tick_ms",
                       "period_ms", "scenario", "faults"});
  DrillSpec spec;
  if (!root["name"]) throw ConfigError("name", "(missing)", "a drill name");
  spec.name = Text(root["name"], "name", "a drill name");
  if (root["description"]) spec.description = Text(root["description"], "description", "a text");
  if (root["agents"]) spec.agents = YamlAs<int>(root["agents"], "agents", "an integer 2..32");
  if (spec.agents < 2 || spec.agents > 32) throw ConfigError("agents", std::to_string(spec.agents), "2..32");
  if (root["duration_s"]) spec.duration_s = YamlAs<double>(root["duration_s"], "duration_s", "seconds > 0");
  if (!(spec.duration_s > 0 && spec.duration_s <= kMaxDrillSeconds)) {  // NaN too
    throw ConfigError("duration_s", std::to_string(spec.duration_s), "(0, 3600]");
  }
  if (root["workload"]) spec.workload = Text(root["workload"], "workload", "probe, swarm");
  if (spec.workload != "probe" && spec.workload != "swarm") {
    throw ConfigError("workload", "'" + spec.workload + "'", "probe, swarm");
  }
  if (root["tick_ms"]) spec.tick_ms = YamlAs<int>(root["tick_ms"], "tick_ms", "an integer 1..10000");
  if (spec.tick_ms < 1 || spec.tick_ms > 10000) throw ConfigError("tick_ms", std::to_string(spec.tick_ms), "1..10000");
  if (root["period_ms"]) spec.period_ms = YamlAs<int>(root["period_ms"], "period_ms", "an integer 1..10000");
  if (spec.period_ms < 1 || spec.period_ms > 10000) throw ConfigError("period_ms", std::to_string(spec.period_ms), "1..10000");
  if (root["scenario"]) {
    spec.scenario = YamlAs<std::map<std::string, std::string>>(root["scenario"], "scenario", "a map of scenario keys");
  }
  CheckScenario(spec);
  std::set<std::string> known = {"world"};
  for (const auto& h : spec.AgentHosts()) known.insert(h);
  if (root["faults"]) {
    if (!root["faults"].IsSequence()) throw ConfigError("faults", "(not a list)", "a list of faults");
    for (std::size_t i = 0; i < root["faults"].size(); ++i) {
      Fault fault = ParseFault(root["faults"][i], i, spec.tick_ms);
      auto check = [&](const std::string& host, const std::string& key) {
        if (known.count(host) == 0) {
          throw ConfigError(Where(i, key), "'" + host + "'", "world, a0..a" + std::to_string(spec.agents - 1));
        }
      };
      for (const auto& h : fault.hosts) check(h, ToString(fault.kind) + ".hosts");
      std::set<std::string> seen;
      for (const auto& g : fault.groups) {
        for (const auto& h : g) {
          check(h, "partition.groups");
          if (!seen.insert(h).second) throw ConfigError(Where(i, "partition.groups"), "'" + h + "' twice", "each host in one group");
        }
      }
      if (fault.kind == FaultKind::kKill &&
          std::find(fault.hosts.begin(), fault.hosts.end(), "world") != fault.hosts.end()) {
        throw ConfigError(Where(i, "kill.hosts"), "'world'", "agent hosts (use restart_world for the world)");
      }
      if (fault.at_s >= spec.duration_s) {
        throw ConfigError(Where(i, "at_s"), std::to_string(fault.at_s), "< duration_s");
      }
      spec.faults.push_back(fault);
    }
  }
  CheckQdiscFaults(spec);
  return spec;
}

DrillSpec LoadDrill(const std::string& path) { return ParseDrill(ReadInputFile(path, "drill")); }

}  // namespace hexswarm::drill
