#include "hexswarm/scenario/scenario_fingerprint.h"

#include <map>
#include <utility>

#include "hexswarm/scenario/scenario_loader.h"

namespace hexswarm {
namespace {

std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a offset basis
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;  // FNV-1a prime
  }
  return h;
}

std::map<std::string, std::string> Entries(const std::string& text) {
  std::map<std::string, std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
    begin = end + 1;
  }
  return out;
}

}  // namespace

ScenarioFingerprint FingerprintOf(
    const std::vector<std::pair<std::string, std::string>>& entries) {
  std::map<std::string, std::string> sorted;
  for (const auto& [key, value] : entries) sorted[key] = value;
  ScenarioFingerprint f;
  for (const auto& [key, value] : sorted) {
    if (!f.text.empty()) f.text += '\n';
    f.text += key + "=" + value;
  }
  f.hash = Fnv1a(f.text);
  return f;
}

ScenarioFingerprint FingerprintOf(const Scenario& scenario) {
  return FingerprintOf(DescribeScenario(scenario));
}

std::vector<ScenarioDifference> DiffScenarios(const ScenarioFingerprint& ours,
                                              const ScenarioFingerprint& theirs) {
  const auto mine = Entries(ours.text);
  const auto other = Entries(theirs.text);
  std::map<std::string, ScenarioDifference> diff;
  for (const auto& [key, value] : mine) {
    const auto it = other.find(key);
    if (it == other.end()) {
      diff[key] = ScenarioDifference{key, kNoValue, value};
    } else if (it->second != value) {
      diff[key] = ScenarioDifference{key, it->second, value};
    }
  }
  for (const auto& [key, value] : other) {
    if (mine.count(key) == 0) diff[key] = ScenarioDifference{key, value, kNoValue};
  }
  std::vector<ScenarioDifference> out;
  for (auto& [key, d] : diff) out.push_back(std::move(d));
  return out;
}

std::string DescribeDifferences(const std::vector<ScenarioDifference>& differences,
                                const std::string& ours_name) {
  std::string out;
  for (const ScenarioDifference& d : differences) {
    if (!out.empty()) out += ", ";
    out += d.key + " " + d.theirs + " (" + ours_name + ": " + d.ours + ")";
  }
  return out;
}

}  // namespace hexswarm
