#include "nearest_algorithm.h"

#include <memory>

#include "hexswarm/core/coordinator.h"

namespace hexswarm::testing {
namespace {

class NearestCoordinator final : public Coordinator {
 public:
  explicit NearestCoordinator(const Grid& grid) : grid_(&grid) {}

  Decision Decide(const CoordinationInput& in) override {
    CellIndex goal = kNoCell;
    in.planner->Bfs(*in.map, in.position, [&](CellIndex c, int) {
      if (!in.map->Open(c)) return true;
      goal = c;
      return false;
    });
    Decision d;
    if (goal == kNoCell) {
      d.next = in.position;
      return d;
    }
    d.next = in.planner->FirstStepTo(goal);
    d.target_cell = goal;
    d.target_subarea = target_ = grid_->SubareaOf(goal);
    since_ = in.step;
    return d;
  }
  void OnExploring(SubareaId subarea, Step step) override {
    target_ = subarea;
    since_ = step;
  }
  SubareaId target() const override { return target_; }
  Step since() const override { return since_; }

 private:
  const Grid* grid_;
  SubareaId target_ = kNoSubarea;
  Step since_ = 0;
};

std::unique_ptr<Coordinator> MakeNearest(const CoordinatorContext& c) {
  return std::make_unique<NearestCoordinator>(c.grid);
}

}  // namespace

const AlgorithmSpec kNearestSpec{
    "nearest", "the nearest open cell, alone (a test's algorithm)", GridKind::kSquare,
    {true, false, false, false, false}, {true, false, false}, 1.0, false, &MakeNearest};

AlgorithmTable AlgorithmsWithNearest() {
  AlgorithmTable table = BuiltinAlgorithms();
  table.Add(kNearestSpec);
  return table;
}

}  // namespace hexswarm::testing
