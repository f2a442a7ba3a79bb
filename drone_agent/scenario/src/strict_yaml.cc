#include "hexswarm/scenario/strict_yaml.h"

#include <set>
#include <vector>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

std::string Flow(const YAML::Node& n) {
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

void Walk(const YAML::Node& node, const std::string& what, const std::string& path,
          long* budget) {
  if (--*budget < 0) {
    throw ConfigError(what, "(more than " + std::to_string(kMaxYamlNodes) + " YAML nodes)",
                      "a smaller file (aliases count once per use)");
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      Walk(node[i], what, path + "[" + std::to_string(i) + "]", budget);
    }
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      throw ConfigError(path.empty() ? what : path, Flow(kv.first) + " (a key)",
                        "keys that are plain names, not lists or maps");
    }
    const std::string key = kv.first.Scalar();
    const std::string here = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second) {
      throw ConfigError(here, "(given twice)", "each key at most once");
    }
    Walk(kv.second, what, here, budget);
  }
}

}  // namespace

YAML::Node LoadStrictYaml(const std::string& text, const std::string& what,
                          const std::string& origin) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(what, origin, std::string("valid YAML: ") + e.what());
  }
  if (docs.size() > 1) {
    throw ConfigError(what, origin + " (" + std::to_string(docs.size()) + " YAML documents)",
                      "one YAML document (no second '---')");
  }
  YAML::Node root = docs.empty() ? YAML::Node() : docs.front();
  CheckStrictYaml(root, what, "");
  return root;
}

void CheckStrictYaml(const YAML::Node& node, const std::string& what, const std::string& path) {
  long budget = kMaxYamlNodes;
  Walk(node, what, path, &budget);
}

}  // namespace hexswarm
