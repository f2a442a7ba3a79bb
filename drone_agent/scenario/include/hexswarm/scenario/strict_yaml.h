// YAML as our input files are written: one document whose mapping keys are
// plain scalars, each at most once. yaml-cpp alone ignores a second document
// and keeps the first of two equal keys without a word; this refuses both,
// and a key that is a sequence or a map. Errors are ConfigError naming the
// file's key (`what`, e.g. "config" or "drill") or the offending key's path.
#ifndef HEXSWARM_SCENARIO_STRICT_YAML_H_
#define HEXSWARM_SCENARIO_STRICT_YAML_H_

#include <string>

#include <yaml-cpp/yaml.h>

namespace hexswarm {

// The most nodes one file may hold, counting each use of an alias (so that
// aliases of aliases cannot make a small file expand without bound).
inline constexpr long kMaxYamlNodes = 1'000'000;

// The one document of `text` (a Null node when there is none). `origin`
// names the text in messages (e.g. "'drill.yaml'").
YAML::Node LoadStrictYaml(const std::string& text, const std::string& what,
                          const std::string& origin);

// Checks one node as LoadStrictYaml does (plain, unique keys), for YAML built
// elsewhere; `path` prefixes the keys named in errors ("" at the top).
void CheckStrictYaml(const YAML::Node& node, const std::string& what, const std::string& path);

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_STRICT_YAML_H_
