#include "hexswarm/scenario/strict_yaml.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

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


// Where each document starts, and nothing else.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> starts;
};

// How many documents `text` holds, counting at most 2. yaml-cpp 0.7's
// LoadAll never ends (and grows without bound) on a ',' outside a flow
// collection (",", "{a: 1},"): its parser reports an empty document there
// without consuming the token, so a document starting where the previous one
// did is that error.
int CountDocuments(const std::string& text, const std::string& what, const std::string& origin) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts handler;
  for (int call = 0; call < 3 && parser.HandleNextDocument(handler); ++call) {
    const auto& s = handler.starts;
    if (s.size() >= 2 && s[s.size() - 1].pos == s[s.size() - 2].pos) {
      const YAML::Mark& m = s.back();
      throw ConfigError(what, origin, "valid YAML: yaml-cpp: error at line " +
                                          std::to_string(m.line + 1) + ", column " +
                                          std::to_string(m.column + 1) +
                                          ": ',' outside a flow collection");
    }
  }
  return static_cast<int>(std::min<std::size_t>(handler.starts.size(), 2));
}

}  // namespace

YAML::Node LoadStrictYaml(const std::string& text, const std::string& what,
                          const std::string& origin) {
  // Not YAML::LoadAll, which can loop forever (CountDocuments).
  YAML::Node root;
  try {
    if (CountDocuments(text, what, origin) > 1) {
      throw ConfigError(what, origin + " (2 YAML documents or more)",
                        "one YAML document (no second '---')");
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(what, origin, std::string("valid YAML: ") + e.what());
  }
  CheckStrictYaml(root, what, "");
  return root;
}

void CheckStrictYaml(const YAML::Node& node, const std::string& what, const std::string& path) {
  long budget = kMaxYamlNodes;
  Walk(node, what, path, &budget);
}

}  // namespace hexswarm
