// Which scenario a process runs, in a form that travels: the canonical text
// of every scenario key (the loader's keys and values, DescribeScenario,
// sorted by key, one "key=value" per line) and its 64-bit hash (FNV-1a of
// the text). Equal scenarios have equal fingerprints whatever order their
// keys came in. An agent's heartbeat carries its fingerprint; the world
// compares the hash with its own and, when they differ, names the keys whose
// values differ (DiffScenarios, DescribeDifferences).
#ifndef HEXSWARM_SCENARIO_SCENARIO_FINGERPRINT_H_
#define HEXSWARM_SCENARIO_SCENARIO_FINGERPRINT_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/scenario/scenario.h"

namespace hexswarm {

struct ScenarioFingerprint {
  std::uint64_t hash = 0;
  std::string text;  // "key=value" lines, sorted by key
};

// Keys hold no '=' and no newline, values no newline (the loader's do not).
// A key given twice keeps its last value.
ScenarioFingerprint FingerprintOf(const std::vector<std::pair<std::string, std::string>>& entries);
ScenarioFingerprint FingerprintOf(const Scenario& scenario);

// Equal hashes: the same scenario.
inline bool SameScenario(const ScenarioFingerprint& a, const ScenarioFingerprint& b) {
  return a.hash == b.hash;
}

struct ScenarioDifference {
  std::string key;
  std::string theirs;  // kNoValue when their text lacks the key
  std::string ours;    // kNoValue when our text lacks it
  friend bool operator==(const ScenarioDifference& a, const ScenarioDifference& b) {
    return a.key == b.key && a.theirs == b.theirs && a.ours == b.ours;
  }
};

// What a difference shows for a key that one side lacks.
inline constexpr char kNoValue[] = "(none)";

// The keys whose values differ between the two texts (a key on one side
// only included), sorted by key. Lines without '=' are ignored.
std::vector<ScenarioDifference> DiffScenarios(const ScenarioFingerprint& ours,
                                              const ScenarioFingerprint& theirs);

// "seed 5 (world: 3), width 20 (world: 16)": their value of each key, then
// ours after `ours_name`.
std::string DescribeDifferences(const std::vector<ScenarioDifference>& differences,
                                const std::string& ours_name);

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_SCENARIO_FINGERPRINT_H_
