#include "transport/fastdds/conversions.h"

#include <string>

#include "hexswarm/core/errors.h"

namespace hexswarm::fastdds {
namespace {

void CheckBound(std::size_t size, std::uint32_t bound, const char* what) {
  if (size > bound) {
    throw TransportError(std::string("fastdds: ") + what + " has " + std::to_string(size) +
                         " entries, more than the IDL bound " + std::to_string(bound));
  }
}

// A text for a string<MAX_TEXT_LENGTH> (fixed_string would cut it silently).
void CheckText(const std::string& text, const char* what) {
  if (text.size() > msg::MAX_TEXT_LENGTH || text.find('\0') != std::string::npos) {
    throw TransportError(std::string("fastdds: ") + what + " of " + std::to_string(text.size()) +
                         " bytes is longer than the IDL bound " +
                         std::to_string(msg::MAX_TEXT_LENGTH) + " or holds a NUL byte");
  }
}

void ToWire(const SentCount& in, msg::SentCount* out) {
  out->drone(in.drone);
  out->zone(in.zone);
  out->deltas(in.deltas);
  out->intents(in.intents);
  out->delta_sequence(in.delta_sequence);
  out->intent_sequence(in.intent_sequence);
}

SentCount FromWire(const msg::SentCount& in) {
  return SentCount{in.drone(),  in.zone(),           in.deltas(),
                   in.intents(), in.delta_sequence(), in.intent_sequence()};
}

}  // namespace

void ToWire(const MapDelta& in, msg::MapDelta* out) {
  CheckBound(in.cells.size(), msg::MAX_CELLS_PER_DELTA, "map delta");
  out->sender(in.sender);
  out->sequence_number(in.sequence);
  out->step(in.step);
  out->sender_cell(in.sender_cell);
  out->resync_since(in.resync_since);
  auto& cells = out->cells();
  cells.resize(in.cells.size());
  for (std::size_t i = 0; i < in.cells.size(); ++i) {
    cells[i].cell(in.cells[i].cell);
    cells[i].state(static_cast<std::uint8_t>(in.cells[i].state));
  }
}

MapDelta FromWire(const msg::MapDelta& in) {
  MapDelta out;
  out.sender = in.sender();
  out.sequence = in.sequence_number();
  out.step = in.step();
  out.sender_cell = in.sender_cell();
  out.resync_since = in.resync_since();
  out.cells.reserve(in.cells().size());
  for (const auto& c : in.cells()) {
    out.cells.push_back(CellUpdate{c.cell(), static_cast<CellState>(c.state())});
  }
  return out;
}

void ToWire(const Intent& in, msg::Intent* out) {
  out->sender(in.sender);
  out->sequence_number(in.sequence);
  out->step(in.step);
  out->position(in.position);
  out->target_subarea(in.target_subarea);
  out->target_cell(in.target_cell);
  out->since(in.since);
  out->target_unexplored(in.target_unexplored);
  out->current_subarea(in.current_subarea);
  out->current_unexplored(in.current_unexplored);
}

Intent FromWire(const msg::Intent& in) {
  Intent out;
  out.sender = in.sender();
  out.sequence = in.sequence_number();
  out.step = in.step();
  out.position = in.position();
  out.target_subarea = in.target_subarea();
  out.target_cell = in.target_cell();
  out.since = in.since();
  out.target_unexplored = in.target_unexplored();
  out.current_subarea = in.current_subarea();
  out.current_unexplored = in.current_unexplored();
  return out;
}

void ToWire(const Tick& in, msg::Tick* out) {
  CheckBound(in.sent.size(), msg::MAX_DRONES, "tick");
  out->run_id(in.run_id);
  out->step(in.step);
  auto& sent = out->sent();
  sent.resize(in.sent.size());
  for (std::size_t i = 0; i < in.sent.size(); ++i) ToWire(in.sent[i], &sent[i]);
  CheckText(in.reason, "tick reason");
  out->reason(in.reason);
}

Tick FromWire(const msg::Tick& in) {
  Tick out;
  out.run_id = in.run_id();
  out.step = in.step();
  out.sent.reserve(in.sent().size());
  for (const auto& s : in.sent()) out.sent.push_back(FromWire(s));
  out.reason = in.reason().to_string();
  return out;
}

void ToWire(const Observation& in, msg::Observation* out) {
  out->drone(in.drone);
  out->step(in.step);
  out->position(in.position);
  out->obstacle_mask(in.obstacle_mask);
  out->link_up(in.link_up);
}

Observation FromWire(const msg::Observation& in) {
  return Observation{in.drone(), in.step(), in.position(), in.obstacle_mask(), in.link_up()};
}

void ToWire(const MoveReport& in, msg::Move* out) {
  out->drone(in.move.drone);
  out->step(in.move.step);
  out->target(in.move.target);
  ToWire(in.sent, &out->sent());
  out->delta_bytes(in.delta_bytes);
  out->intent_bytes(in.intent_bytes);
  out->dropped(in.dropped);
}

MoveReport FromWire(const msg::Move& in) {
  return MoveReport{Move{in.drone(), in.step(), in.target()}, FromWire(in.sent()),
                    in.delta_bytes(), in.intent_bytes(), in.dropped()};
}

void ToWire(const Heartbeat& in, msg::Heartbeat* out) {
  out->drone(in.drone);
  out->step(in.step);
  out->state(static_cast<std::uint8_t>(in.state));
  out->scenario_hash(in.scenario_hash);
  CheckText(in.scenario, "heartbeat scenario");
  out->scenario(in.scenario);
}

Heartbeat FromWire(const msg::Heartbeat& in) {
  return Heartbeat{in.drone(), in.step(), static_cast<AgentState>(in.state()),
                   in.scenario_hash(), in.scenario().to_string()};
}

}  // namespace hexswarm::fastdds
