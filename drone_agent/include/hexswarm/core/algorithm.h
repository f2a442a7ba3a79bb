// The algorithm table: one row per coordination algorithm, the one home of
// what an algorithm is. The scenario loader parses names against a table,
// the command line's help lists it, the sweep takes its traits from it (which
// parameters to search, relative cost, studies) and DroneAgent makes its
// coordinator with the row's factory. Adding an algorithm is its coordinator
// files and one row (docs/ARCHITECTURE.md).
//
// The built-in rows are constants (algorithms.cc); a program may run with a
// table of its own (BuiltinAlgorithms() plus rows), passed to the loader.
#ifndef HEXSWARM_CORE_ALGORITHM_H_
#define HEXSWARM_CORE_ALGORITHM_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/core/grid.h"
#include "hexswarm/core/types.h"

namespace hexswarm {

class Coordinator;
struct AgentParams;

// What a row's factory is given to make one drone's coordinator.
struct CoordinatorContext {
  const Grid& grid;
  const AgentParams& params;
  DroneId id;
  int num_drones;
  std::uint64_t seed;
};

// The AgentParams flags an algorithm defines (ApplyAlgorithmDefaults).
struct AlgorithmDefaults {
  bool map_sharing;
  bool silent_while_exploring;
  bool weighted;
  bool endgame_bidding;
  bool decision_delay;
};

// Which of the searched parameters an algorithm reads: a sweep multiplies an
// algorithm's runs only by those.
struct ParamsRead {
  bool radius;
  bool alpha;
  bool beta;
};

struct AlgorithmSpec {
  const char* name;     // as the scenario names it: "whrnn-src"
  const char* summary;  // one line, for help and docs
  GridKind default_grid;
  AlgorithmDefaults defaults;
  ParamsRead reads;
  double relative_cost;  // of a run, against the RNN family's 1 (shard balancing)
  bool subarea_study;    // the sweep also reports its best set per subarea size
  std::unique_ptr<Coordinator> (*make_coordinator)(const CoordinatorContext& context);
};

// The built-in rows (algorithms.cc).
extern const AlgorithmSpec kPsoSpec;
extern const AlgorithmSpec kQrnnSpec;
extern const AlgorithmSpec kQrnnSrcSpec;
extern const AlgorithmSpec kHrnnSrcSpec;
extern const AlgorithmSpec kWhrnnSrcSpec;

// A row of a table, by value; compares by row.
class Algorithm {
 public:
  constexpr explicit Algorithm(const AlgorithmSpec* spec) : spec_(spec) {}
  const AlgorithmSpec& spec() const { return *spec_; }
  std::string name() const { return spec_->name; }
  friend constexpr bool operator==(Algorithm a, Algorithm b) { return a.spec_ == b.spec_; }
  friend constexpr bool operator!=(Algorithm a, Algorithm b) { return a.spec_ != b.spec_; }

  static const Algorithm kPso;
  static const Algorithm kQrnn;
  static const Algorithm kQrnnSrc;
  static const Algorithm kHrnnSrc;
  static const Algorithm kWhrnnSrc;

 private:
  const AlgorithmSpec* spec_;
};

inline constexpr Algorithm Algorithm::kPso{&kPsoSpec};
inline constexpr Algorithm Algorithm::kQrnn{&kQrnnSpec};
inline constexpr Algorithm Algorithm::kQrnnSrc{&kQrnnSrcSpec};
inline constexpr Algorithm Algorithm::kHrnnSrc{&kHrnnSrcSpec};
inline constexpr Algorithm Algorithm::kWhrnnSrc{&kWhrnnSrcSpec};

class AlgorithmTable {
 public:
  AlgorithmTable() = default;
  // Adds a row (its spec must outlive the table); throws ConfigError for a
  // name already in the table.
  AlgorithmTable& Add(const AlgorithmSpec& spec);
  const std::vector<Algorithm>& rows() const { return rows_; }
  // Throws ConfigError("algorithm", 'name', <the names>) for an unknown name.
  Algorithm Find(const std::string& name) const;
  bool Has(const std::string& name) const;
  // "pso, qrnn, qrnn-src, hrnn-src, whrnn-src"; with last = " or ", "... or whrnn-src".
  std::string Names(const char* last = ", ") const;

 private:
  std::vector<Algorithm> rows_;
};

// pso, qrnn, qrnn-src, hrnn-src, whrnn-src, in that order (made once,
// never changed).
const AlgorithmTable& BuiltinAlgorithms();

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_ALGORITHM_H_
