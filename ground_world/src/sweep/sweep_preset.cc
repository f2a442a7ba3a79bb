#include "hexswarm/sweep/sweep_preset.h"

#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm::sweep {
namespace {

const std::vector<Algorithm>& AllAlgorithms() {
  static const auto* all = new std::vector<Algorithm>{
      Algorithm::kPso, Algorithm::kQrnn, Algorithm::kQrnnSrc, Algorithm::kHrnnSrc,
      Algorithm::kWhrnnSrc};
  return *all;
}

std::vector<std::uint64_t> Seeds(std::uint64_t first, int count) {
  std::vector<std::uint64_t> s;
  for (int i = 0; i < count; ++i) s.push_back(first + static_cast<std::uint64_t>(i));
  return s;
}

// Every algorithm at every drone count on one grid; the failure and subarea
// studies on it.
void AddDroneStudy(int side, const std::vector<int>& drones, SweepPreset* p) {
  for (int d : drones) {
    for (Algorithm a : AllAlgorithms()) {
      CellSpec c;
      c.algorithm = a;
      c.drones = d;
      c.width = c.height = side;
      c.mtbf_study = true;
      c.subarea_study = a == Algorithm::kQrnnSrc || a == Algorithm::kHrnnSrc;
      p->cells.push_back(c);
    }
  }
}

// The grid-size study (Fig. 8): the given algorithms at one drone count.
void AddGridStudy(const std::vector<int>& sides, int drones,
                  const std::vector<Algorithm>& algorithms, SweepPreset* p) {
  for (int side : sides) {
    for (Algorithm a : algorithms) {
      CellSpec c;
      c.algorithm = a;
      c.drones = drones;
      c.width = c.height = side;
      p->cells.push_back(c);
    }
  }
}

// Table 1 of the paper; alpha 2..10 in steps of 2; beta 5..40 doubling.
ParamGrid PaperGrid() {
  return {{4, 5, 8, 10}, {5, 10, 15, 20}, {2, 4, 6, 8, 10}, {5, 10, 20, 40}};
}

SweepPreset Tiny() {
  SweepPreset p;
  p.name = "tiny";
  p.grid = {{4}, {5}, {2, 6}, {10}};
  AddDroneStudy(16, {4, 8}, &p);
  p.selection_seeds = Seeds(1, 2);
  p.heldout_seeds = Seeds(1001, 3);
  return p;
}

SweepPreset Quick() {
  SweepPreset p;
  p.name = "quick";
  p.grid = {{5, 8}, {5, 15}, {2, 6, 10}, {10, 20}};
  AddDroneStudy(40, {10, 50}, &p);
  AddGridStudy({60}, 50, {Algorithm::kPso, Algorithm::kWhrnnSrc}, &p);
  p.selection_seeds = Seeds(1, 3);
  p.heldout_seeds = Seeds(1001, 8);
  return p;
}

SweepPreset Paper() {
  SweepPreset p;
  p.name = "paper";
  p.grid = PaperGrid();
  AddDroneStudy(40, {5, 10, 25, 50, 100, 150, 200}, &p);
  AddGridStudy({60, 80, 100}, 50, {Algorithm::kPso, Algorithm::kWhrnnSrc}, &p);
  p.selection_seeds = Seeds(1, 5);
  p.heldout_seeds = Seeds(1001, 20);
  return p;
}

// The paper's design (every drone count on 40x40, the grid study at 50
// drones, 20 held-out environments) on a coarser parameter grid and 3
// selection environments (its wall time here: docs/PERFORMANCE.md, "Sweep").
SweepPreset Reduced() {
  SweepPreset p = Paper();
  p.name = "reduced";
  p.grid = {{4, 5, 8, 10}, {5, 10, 20}, {2, 6, 10}, {5, 20}};
  p.selection_seeds = Seeds(1, 3);
  return p;
}

// Every (algorithm, drones, grid) of Table 1. Not run here: see
// docs/PERFORMANCE.md for its estimated cost.
SweepPreset Full() {
  SweepPreset p = Paper();
  p.name = "full";
  p.cells.clear();
  AddDroneStudy(40, {5, 10, 25, 50, 100, 150, 200}, &p);
  for (int side : {60, 80, 100}) {
    for (int d : {5, 10, 25, 50, 100, 150, 200}) {
      AddGridStudy({side}, d, AllAlgorithms(), &p);
    }
  }
  return p;
}

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

bool UsesRadius(Algorithm a) { return a != Algorithm::kQrnn; }
bool UsesAlpha(Algorithm a) { return a != Algorithm::kPso; }
bool UsesBeta(Algorithm a) { return a == Algorithm::kWhrnnSrc; }

std::vector<ParamSet> ParamSetsFor(Algorithm a, const ParamGrid& grid) {
  const auto opt = [](bool used, const std::vector<double>& v) {
    std::vector<std::optional<double>> out;
    if (!used) return std::vector<std::optional<double>>{std::nullopt};
    for (double x : v) out.emplace_back(x);
    return out;
  };
  std::vector<ParamSet> sets;
  for (int k : grid.subareas) {
    for (const auto& r : opt(UsesRadius(a), grid.radii)) {
      for (const auto& al : opt(UsesAlpha(a), grid.alphas)) {
        for (const auto& b : opt(UsesBeta(a), grid.betas)) {
          sets.push_back({k, r, al, b});
        }
      }
    }
  }
  return sets;
}

SweepPreset GetPreset(const std::string& name) {
  if (name == "tiny") return Tiny();
  if (name == "quick") return Quick();
  if (name == "paper") return Paper();
  if (name == "reduced") return Reduced();
  if (name == "full") return Full();
  throw ConfigError("preset", "'" + name + "'", "tiny, quick, reduced, paper or full");
}

std::vector<std::string> PresetNames() { return {"tiny", "quick", "reduced", "paper", "full"}; }

std::string CellName(const CellSpec& c) {
  return ToString(c.algorithm) + "/d" + std::to_string(c.drones) + "/" +
         std::to_string(c.width) + "x" + std::to_string(c.height);
}

std::string DescribeParams(const ParamSet& p) {
  std::string s = "k" + std::to_string(p.subarea);
  if (p.radius) s += " r" + Num(*p.radius);
  if (p.alpha) s += " a" + Num(*p.alpha);
  if (p.beta) s += " b" + Num(*p.beta);
  return s;
}

}  // namespace hexswarm::sweep
