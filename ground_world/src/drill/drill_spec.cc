#include "hexswarm/drill/drill_spec.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace hexswarm::drill {
namespace {

// Faults that need netem, which this kernel does not have.
const char* const kNetemFaults[] = {"delay", "jitter", "reorder", "reordering",
                                    "duplicate", "corrupt", "latency"};

std::string Where(std::size_t index, const std::string& key) {
  return "faults[" + std::to_string(index) + "]." + key;
}

template <typename T>
T Get(const YAML::Node& node, const std::string& key, const std::string& what) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(key, "'" + YAML::Dump(node) + "'", what);
  }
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

DomainName ParseDomain(const std::string& text, const std::string& key) {
  if (text == "short_range") return DomainName::kShortRange;
  if (text == "long_range") return DomainName::kLongRange;
  if (text == "control") return DomainName::kControl;
  throw ConfigError(key, "'" + text + "'", "short_range, long_range, control");
}

std::vector<std::string> HostList(const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) {
    const auto text = node.as<std::string>();
    if (text == "agents") return {};
    return {text};
  }
  return Get<std::vector<std::string>>(node, key, "a host name or a list of them");
}

double Seconds(const YAML::Node& entry, const std::string& base, int tick_ms,
               std::size_t index, double fallback) {
  const auto s = entry[base + "_s"];
  const auto step = entry[base + "_step"];
  if (s && step) {
    throw ConfigError(Where(index, base + "_s"), "(and " + base + "_step)", "one of them");
  }
  if (s) return Get<double>(s, Where(index, base + "_s"), "seconds, a number >= 0");
  if (step) {
    return Get<int>(step, Where(index, base + "_step"), "a step, an integer >= 0") *
           tick_ms / 1000.0;
  }
  return fallback;
}

Fault ParseFault(const YAML::Node& entry, std::size_t index, int tick_ms) {
  if (!entry.IsMap()) {
    throw ConfigError("faults[" + std::to_string(index) + "]", "(not a map)",
                      "a map with one fault and at_s/at_step, until_s/until_step");
  }
  const std::set<std::string> faults = {"partition", "loss", "bursty_loss", "rate",
                                        "cut_domain", "kill", "restart_world"};
  const std::set<std::string> timing = {"at_s", "at_step", "until_s", "until_step"};
  std::string name;
  for (const auto& item : entry) {
    const auto key = item.first.as<std::string>();
    for (const char* netem : kNetemFaults) {
      if (key == netem) {
        throw RefusedFaultError(
            "drill fault " + std::to_string(index) + " '" + key +
            "' is refused: this kernel has no netem, so delay, jitter, reordering, "
            "duplication and corruption cannot be emulated (loss: nftables numgen; "
            "bandwidth: tc tbf; partitions: nftables drop)");
      }
    }
    if (timing.count(key) != 0) continue;
    if (faults.count(key) == 0) {
      std::string list;
      for (const auto& f : faults) list += (list.empty() ? "" : ", ") + f;
      throw ConfigError(Where(index, key), "(unknown fault)", list);
    }
    if (!name.empty()) throw ConfigError(Where(index, key), "(second fault)", "one fault per entry");
    name = key;
  }
  if (name.empty()) throw ConfigError("faults[" + std::to_string(index) + "]", "(no fault)", "one fault");

  Fault fault;
  fault.at_s = Seconds(entry, "at", tick_ms, index, 0);
  fault.until_s = Seconds(entry, "until", tick_ms, index, -1);
  if (fault.at_s < 0) throw ConfigError(Where(index, "at_s"), std::to_string(fault.at_s), ">= 0");
  if (fault.until_s >= 0 && fault.until_s <= fault.at_s) {
    throw ConfigError(Where(index, "until_s"), std::to_string(fault.until_s), "> at_s");
  }
  const YAML::Node body = entry[name];
  const YAML::Node args = body.IsMap() ? body : YAML::Node(YAML::NodeType::Map);
  auto percent = [&](const std::string& key, int fallback) {
    if (!args[key]) return fallback;
    const int value = Get<int>(args[key], Where(index, name + "." + key), "an integer percent 0..100");
    if (value < 0 || value > 100) {
      throw ConfigError(Where(index, name + "." + key), std::to_string(value), "0..100");
    }
    return value;
  };
  auto domains = [&](std::vector<DomainName> fallback) {
    if (!args["domains"]) return fallback;
    std::vector<DomainName> out;
    for (const auto& d : Get<std::vector<std::string>>(args["domains"], Where(index, name + ".domains"),
                                                       "a list of domain names")) {
      out.push_back(ParseDomain(d, Where(index, name + ".domains")));
    }
    return out;
  };
  const std::vector<DomainName> radio = {DomainName::kShortRange, DomainName::kLongRange};
  if (args["hosts"]) fault.hosts = HostList(args["hosts"], Where(index, name + ".hosts"));

  if (name == "partition") {
    fault.kind = FaultKind::kPartition;
    CheckKeys(args, Where(index, name), {"groups"});
    if (!args["groups"]) throw ConfigError(Where(index, "partition.groups"), "(missing)", "two or more lists of hosts");
    fault.groups = Get<std::vector<std::vector<std::string>>>(
        args["groups"], Where(index, "partition.groups"), "two or more lists of hosts");
    if (fault.groups.size() < 2) {
      throw ConfigError(Where(index, "partition.groups"), std::to_string(fault.groups.size()) + " group(s)",
                        "two or more lists of hosts");
    }
  } else if (name == "loss") {
    fault.kind = FaultKind::kLoss;
    CheckKeys(args, Where(index, name), {"percent", "hosts", "domains"});
    fault.percent = percent("percent", -1);
    if (fault.percent < 0) throw ConfigError(Where(index, "loss.percent"), "(missing)", "0..100");
    fault.domains = domains(radio);
  } else if (name == "bursty_loss") {
    fault.kind = FaultKind::kBurstyLoss;
    CheckKeys(args, Where(index, name),
              {"bad_percent", "good_percent", "mean_good_s", "mean_bad_s", "hosts", "domains"});
    fault.percent = percent("bad_percent", 100);
    fault.good_percent = percent("good_percent", 0);
    if (args["mean_good_s"]) fault.mean_good_s = Get<double>(args["mean_good_s"], Where(index, "bursty_loss.mean_good_s"), "seconds > 0");
    if (args["mean_bad_s"]) fault.mean_bad_s = Get<double>(args["mean_bad_s"], Where(index, "bursty_loss.mean_bad_s"), "seconds > 0");
    if (fault.mean_good_s <= 0 || fault.mean_bad_s <= 0) {
      throw ConfigError(Where(index, "bursty_loss.mean_*_s"), "<= 0", "seconds > 0");
    }
    fault.domains = domains(radio);
  } else if (name == "rate") {
    fault.kind = FaultKind::kRate;
    CheckKeys(args, Where(index, name), {"rate", "hosts"});
    if (!args["rate"]) throw ConfigError(Where(index, "rate.rate"), "(missing)", "a tc rate like 256kbit");
    fault.rate = args["rate"].as<std::string>();
    const auto digits = fault.rate.find_first_not_of("0123456789");
    const std::string unit = digits == std::string::npos ? "" : fault.rate.substr(digits);
    if (digits == 0 || (unit != "bit" && unit != "kbit" && unit != "mbit")) {
      throw ConfigError(Where(index, "rate.rate"), "'" + fault.rate + "'", "an integer with bit, kbit or mbit");
    }
  } else if (name == "cut_domain") {
    fault.kind = FaultKind::kCutDomain;
    CheckKeys(args, Where(index, name), {"hosts", "domains"});
    if (!args["domains"]) throw ConfigError(Where(index, "cut_domain.domains"), "(missing)", "short_range and/or long_range");
    fault.domains = domains({});
  } else if (name == "kill") {
    fault.kind = FaultKind::kKill;
    CheckKeys(args, Where(index, name), {"hosts"});
    if (fault.hosts.empty()) throw ConfigError(Where(index, "kill.hosts"), "(missing)", "the agent hosts to kill");
  } else {
    fault.kind = FaultKind::kRestartWorld;
    CheckKeys(args, Where(index, name), {});
    fault.hosts = {"world"};
  }
  return fault;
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

std::string ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kPartition: return "partition";
    case FaultKind::kLoss: return "loss";
    case FaultKind::kBurstyLoss: return "bursty_loss";
    case FaultKind::kRate: return "rate";
    case FaultKind::kCutDomain: return "cut_domain";
    case FaultKind::kKill: return "kill";
    case FaultKind::kRestartWorld: return "restart_world";
  }
  return "?";
}

std::vector<std::string> DrillSpec::AgentHosts() const {
  std::vector<std::string> hosts;
  for (int i = 0; i < agents; ++i) hosts.push_back("a" + std::to_string(i));
  return hosts;
}

DrillSpec ParseDrill(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("drill", "(YAML error)", std::string("valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError("drill", "(not a map)", "a YAML map");
  CheckKeys(root, "", {"name", "description", "agents", "duration_s", "workload", "tick_ms",
                       "period_ms", "scenario", "faults"});
  DrillSpec spec;
  if (!root["name"]) throw ConfigError("name", "(missing)", "a drill name");
  spec.name = root["name"].as<std::string>();
  if (root["description"]) spec.description = root["description"].as<std::string>();
  if (root["agents"]) spec.agents = Get<int>(root["agents"], "agents", "an integer 2..32");
  if (spec.agents < 2 || spec.agents > 32) throw ConfigError("agents", std::to_string(spec.agents), "2..32");
  if (root["duration_s"]) spec.duration_s = Get<double>(root["duration_s"], "duration_s", "seconds > 0");
  if (spec.duration_s <= 0 || spec.duration_s > 3600) {
    throw ConfigError("duration_s", std::to_string(spec.duration_s), "(0, 3600]");
  }
  if (root["workload"]) spec.workload = root["workload"].as<std::string>();
  if (spec.workload != "probe" && spec.workload != "swarm") {
    throw ConfigError("workload", "'" + spec.workload + "'", "probe, swarm");
  }
  if (root["tick_ms"]) spec.tick_ms = Get<int>(root["tick_ms"], "tick_ms", "an integer 1..10000");
  if (spec.tick_ms < 1 || spec.tick_ms > 10000) throw ConfigError("tick_ms", std::to_string(spec.tick_ms), "1..10000");
  if (root["period_ms"]) spec.period_ms = Get<int>(root["period_ms"], "period_ms", "an integer 1..10000");
  if (spec.period_ms < 1 || spec.period_ms > 10000) throw ConfigError("period_ms", std::to_string(spec.period_ms), "1..10000");
  if (root["scenario"]) {
    spec.scenario = Get<std::map<std::string, std::string>>(root["scenario"], "scenario", "a map of scenario keys");
  }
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
  return spec;
}

DrillSpec LoadDrill(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError("drill", "'" + path + "'", "a readable drill file");
  std::stringstream text;
  text << file.rdbuf();
  return ParseDrill(text.str());
}

}  // namespace hexswarm::drill
