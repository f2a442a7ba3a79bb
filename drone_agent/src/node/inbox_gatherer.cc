#include "hexswarm/node/inbox_gatherer.h"

#include <algorithm>
#include <utility>

namespace hexswarm {

void InboxGatherer::Begin(const Tick& tick, const Neighbourhood& hood) {
  prev_ = tick.step - 1;
  known_.clear();
  expect_deltas_.clear();
  expect_intents_.clear();
  for (const SentCount& s : tick.sent) {
    if (s.drone < 0 || s.drone == self_) continue;
    if (static_cast<std::size_t>(s.drone) >= known_.size()) known_.resize(s.drone + 1);
    const bool audible = std::find(hood.listen_zones.begin(), hood.listen_zones.end(),
                                   s.zone) != hood.listen_zones.end();
    known_[s.drone] = Known{true, audible};
    if (s.deltas > 0 && audible) expect_deltas_.push_back({s.drone, s.delta_sequence, false});
    if (s.intents > 0) expect_intents_.push_back({s.drone, s.intent_sequence, false});
  }
  missing_ = static_cast<int>(expect_deltas_.size() + expect_intents_.size());
  deltas_.clear();
  intents_.clear();
  AddDeltas(std::exchange(next_deltas_, {}));
  AddIntents(std::exchange(next_intents_, {}));
}

bool InboxGatherer::Audible(DroneId sender) const {
  if (sender < 0 || static_cast<std::size_t>(sender) >= known_.size()) return true;
  const Known& k = known_[sender];
  return !k.listed || k.audible;  // unknown ids go on to be refused and counted
}

template <typename M>
void InboxGatherer::Add(std::vector<M> messages, std::vector<M>* accepted,
                        std::vector<M>* next, std::vector<Expect>* expect, bool is_delta) {
  for (M& m : messages) {
    if (m.step > prev_ + 1) {
      ++(lockstep_ ? bad_step_ : discarded_);
      continue;
    }
    if (m.step == prev_ + 1) {
      next->push_back(std::move(m));
      continue;
    }
    if (m.step < prev_ || (is_delta && !Audible(m.sender)) ||
        std::find(accepted->begin(), accepted->end(), m) != accepted->end()) {
      ++discarded_;
      continue;
    }
    for (Expect& e : *expect) {
      if (!e.arrived && e.sender == m.sender && e.sequence == m.sequence) {
        e.arrived = true;
        --missing_;
      }
    }
    accepted->push_back(std::move(m));
  }
}

void InboxGatherer::AddDeltas(std::vector<MapDelta> deltas) {
  Add(std::move(deltas), &deltas_, &next_deltas_, &expect_deltas_, true);
}

void InboxGatherer::AddIntents(std::vector<Intent> intents) {
  Add(std::move(intents), &intents_, &next_intents_, &expect_intents_, false);
}

std::string InboxGatherer::Missing() const {
  std::string out;
  const auto list = [&out](const char* kind, const std::vector<Expect>& expect) {
    for (const Expect& e : expect) {
      if (e.arrived) continue;
      if (!out.empty()) out += ' ';
      out += std::string(kind) + ' ' + std::to_string(e.sender) + '#' +
             std::to_string(e.sequence);
    }
  };
  list("delta", expect_deltas_);
  list("intent", expect_intents_);
  return out;
}

const Inbox& InboxGatherer::Finish() {
  inbox_.clear();
  for (const MapDelta& d : deltas_) inbox_.deltas.push_back(&d);
  for (const Intent& i : intents_) inbox_.intents.push_back(&i);
  return inbox_;
}

}  // namespace hexswarm
