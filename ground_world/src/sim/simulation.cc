#include "hexswarm/sim/simulation.h"

namespace hexswarm {

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario),
      grid_(scenario.grid),
      zones_(grid_, scenario.agent.radius),
      planner_(grid_),
      board_(scenario.drones, grid_.num_subareas()),
      board_before_(board_) {
  world_ = std::make_unique<World>(grid_, scenario.obstacles, scenario.seed);
  Init(world_->PlaceDrones(scenario.drones, scenario.seed));
}

Simulation::Simulation(const Scenario& scenario, std::vector<char> obstacles,
                       std::vector<CellIndex> starts)
    : scenario_(scenario),
      grid_(scenario.grid),
      zones_(grid_, scenario.agent.radius),
      planner_(grid_),
      board_(static_cast<int>(starts.size()), grid_.num_subareas()),
      board_before_(board_) {
  world_ = std::make_unique<World>(grid_, std::move(obstacles));
  scenario_.drones = static_cast<int>(starts.size());
  Init(std::move(starts));
}

void Simulation::Init(std::vector<CellIndex> starts) {
  const int n = static_cast<int>(starts.size());
  max_steps_ = scenario_.max_steps > 0
                   ? scenario_.max_steps
                   : DefaultMaxSteps(world_->free_cells(), n);
  run_ = std::make_unique<WorldRun>(*world_, std::move(starts));
  links_ = std::make_unique<LinkFailures>(n, scenario_.mtbf, scenario_.mttr,
                                          scenario_.seed);
  agents_.reserve(static_cast<std::size_t>(n));
  for (DroneId d = 0; d < n; ++d) {
    agents_.emplace_back(grid_, scenario_.agent, d, n, scenario_.seed, &planner_);
    if (scenario_.mtbf <= 0) agents_.back().KeepNoHistory();  // no link ever fails
    endpoints_.push_back(bus_.CreateEndpoint());
    endpoints_.back()->SetNeighbourhood(zones_.NeighbourhoodOf(run_->position(d)));
    zone_.push_back(zones_.ZoneOf(run_->position(d)));
  }
  moves_.resize(static_cast<std::size_t>(n));
  deltas_in_.resize(static_cast<std::size_t>(n));
}

bool Simulation::StepOnce() {
  if (run_->Finished() || run_->step() >= max_steps_) return false;
  if (!started_) {
    started_ = true;
    for (RunObserver* o : observers_) o->OnStart(*world_, *run_, max_steps_);
  }
  const std::vector<char>& up = links_->Advance();
  const int n = run_->num_drones();
  if (tap_ != nullptr) {
    tick_.run_id = 1;  // the DDS world's default run id
    tick_.step = run_->step();
    tick_.sent.resize(static_cast<std::size_t>(n));
    for (DroneId d = 0; d < n && run_->step() == 0; ++d) tick_.sent[d] = SentCount{d, 0, 0, 0, 0, 0};
    tap_->OnTick(tick_);
  }
  const SharedIntents shared{&board_, &board_before_};
  for (DroneId d = 0; d < n; ++d) {
    InProcessTransport* ep = endpoints_[d];
    ep->TakeShared(&deltas_in_[d]);
    inbox_.clear();
    for (const auto& m : deltas_in_[d]) inbox_.deltas.push_back(m.get());
    if (!agents_[d].shares_intents()) {
      for (const Intent& i : intents_last_) {
        if (i.sender != d) inbox_.intents.push_back(&i);
      }
    }
    const std::int32_t zone = zones_.ZoneOf(run_->position(d));
    if (zone != zone_[d]) {
      ep->SetNeighbourhood(zones_.NeighbourhoodOf(run_->position(d)));
      zone_[d] = zone;
    }
    const Observation observation = run_->Observe(d, up[d] != 0);
    if (tap_ != nullptr) tap_->OnObservation(observation);
    StepOutput out = agents_[d].Act(observation, inbox_, &shared);
    if (out.delta) {
      ++traffic_.short_range_messages;
      traffic_.short_range_bytes += WireSize(*out.delta);
      ep->PublishMapDelta(*out.delta);
      if (tap_ != nullptr) tap_->OnMapDelta(zone_[d], *out.delta);
    }
    if (out.intent) {
      ++traffic_.long_range_messages;
      traffic_.long_range_bytes += WireSize(*out.intent);
      intents_sent_.push_back(*out.intent);
      if (tap_ != nullptr) tap_->OnIntent(*out.intent);
    }
    moves_[d] = out.move;
    if (tap_ != nullptr) TapMove(d, out);
  }
  run_->ApplyMoves(moves_);
  bus_.Deliver();
  board_before_ = board_;
  for (const Intent& i : intents_sent_) board_.Update(i);
  intents_last_.swap(intents_sent_);
  intents_sent_.clear();
  for (RunObserver* o : observers_) o->OnStep(*run_, up);
  return !run_->Finished() && run_->step() < max_steps_;
}

// The MoveReport an agent would send for this step (AgentNode::StepOnce),
// remembered for the next step's Tick.
void Simulation::TapMove(DroneId d, const StepOutput& out) {
  MoveReport report;
  report.move = out.move;
  report.sent = SentCount{d, zone_[d], 0, 0, 0, 0};
  if (out.delta) {
    report.sent.deltas = 1;
    report.sent.delta_sequence = out.delta->sequence;
    report.delta_bytes = static_cast<std::uint32_t>(WireSize(*out.delta));
  }
  if (out.intent) {
    report.sent.intents = 1;
    report.sent.intent_sequence = out.intent->sequence;
    report.intent_bytes = static_cast<std::uint32_t>(WireSize(*out.intent));
  }
  report.dropped = agents_[d].drops().total();
  tick_.sent[d] = report.sent;
  tap_->OnMove(report);
}

RunMetrics Simulation::Run() {
  while (StepOnce()) {
  }
  return Metrics();
}

RunMetrics Simulation::Metrics() const {
  RunMetrics m = Summarize(scenario_, max_steps_, *world_, *run_);
  m.traffic = traffic_;
  for (const DroneAgent& a : agents_) m.traffic.dropped_messages += a.drops().total();
  m.link_failures = links_->failures();
  m.link_down_steps = links_->down_steps();
  return m;
}

}  // namespace hexswarm
