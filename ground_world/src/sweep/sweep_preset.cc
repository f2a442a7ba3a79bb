#include "hexswarm/sweep/sweep_preset.h"

#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm::sweep {
namespace {

std::vector<std::uint64_t> Seeds(std::uint64_t first, int count) {
  std::vector<std::uint64_t> s;
  for (int i = 0; i < count; ++i) s.push_back(first + static_cast<std::uint64_t>(i));
  return s;
}

// Every algorithm at every drone count on one grid; the failure and subarea
// studies on it.
void AddDroneStudy(int side, const std::vector<int>& drones, SweepPreset* p) {
  for (int d : drones) {
    for (Algorithm a : p->algorithms.rows()) {
      CellSpec c;
      c.algorithm = a;
      c.drones = d;
      c.width = c.height = side;
      c.mtbf_study = true;
      c.subarea_study = a.spec().subarea_study;
      p->cells.push_back(c);
    }
  }
}

// The grid-size study's algorithms: the baseline and the paper's best.
std::vector<Algorithm> GridStudyAlgorithms(const SweepPreset& p) {
  return {p.algorithms.Find("pso"), p.algorithms.Find("whrnn-src")};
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

SweepPreset Tiny(const AlgorithmTable& algorithms) {
  SweepPreset p;
  p.algorithms = algorithms;
  p.name = "tiny";
  p.grid = {{4}, {5}, {2, 6}, {10}};
  AddDroneStudy(16, {4, 8}, &p);
  p.selection_seeds = Seeds(1, 2);
  p.heldout_seeds = Seeds(1001, 3);
  return p;
}

SweepPreset Quick(const AlgorithmTable& algorithms) {
  SweepPreset p;
  p.algorithms = algorithms;
  p.name = "quick";
  p.grid = {{5, 8}, {5, 15}, {2, 6, 10}, {10, 20}};
  AddDroneStudy(40, {10, 50}, &p);
  AddGridStudy({60}, 50, GridStudyAlgorithms(p), &p);
  p.selection_seeds = Seeds(1, 3);
  p.heldout_seeds = Seeds(1001, 8);
  return p;
}

SweepPreset Paper(const AlgorithmTable& algorithms) {
  SweepPreset p;
  p.algorithms = algorithms;
  p.name = "paper";
  p.grid = PaperGrid();
  AddDroneStudy(40, {5, 10, 25, 50, 100, 150, 200}, &p);
  AddGridStudy({60, 80, 100}, 50, GridStudyAlgorithms(p), &p);
  p.selection_seeds = Seeds(1, 5);
  p.heldout_seeds = Seeds(1001, 20);
  return p;
}

// The paper's design (every drone count on 40x40, the grid study at 50
// drones, 20 held-out environments) on a coarser parameter grid and 3
// selection environments (its wall time here: docs/PERFORMANCE.md, "Sweep").
SweepPreset Reduced(const AlgorithmTable& algorithms) {
  SweepPreset p = Paper(algorithms);
  p.name = "reduced";
  p.grid = {{4, 5, 8, 10}, {5, 10, 20}, {2, 6, 10}, {5, 20}};
  p.selection_seeds = Seeds(1, 3);
  return p;
}

// Every (algorithm, drones, grid) of Table 1. Not run here: see
// docs/PERFORMANCE.md for its estimated cost.
SweepPreset Full(const AlgorithmTable& algorithms) {
  SweepPreset p = Paper(algorithms);
  p.name = "full";
  p.cells.clear();
  AddDroneStudy(40, {5, 10, 25, 50, 100, 150, 200}, &p);
  for (int side : {60, 80, 100}) {
    for (int d : {5, 10, 25, 50, 100, 150, 200}) {
      AddGridStudy({side}, d, p.algorithms.rows(), &p);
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

std::vector<ParamSet> ParamSetsFor(Algorithm a, const ParamGrid& grid) {
  const auto opt = [](bool used, const std::vector<double>& v) {
    std::vector<std::optional<double>> out;
    if (!used) return std::vector<std::optional<double>>{std::nullopt};
    for (double x : v) out.emplace_back(x);
    return out;
  };
  const ParamsRead& reads = a.spec().reads;
  std::vector<ParamSet> sets;
  for (int k : grid.subareas) {
    for (const auto& r : opt(reads.radius, grid.radii)) {
      for (const auto& al : opt(reads.alpha, grid.alphas)) {
        for (const auto& b : opt(reads.beta, grid.betas)) {
          sets.push_back({k, r, al, b});
        }
      }
    }
  }
  return sets;
}

SweepPreset GetPreset(const std::string& name, const AlgorithmTable& algorithms) {
  if (name == "tiny") return Tiny(algorithms);
  if (name == "quick") return Quick(algorithms);
  if (name == "paper") return Paper(algorithms);
  if (name == "reduced") return Reduced(algorithms);
  if (name == "full") return Full(algorithms);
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
