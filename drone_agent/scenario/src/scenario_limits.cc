#include "hexswarm/scenario/scenario_limits.h"

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

constexpr std::uint64_t kMiB = 1ull << 20;

std::string MiB(std::uint64_t bytes) { return std::to_string((bytes + kMiB - 1) / kMiB) + " MiB"; }

}  // namespace

void CheckGridCells(int width, int height) {
  const long long cells = static_cast<long long>(width) * height;
  if (cells > kMaxGridCells) {
    throw ConfigError("width", "'" + std::to_string(width) + "' x height '" +
                                   std::to_string(height) + "' = " + std::to_string(cells) +
                                   " cells",
                      "width x height at most " + std::to_string(kMaxGridCells) +
                          " cells (e.g. 1024 x 1024)");
  }
}

std::uint64_t EstimateBytes(const MemoryNeed& need) {
  const auto u = [](long long v) { return static_cast<std::uint64_t>(v < 0 ? 0 : v); };
  const std::uint64_t cells = u(need.cells);
  const std::uint64_t drones = u(need.drones);
  // Bounded inputs (cells <= 2^20, drones <= 10^5, copies small) keep this
  // far from overflowing 64 bits.
  const std::uint64_t one = cells * 128 + drones * cells * 16 + drones * kMiB +
                            u(need.participants) * 24 * kMiB;
  return 64 * kMiB + u(need.copies) * one;
}

void CheckMemory(const MemoryNeed& need, std::uint64_t available_bytes, const std::string& key,
                 const std::string& value) {
  if (available_bytes == 0) return;
  const std::uint64_t bytes = EstimateBytes(need);
  if (bytes <= available_bytes) return;
  throw ConfigError(key, value,
                    "a run that fits this machine's memory: about " + MiB(bytes) + " needed (" +
                        std::to_string(need.cells) + " cells, " + std::to_string(need.drones) +
                        " drones' maps" +
                        (need.participants > 0
                             ? ", " + std::to_string(need.participants) + " DDS participants"
                             : std::string()) +
                        (need.copies > 1 ? ", " + std::to_string(need.copies) + " at once"
                                         : std::string()) +
                        "), " + MiB(available_bytes) + " available");
}

void CheckScenarioMemory(const Scenario& scenario, long long drones_here,
                         long long participants, std::uint64_t available_bytes,
                         long long copies) {
  MemoryNeed need;
  need.cells = static_cast<long long>(scenario.grid.width) * scenario.grid.height;
  need.drones = drones_here;
  need.participants = participants;
  need.copies = copies;
  CheckMemory(need, available_bytes, "drones",
              "'" + std::to_string(scenario.drones) + "' on a " +
                  std::to_string(scenario.grid.width) + "x" +
                  std::to_string(scenario.grid.height) + " grid");
}

}  // namespace hexswarm
