#include "transport/cyclonedds/conversions.h"

#include <cstring>
#include <string>

#include "hexswarm/core/errors.h"

namespace hexswarm::cyclonedds {
namespace {

void CheckBound(std::size_t size, std::uint32_t bound, const char* what) {
  if (size > bound) {
    throw TransportError(std::string("cyclonedds: ") + what + " has " + std::to_string(size) +
                         " entries, more than the IDL bound " + std::to_string(bound));
  }
}

// Copies a text into a string<MAX_TEXT_LENGTH> (a char array of the bound
// plus its NUL).
template <std::size_t N>
void CopyText(const std::string& text, char (&out)[N], const char* what) {
  static_assert(N == hexswarm_msg_MAX_TEXT_LENGTH + 1, "string<MAX_TEXT_LENGTH>");
  if (text.size() > hexswarm_msg_MAX_TEXT_LENGTH || text.find('\0') != std::string::npos) {
    throw TransportError(std::string("cyclonedds: ") + what + " of " +
                         std::to_string(text.size()) + " bytes is longer than the IDL bound " +
                         std::to_string(hexswarm_msg_MAX_TEXT_LENGTH) + " or holds a NUL byte");
  }
  std::memcpy(out, text.data(), text.size());
  out[text.size()] = '\0';
}

hexswarm_msg_SentCount ToWire(const SentCount& in) {
  return hexswarm_msg_SentCount{in.drone,   in.zone,           in.deltas,
                                in.intents, in.delta_sequence, in.intent_sequence};
}

SentCount FromWire(const hexswarm_msg_SentCount& in) {
  return SentCount{in.drone,   in.zone,           in.deltas,
                   in.intents, in.delta_sequence, in.intent_sequence};
}

// Points a Cyclone sequence at a vector's storage, without giving it away.
template <typename Seq, typename T>
void Borrow(std::vector<T>& items, Seq* seq) {
  seq->_maximum = static_cast<std::uint32_t>(items.size());
  seq->_length = static_cast<std::uint32_t>(items.size());
  seq->_buffer = items.empty() ? nullptr : items.data();
  seq->_release = false;
}

}  // namespace

void ToWire(const MapDelta& in, hexswarm_msg_MapDelta* out, WireStorage* storage) {
  CheckBound(in.cells.size(), hexswarm_msg_MAX_CELLS_PER_DELTA, "map delta");
  out->sender = in.sender;
  out->sequence_number = in.sequence;
  out->step = in.step;
  out->sender_cell = in.sender_cell;
  out->resync_since = in.resync_since;
  storage->cells.resize(in.cells.size());
  for (std::size_t i = 0; i < in.cells.size(); ++i) {
    storage->cells[i].cell = in.cells[i].cell;
    storage->cells[i].state = static_cast<std::uint8_t>(in.cells[i].state);
  }
  Borrow(storage->cells, &out->cells);
}

MapDelta FromWire(const hexswarm_msg_MapDelta& in) {
  MapDelta out;
  out.sender = in.sender;
  out.sequence = in.sequence_number;
  out.step = in.step;
  out.sender_cell = in.sender_cell;
  out.resync_since = in.resync_since;
  out.cells.reserve(in.cells._length);
  for (std::uint32_t i = 0; i < in.cells._length; ++i) {
    out.cells.push_back(
        CellUpdate{in.cells._buffer[i].cell, static_cast<CellState>(in.cells._buffer[i].state)});
  }
  return out;
}

void ToWire(const Intent& in, hexswarm_msg_Intent* out, WireStorage* /*storage*/) {
  out->sender = in.sender;
  out->sequence_number = in.sequence;
  out->step = in.step;
  out->position = in.position;
  out->target_subarea = in.target_subarea;
  out->target_cell = in.target_cell;
  out->since = in.since;
  out->target_unexplored = in.target_unexplored;
  out->current_subarea = in.current_subarea;
  out->current_unexplored = in.current_unexplored;
}

Intent FromWire(const hexswarm_msg_Intent& in) {
  Intent out;
  out.sender = in.sender;
  out.sequence = in.sequence_number;
  out.step = in.step;
  out.position = in.position;
  out.target_subarea = in.target_subarea;
  out.target_cell = in.target_cell;
  out.since = in.since;
  out.target_unexplored = in.target_unexplored;
  out.current_subarea = in.current_subarea;
  out.current_unexplored = in.current_unexplored;
  return out;
}

void ToWire(const Tick& in, hexswarm_msg_Tick* out, WireStorage* storage) {
  CheckBound(in.sent.size(), hexswarm_msg_MAX_DRONES, "tick");
  out->run_id = in.run_id;
  out->step = in.step;
  storage->sent.clear();
  for (const auto& s : in.sent) storage->sent.push_back(ToWire(s));
  Borrow(storage->sent, &out->sent);
  CopyText(in.reason, out->reason, "tick reason");
}

Tick FromWire(const hexswarm_msg_Tick& in) {
  Tick out;
  out.run_id = in.run_id;
  out.step = in.step;
  out.sent.reserve(in.sent._length);
  for (std::uint32_t i = 0; i < in.sent._length; ++i) out.sent.push_back(FromWire(in.sent._buffer[i]));
  out.reason.assign(in.reason, strnlen(in.reason, sizeof in.reason));
  return out;
}

void ToWire(const Observation& in, hexswarm_msg_Observation* out, WireStorage* /*storage*/) {
  out->drone = in.drone;
  out->step = in.step;
  out->position = in.position;
  out->obstacle_mask = in.obstacle_mask;
  out->link_up = in.link_up;
}

Observation FromWire(const hexswarm_msg_Observation& in) {
  return Observation{in.drone, in.step, in.position, in.obstacle_mask, in.link_up};
}

void ToWire(const MoveReport& in, hexswarm_msg_Move* out, WireStorage* /*storage*/) {
  out->drone = in.move.drone;
  out->step = in.move.step;
  out->target = in.move.target;
  out->sent = ToWire(in.sent);
  out->delta_bytes = in.delta_bytes;
  out->intent_bytes = in.intent_bytes;
  out->dropped = in.dropped;
}

MoveReport FromWire(const hexswarm_msg_Move& in) {
  return MoveReport{Move{in.drone, in.step, in.target}, FromWire(in.sent), in.delta_bytes,
                    in.intent_bytes, in.dropped};
}

void ToWire(const Heartbeat& in, hexswarm_msg_Heartbeat* out, WireStorage* /*storage*/) {
  out->drone = in.drone;
  out->step = in.step;
  out->state = static_cast<std::uint8_t>(in.state);
  out->scenario_hash = in.scenario_hash;
  CopyText(in.scenario, out->scenario, "heartbeat scenario");
}

Heartbeat FromWire(const hexswarm_msg_Heartbeat& in) {
  return Heartbeat{in.drone, in.step, static_cast<AgentState>(in.state), in.scenario_hash,
                   std::string(in.scenario, strnlen(in.scenario, sizeof in.scenario))};
}

}  // namespace hexswarm::cyclonedds
