#include "hexswarm/transport/qos_loader.h"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

// The largest domain id whose ports fit the RTPS port mapping of both vendors.
constexpr std::int64_t kMaxDomainId = 229;
constexpr std::int64_t kMaxDepth = 100000;
constexpr std::int64_t kMaxDurationMs = 24LL * 3600 * 1000;

std::string Join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "<missing>";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsMap()) return "<a map>";
  if (node.IsSequence()) return "<a list>";
  return "<null>";
}

// A map whose keys must all be in `allowed`, each given exactly once.
void CheckKeys(const YAML::Node& map, const std::string& where,
               const std::set<std::string>& allowed) {
  if (!map.IsMap()) throw ConfigError(where, Describe(map), "a map of " + Join(allowed));
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) {
      throw ConfigError(where + "." + key, "<unknown key>", Join(allowed));
    }
  }
  for (const auto& key : allowed) {
    if (!map[key].IsDefined()) throw ConfigError(where + "." + key, "<missing>", "a value");
  }
}

std::int64_t Integer(const YAML::Node& node, const std::string& key, std::int64_t lo,
                     std::int64_t hi) {
  const std::string allowed =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!node.IsScalar()) throw ConfigError(key, Describe(node), allowed);
  std::int64_t v = 0;
  try {
    std::size_t used = 0;
    v = std::stoll(node.Scalar(), &used);
    if (used != node.Scalar().size()) throw ConfigError(key, Describe(node), allowed);
  } catch (const std::logic_error&) {
    throw ConfigError(key, Describe(node), allowed);
  }
  if (v < lo || v > hi) throw ConfigError(key, Describe(node), allowed);
  return v;
}

std::string Text(const YAML::Node& node, const std::string& key, const std::string& allowed) {
  if (!node.IsScalar() || node.Scalar().empty()) throw ConfigError(key, Describe(node), allowed);
  return node.Scalar();
}

template <typename E>
E Enum(const YAML::Node& node, const std::string& key,
       const std::map<std::string, E>& values) {
  std::set<std::string> names;
  for (const auto& kv : values) names.insert(kv.first);
  if (node.IsScalar()) {
    const auto it = values.find(node.Scalar());
    if (it != values.end()) return it->second;
  }
  throw ConfigError(key, Describe(node), Join(names));
}

QosProfile ParseProfile(const YAML::Node& node, const std::string& where) {
  CheckKeys(node, where,
            {"reliability", "durability", "history", "depth", "deadline_ms", "lifespan_ms",
             "liveliness", "liveliness_lease_ms", "heartbeat_period_ms", "partition"});
  QosProfile p;
  p.reliability = Enum<Reliability>(node["reliability"], where + ".reliability",
                                    {{"best_effort", Reliability::kBestEffort},
                                     {"reliable", Reliability::kReliable}});
  p.durability = Enum<Durability>(node["durability"], where + ".durability",
                                  {{"volatile", Durability::kVolatile},
                                   {"transient_local", Durability::kTransientLocal}});
  p.history = Enum<HistoryKind>(node["history"], where + ".history",
                                {{"keep_last", HistoryKind::kKeepLast},
                                 {"keep_all", HistoryKind::kKeepAll}});
  p.depth = static_cast<std::int32_t>(Integer(node["depth"], where + ".depth", 1, kMaxDepth));
  p.deadline_ms = Integer(node["deadline_ms"], where + ".deadline_ms", 0, kMaxDurationMs);
  p.lifespan_ms = Integer(node["lifespan_ms"], where + ".lifespan_ms", 0, kMaxDurationMs);
  p.liveliness = Enum<LivelinessKind>(
      node["liveliness"], where + ".liveliness",
      {{"automatic", LivelinessKind::kAutomatic},
       {"manual_by_participant", LivelinessKind::kManualByParticipant},
       {"manual_by_topic", LivelinessKind::kManualByTopic}});
  p.liveliness_lease_ms =
      Integer(node["liveliness_lease_ms"], where + ".liveliness_lease_ms", 0, kMaxDurationMs);
  p.heartbeat_period_ms =
      Integer(node["heartbeat_period_ms"], where + ".heartbeat_period_ms", 1, 60000);
  p.partition = Enum<PartitionRule>(node["partition"], where + ".partition",
                                    {{"zone", PartitionRule::kZone},
                                     {"global", PartitionRule::kGlobal}});
  return p;
}

QosProfileSet ParseRoot(const YAML::Node& root) {
  CheckKeys(root, "qos", {"version", "domains", "partitions", "profiles"});
  Integer(root["version"], "qos.version", 1, 1);

  QosProfileSet set;
  const YAML::Node domains = root["domains"];
  CheckKeys(domains, "qos.domains", {"short_range", "long_range", "control"});
  set.domains.short_range = static_cast<std::int32_t>(
      Integer(domains["short_range"], "qos.domains.short_range", 0, kMaxDomainId));
  set.domains.long_range = static_cast<std::int32_t>(
      Integer(domains["long_range"], "qos.domains.long_range", 0, kMaxDomainId));
  set.domains.control = static_cast<std::int32_t>(
      Integer(domains["control"], "qos.domains.control", 0, kMaxDomainId));
  if (set.domains.long_range == set.domains.short_range) {
    throw ConfigError("qos.domains.long_range", std::to_string(set.domains.long_range),
                      "a domain id other than short_range's");
  }

  const YAML::Node partitions = root["partitions"];
  CheckKeys(partitions, "qos.partitions", {"zone_prefix", "global"});
  set.partitions.zone_prefix =
      Text(partitions["zone_prefix"], "qos.partitions.zone_prefix", "a non-empty string");
  set.partitions.global =
      Text(partitions["global"], "qos.partitions.global", "a non-empty string");

  const YAML::Node profiles = root["profiles"];
  CheckKeys(profiles, "qos.profiles",
            {"map_delta", "intent", "tick", "observation", "move", "heartbeat"});
  set.map_delta = ParseProfile(profiles["map_delta"], "qos.profiles.map_delta");
  set.intent = ParseProfile(profiles["intent"], "qos.profiles.intent");
  set.tick = ParseProfile(profiles["tick"], "qos.profiles.tick");
  set.observation = ParseProfile(profiles["observation"], "qos.profiles.observation");
  set.move = ParseProfile(profiles["move"], "qos.profiles.move");
  set.heartbeat = ParseProfile(profiles["heartbeat"], "qos.profiles.heartbeat");
  if (set.map_delta.partition != PartitionRule::kZone) {
    throw ConfigError("qos.profiles.map_delta.partition", "'global'",
                      "zone (short range is one partition per zone)");
  }
  const std::pair<const char*, const QosProfile*> global_only[] = {
      {"intent", &set.intent}, {"tick", &set.tick}, {"observation", &set.observation},
      {"move", &set.move},     {"heartbeat", &set.heartbeat}};
  for (const auto& [name, profile] : global_only) {
    if (profile->partition != PartitionRule::kGlobal) {
      throw ConfigError(std::string("qos.profiles.") + name + ".partition", "'zone'",
                        "global (only map_delta follows the zones)");
    }
  }
  return set;
}

}  // namespace

std::string ZonePartition(const PartitionNames& names, std::int32_t zone) {
  return names.zone_prefix + std::to_string(zone);
}

QosProfileSet ParseQosProfiles(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("qos", "<unparsable YAML: " + std::string(e.what()) + ">",
                      "a YAML map");
  }
  return ParseRoot(root);
}

QosProfileSet LoadQosProfiles(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("qos file", path, "a readable YAML file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseQosProfiles(text.str());
}

}  // namespace hexswarm
