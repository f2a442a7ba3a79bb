#include "hexswarm/scenario/scenario_loader.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/input_file.h"
#include "hexswarm/scenario/scenario_limits.h"
#include "hexswarm/scenario/strict_yaml.h"

namespace hexswarm {
namespace {

const std::set<std::string>& TopKeys() {
  static const auto* keys = new std::set<std::string>{
      "algorithm", "grid",     "width",          "height",      "subarea",
      "drones",    "obstacles", "radius",        "relay",       "alpha",
      "beta",      "mtbf",     "mttr",           "seed",        "max_steps",
      "endgame_factor", "map_sharing", "silent_while_exploring", "weighted",
      "endgame_bidding",
      "decision_delay", "pso"};
  return *keys;
}

const std::set<std::string>& PsoKeys() {
  static const auto* keys = new std::set<std::string>{
      "inertia", "cognitive", "social", "max_speed", "cone_degrees"};
  return *keys;
}

std::string Show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

template <typename T>
T As(const YAML::Node& n, const std::string& key, const std::string& allowed) {
  if (!n.IsScalar()) throw ConfigError(key, Show(n), allowed);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(key, Show(n), allowed);
  }
}

int Int(const YAML::Node& n, const std::string& key, long long lo, long long hi) {
  const std::string allowed =
      "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  const auto v = As<long long>(n, key, allowed);
  if (v < lo || v > hi) throw ConfigError(key, Show(n), allowed);
  return static_cast<int>(v);
}

double Real(const YAML::Node& n, const std::string& key, double lo, double hi,
            bool hi_open, const std::string& allowed) {
  const auto v = As<double>(n, key, allowed);
  if (!std::isfinite(v) || v < lo || (hi_open ? v >= hi : v > hi)) {
    throw ConfigError(key, Show(n), allowed);
  }
  return v;
}

// Every real key is bounded, so that no product of them overflows.
double NonNegative(const YAML::Node& n, const std::string& key, double hi) {
  std::ostringstream allowed;
  allowed << "a number from 0 to " << hi;
  return Real(n, key, 0.0, hi, false, allowed.str());
}

bool Bool(const YAML::Node& n, const std::string& key) {
  return As<bool>(n, key, "true or false");
}

int Subarea(const YAML::Node& n) {
  const std::string allowed = "a side k from 1 to 1000, written k or kxk";
  if (!n.IsScalar()) throw ConfigError("subarea", Show(n), allowed);
  std::string text = n.Scalar();
  const auto x = text.find_first_of("xX");
  if (x != std::string::npos) {
    if (text.substr(0, x) != text.substr(x + 1)) {
      throw ConfigError("subarea", Show(n), allowed + " (square subareas only)");
    }
    text = text.substr(0, x);
  }
  return Int(YAML::Node(text), "subarea", 1, 1000);
}

std::string Num(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

YAML::Node ParseText(const std::string& text, const std::string& origin) {
  YAML::Node root = LoadStrictYaml(text, "(scenario)", origin);
  if (root.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw ConfigError("(scenario)", origin, "a YAML mapping of key: value");
  }
  return root;
}

void ApplyOverrides(YAML::Node* root, const Overrides& overrides) {
  for (const auto& [key, text] : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception&) {
      value = YAML::Node(text);
    }
    if (!value.IsScalar()) value = YAML::Node(text);
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
      (*root)[key] = value;
      continue;
    }
    YAML::Node parent = (*root)[key.substr(0, dot)];
    if (parent.IsDefined() && !parent.IsNull() && !parent.IsMap()) {
      throw ConfigError(key, "'" + text + "'",
                        "a key of a map; '" + key.substr(0, dot) + "' is not one");
    }
    parent[key.substr(dot + 1)] = value;
  }
}

void CheckTopKeys(const YAML::Node& root) {
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (!TopKeys().count(key)) {
      std::string all;
      for (const auto& k : TopKeys()) all += (all.empty() ? "" : ", ") + k;
      throw ConfigError(key, Show(kv.second), "no such key; known keys: " + all);
    }
  }
}

// The grid, the world and the run: grid, size, subareas, drones, obstacles,
// failures, seed and step limit.
void ReadWorldKeys(const YAML::Node& root, Scenario* s) {
  s->grid.kind = DefaultGrid(s->agent.algorithm);
  if (const auto n = root["grid"]) {
    const auto g = As<std::string>(n, "grid", "square or hex");
    if (g == "square") {
      s->grid.kind = GridKind::kSquare;
    } else if (g == "hex") {
      s->grid.kind = GridKind::kHex;
    } else {
      throw ConfigError("grid", Show(n), "square or hex");
    }
  }
  if (const auto n = root["width"]) s->grid.width = Int(n, "width", 1, kMaxGridSide);
  if (const auto n = root["height"]) s->grid.height = Int(n, "height", 1, kMaxGridSide);
  CheckGridCells(s->grid.width, s->grid.height);
  if (const auto n = root["subarea"]) s->grid.subarea = Subarea(n);
  if (const auto n = root["drones"]) s->drones = Int(n, "drones", 1, kMaxDrones);
  if (const auto n = root["obstacles"]) {
    s->obstacles = Real(n, "obstacles", 0.0, 1.0, true, "a fraction in [0, 1)");
  }
  if (const auto n = root["mtbf"]) s->mtbf = NonNegative(n, "mtbf", kMaxSteps);
  if (const auto n = root["mttr"]) {
    s->mttr = Real(n, "mttr", 1.0, kMaxSteps, false, "a number of steps from 1 to 1e9");
  }
  if (const auto n = root["seed"]) {
    s->seed = As<std::uint64_t>(n, "seed", "an integer from 0 to 2^64-1");
  }
  if (const auto n = root["max_steps"]) {
    s->max_steps = Int(n, "max_steps", 0, static_cast<long long>(kMaxSteps));
  }
}

// What each drone does: its radius, weights and switches.
void ReadAgentKeys(const YAML::Node& root, AgentParams* a) {
  if (const auto n = root["radius"]) a->radius = NonNegative(n, "radius", kMaxRadius);
  if (const auto n = root["relay"]) a->relay = Bool(n, "relay");
  if (const auto n = root["alpha"]) a->alpha = NonNegative(n, "alpha", kMaxWeight);
  if (const auto n = root["beta"]) a->beta = NonNegative(n, "beta", kMaxWeight);
  if (const auto n = root["endgame_factor"]) {
    a->endgame_factor = NonNegative(n, "endgame_factor", kMaxWeight);
  }
  if (const auto n = root["map_sharing"]) a->map_sharing = Bool(n, "map_sharing");
  if (const auto n = root["silent_while_exploring"]) {
    a->silent_while_exploring = Bool(n, "silent_while_exploring");
  }
  if (const auto n = root["weighted"]) a->weighted = Bool(n, "weighted");
  if (const auto n = root["endgame_bidding"]) a->endgame_bidding = Bool(n, "endgame_bidding");
  if (const auto n = root["decision_delay"]) a->decision_delay = Bool(n, "decision_delay");
}

// pso: the PSO constants.
void ReadPsoKeys(const YAML::Node& pso, PsoParams* p) {
  if (!pso.IsMap()) throw ConfigError("pso", Show(pso), "a mapping of PSO constants");
  for (const auto& kv : pso) {
    const std::string key = kv.first.Scalar();
    if (!PsoKeys().count(key)) {
      throw ConfigError("pso." + key, Show(kv.second),
                        "no such key; known: inertia, cognitive, social, "
                        "max_speed, cone_degrees");
    }
  }
  if (const auto n = pso["inertia"]) p->inertia = NonNegative(n, "pso.inertia", kMaxPsoConstant);
  if (const auto n = pso["cognitive"]) p->cognitive = NonNegative(n, "pso.cognitive", kMaxPsoConstant);
  if (const auto n = pso["social"]) p->social = NonNegative(n, "pso.social", kMaxPsoConstant);
  if (const auto n = pso["max_speed"]) {
    const std::string allowed = "a number > 0, at most " + Num(kMaxRadius);
    p->max_speed = Real(n, "pso.max_speed", 0.0, kMaxRadius, false, allowed);
    if (p->max_speed == 0.0) throw ConfigError("pso.max_speed", Show(n), allowed);
  }
  if (const auto n = pso["cone_degrees"]) {
    p->cone_degrees = Real(n, "pso.cone_degrees", 0.0, 180.0, false, "an angle in (0, 180]");
    if (p->cone_degrees == 0.0) {
      throw ConfigError("pso.cone_degrees", Show(n), "an angle in (0, 180]");
    }
  }
}

Scenario Build(const YAML::Node& root, const AlgorithmTable& algorithms) {
  CheckTopKeys(root);
  Scenario s;
  if (root["algorithm"]) {
    s.agent.algorithm =
        algorithms.Find(As<std::string>(root["algorithm"], "algorithm", algorithms.Names()));
  }
  ApplyAlgorithmDefaults(&s.agent);
  ReadWorldKeys(root, &s);
  ReadAgentKeys(root, &s.agent);
  if (const auto pso = root["pso"]) ReadPsoKeys(pso, &s.agent.pso);
  return s;
}

}  // namespace

Scenario LoadScenarioFromText(const std::string& yaml_text, const Overrides& overrides,
                              const AlgorithmTable& algorithms) {
  YAML::Node root = ParseText(yaml_text, "(text)");
  ApplyOverrides(&root, overrides);
  return Build(root, algorithms);
}

Scenario LoadScenario(const std::string& yaml_path, const Overrides& overrides,
                      const AlgorithmTable& algorithms) {
  if (yaml_path.empty()) return LoadScenarioFromText("", overrides, algorithms);
  YAML::Node root = ParseText(ReadInputFile(yaml_path, "config"), "'" + yaml_path + "'");
  ApplyOverrides(&root, overrides);
  return Build(root, algorithms);
}

std::vector<std::pair<std::string, std::string>> DescribeScenario(const Scenario& s) {
  const auto b = [](bool v) { return std::string(v ? "true" : "false"); };
  const auto& a = s.agent;
  return {
      {"algorithm", ToString(a.algorithm)},
      {"grid", ToString(s.grid.kind)},
      {"width", std::to_string(s.grid.width)},
      {"height", std::to_string(s.grid.height)},
      {"subarea", std::to_string(s.grid.subarea)},
      {"drones", std::to_string(s.drones)},
      {"obstacles", Num(s.obstacles)},
      {"radius", Num(a.radius)},
      {"relay", b(a.relay)},
      {"alpha", Num(a.alpha)},
      {"beta", Num(a.beta)},
      {"mtbf", Num(s.mtbf)},
      {"mttr", Num(s.mttr)},
      {"seed", std::to_string(s.seed)},
      {"max_steps", std::to_string(s.max_steps)},
      {"endgame_factor", Num(a.endgame_factor)},
      {"map_sharing", b(a.map_sharing)},
      {"silent_while_exploring", b(a.silent_while_exploring)},
      {"weighted", b(a.weighted)},
      {"endgame_bidding", b(a.endgame_bidding)},
      {"decision_delay", b(a.decision_delay)},
      {"pso.inertia", Num(a.pso.inertia)},
      {"pso.cognitive", Num(a.pso.cognitive)},
      {"pso.social", Num(a.pso.social)},
      {"pso.max_speed", Num(a.pso.max_speed)},
      {"pso.cone_degrees", Num(a.pso.cone_degrees)},
  };
}

}  // namespace hexswarm
