#include "cdr_stream.h"
#include "hexswarm/record/idl_text.h"

namespace hexswarm::cdr {

CdrWriter::CdrWriter(std::vector<std::uint8_t>* out) : out_(out) {
  out_->assign({0x00, 0x01, 0x00, 0x00});  // CDR_LE, no options
}

void CdrWriter::Put(std::uint64_t v, std::size_t n) {
  while ((out_->size() - kEncapsulation) % n != 0) out_->push_back(0);
  for (std::size_t i = 0; i < n; ++i) out_->push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
  if (size < kEncapsulation) throw CdrError(0, "payload shorter than its encapsulation header");
  if (data[0] != 0x00 || (data[1] != 0x00 && data[1] != 0x01)) {
    throw CdrError(0, "encapsulation " + std::to_string(data[0]) + "/" + std::to_string(data[1]) +
                          " is not plain CDR (XCDR1, 0x0000 or 0x0001)");
  }
  big_endian_ = data[1] == 0x00;
}

void CdrReader::Align(std::size_t n) {
  while ((pos_ - kEncapsulation) % n != 0) {
    if (pos_ >= size_) throw CdrError(pos_, "payload ends inside alignment padding");
    ++pos_;
  }
}

std::uint64_t CdrReader::Get(std::size_t n) {
  Align(n);
  if (size_ - pos_ < n) throw CdrError(pos_, "payload ends inside a field");
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t shift = big_endian_ ? 8 * (n - 1 - i) : 8 * i;
    v |= static_cast<std::uint64_t>(data_[pos_ + i]) << shift;
  }
  pos_ += n;
  return v;
}

bool CdrReader::Bool() {
  const std::uint8_t v = U8();
  if (v > 1) throw CdrError(pos_ - 1, "boolean of value " + std::to_string(v));
  return v == 1;
}

std::uint32_t CdrReader::SequenceLength(std::size_t bound, std::size_t element_size,
                                        const char* what) {
  const std::size_t at = pos_;
  const std::uint32_t n = U32();
  if (n > bound) {
    throw CdrError(at, std::string(what) + " of " + std::to_string(n) + " elements exceeds the "
                   "IDL bound " + std::to_string(bound));
  }
  if (n > 0 && (size_ - pos_) / element_size < n - 1) {
    throw CdrError(at, std::string(what) + " of " + std::to_string(n) +
                           " elements does not fit in the payload");
  }
  return n;
}

void CdrReader::Finish() const {
  if (size_ - pos_ > 3) {
    throw CdrError(pos_, std::to_string(size_ - pos_) + " bytes after the last field");
  }
}

namespace {

void CheckBound(std::size_t n, std::size_t bound, const char* what) {
  if (n > bound) {
    throw CdrError(0, std::string(what) + " of " + std::to_string(n) +
                          " elements exceeds the IDL bound " + std::to_string(bound));
  }
}

void Put(CdrWriter& w, const SentCount& s) {
  w.I32(s.drone);
  w.I32(s.zone);
  w.U32(s.deltas);
  w.U32(s.intents);
  w.U32(s.delta_sequence);
  w.U32(s.intent_sequence);
}

SentCount GetSentCount(CdrReader& r) {
  SentCount s;
  s.drone = r.I32();
  s.zone = r.I32();
  s.deltas = r.U32();
  s.intents = r.U32();
  s.delta_sequence = r.U32();
  s.intent_sequence = r.U32();
  return s;
}

}  // namespace

void Encode(const MapDelta& m, std::vector<std::uint8_t>* out) {
  CheckBound(m.cells.size(), kMaxCellsPerDelta, "MapDelta.cells");
  out->reserve(kEncapsulation + 24 + 8 * m.cells.size());
  CdrWriter w(out);
  w.I32(m.sender);
  w.U32(m.sequence);
  w.I32(m.step);
  w.I32(m.sender_cell);
  w.I32(m.resync_since);
  w.U32(static_cast<std::uint32_t>(m.cells.size()));
  for (const CellUpdate& c : m.cells) {
    w.I32(c.cell);
    w.U8(static_cast<std::uint8_t>(c.state));
  }
}

void Encode(const Intent& m, std::vector<std::uint8_t>* out) {
  CdrWriter w(out);
  w.I32(m.sender);
  w.U32(m.sequence);
  w.I32(m.step);
  w.I32(m.position);
  w.I32(m.target_subarea);
  w.I32(m.target_cell);
  w.I32(m.since);
  w.I32(m.target_unexplored);
  w.I32(m.current_subarea);
  w.I32(m.current_unexplored);
}

void Encode(const Tick& m, std::vector<std::uint8_t>* out) {
  CheckBound(m.sent.size(), kMaxDrones, "Tick.sent");
  out->reserve(kEncapsulation + 16 + 24 * m.sent.size());
  CdrWriter w(out);
  w.U64(m.run_id);
  w.I32(m.step);
  w.U32(static_cast<std::uint32_t>(m.sent.size()));
  for (const SentCount& s : m.sent) Put(w, s);
}

void Encode(const Observation& m, std::vector<std::uint8_t>* out) {
  CdrWriter w(out);
  w.I32(m.drone);
  w.I32(m.step);
  w.I32(m.position);
  w.U8(m.obstacle_mask);
  w.U8(m.link_up ? 1 : 0);
}

void Encode(const MoveReport& m, std::vector<std::uint8_t>* out) {
  CdrWriter w(out);
  w.I32(m.move.drone);
  w.I32(m.move.step);
  w.I32(m.move.target);
  Put(w, m.sent);
  w.U32(m.delta_bytes);
  w.U32(m.intent_bytes);
  w.U64(m.dropped);
}

void Encode(const Heartbeat& m, std::vector<std::uint8_t>* out) {
  CdrWriter w(out);
  w.I32(m.drone);
  w.I32(m.step);
  w.U8(static_cast<std::uint8_t>(m.state));
}

template <>
MapDelta Decode<MapDelta>(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  MapDelta m;
  m.sender = r.I32();
  m.sequence = r.U32();
  m.step = r.I32();
  m.sender_cell = r.I32();
  m.resync_since = r.I32();
  const std::uint32_t n = r.SequenceLength(kMaxCellsPerDelta, 8, "MapDelta.cells");
  m.cells.resize(n);
  for (CellUpdate& c : m.cells) {
    c.cell = r.I32();
    c.state = static_cast<CellState>(r.U8());
  }
  r.Finish();
  return m;
}

template <>
Intent Decode<Intent>(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Intent m;
  m.sender = r.I32();
  m.sequence = r.U32();
  m.step = r.I32();
  m.position = r.I32();
  m.target_subarea = r.I32();
  m.target_cell = r.I32();
  m.since = r.I32();
  m.target_unexplored = r.I32();
  m.current_subarea = r.I32();
  m.current_unexplored = r.I32();
  r.Finish();
  return m;
}

template <>
Tick Decode<Tick>(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Tick m;
  m.run_id = r.U64();
  m.step = r.I32();
  const std::uint32_t n = r.SequenceLength(kMaxDrones, 24, "Tick.sent");
  m.sent.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) m.sent.push_back(GetSentCount(r));
  r.Finish();
  return m;
}

template <>
Observation Decode<Observation>(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Observation m;
  m.drone = r.I32();
  m.step = r.I32();
  m.position = r.I32();
  m.obstacle_mask = r.U8();
  m.link_up = r.Bool();
  r.Finish();
  return m;
}

template <>
MoveReport Decode<MoveReport>(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  MoveReport m;
  m.move.drone = r.I32();
  m.move.step = r.I32();
  m.move.target = r.I32();
  m.sent = GetSentCount(r);
  m.delta_bytes = r.U32();
  m.intent_bytes = r.U32();
  m.dropped = r.U64();
  r.Finish();
  return m;
}

template <>
Heartbeat Decode<Heartbeat>(const std::uint8_t* data, std::size_t size) {
  CdrReader r(data, size);
  Heartbeat m;
  m.drone = r.I32();
  m.step = r.I32();
  m.state = static_cast<AgentState>(r.U8());
  r.Finish();
  return m;
}

std::string_view IdlText() { return record_text::kHexswarmIdl; }

}  // namespace hexswarm::cdr
