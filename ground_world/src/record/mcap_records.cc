#include "mcap_records.h"

#include <string>

#include "hexswarm/record/mcap_error.h"

namespace hexswarm::mcap {
namespace {

// Writes the opcode and a length to patch; the returned object patches it.
class RecordScope {
 public:
  RecordScope(ByteWriter& w, Opcode op) : w_(w), at_(w.size()) {
    w_.U8(static_cast<std::uint8_t>(op));
    w_.U64(0);
  }
  ~RecordScope() { w_.PatchU64(at_ + 1, w_.size() - at_ - kRecordPrefix); }
  RecordScope(const RecordScope&) = delete;
  RecordScope& operator=(const RecordScope&) = delete;

 private:
  ByteWriter& w_;
  std::size_t at_;
};

// The two directions of one field list: Out writes each field, In reads it.
// Ref<T> is `const T` for Out and `T` for In.
struct Out {
  template <typename T>
  using Ref = const T;
  ByteWriter& w;
  void U8(const std::uint8_t& v) { w.U8(v); }
  void U16(const std::uint16_t& v) { w.U16(v); }
  void U32(const std::uint32_t& v) { w.U32(v); }
  void U64(const std::uint64_t& v) { w.U64(v); }
  void String(const std::string& v, const char* /*field*/) { w.String(v); }
  void Bytes(const std::vector<std::uint8_t>& v, const char* /*field*/) { w.Bytes32(v); }
  void Map(const KeyValues& v, const char* /*field*/) { w.StringMap(v); }
  void IdMap(const std::map<std::uint16_t, std::uint64_t>& v, const char* /*field*/) {
    w.U16U64Map(v);
  }
};

struct In {
  template <typename T>
  using Ref = T;
  ByteReader& r;
  void U8(std::uint8_t& v) { v = r.U8(); }
  void U16(std::uint16_t& v) { v = r.U16(); }
  void U32(std::uint32_t& v) { v = r.U32(); }
  void U64(std::uint64_t& v) { v = r.U64(); }
  void String(std::string& v, const char* field) { v = r.String(field); }
  void Bytes(std::vector<std::uint8_t>& v, const char* field) { v = r.Bytes32(field).ToVector(); }
  void Map(KeyValues& v, const char* field) { v = r.StringMap(field); }
  void IdMap(std::map<std::uint16_t, std::uint64_t>& v, const char* field) {
    v = r.U16U64Map(field);
  }
};

// One list of fields per record, in the specification's order.
template <typename Io>
void Fields(Io& io, typename Io::template Ref<Header>& h) {
  io.String(h.profile, "profile");
  io.String(h.library, "library");
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<Footer>& f) {
  io.U64(f.summary_start);
  io.U64(f.summary_offset_start);
  io.U32(f.summary_crc);
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<Schema>& s) {
  io.U16(s.id);
  io.String(s.name, "name");
  io.String(s.encoding, "encoding");
  io.Bytes(s.data, "data");
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<Channel>& c) {
  io.U16(c.id);
  io.U16(c.schema_id);
  io.String(c.topic, "topic");
  io.String(c.message_encoding, "message_encoding");
  io.Map(c.metadata, "metadata");
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<ChunkIndex>& c) {
  io.U64(c.message_start_time);
  io.U64(c.message_end_time);
  io.U64(c.chunk_start_offset);
  io.U64(c.chunk_length);
  io.IdMap(c.message_index_offsets, "message_index_offsets");
  io.U64(c.message_index_length);
  io.String(c.compression, "compression");
  io.U64(c.compressed_size);
  io.U64(c.uncompressed_size);
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<Statistics>& s) {
  io.U64(s.message_count);
  io.U16(s.schema_count);
  io.U32(s.channel_count);
  io.U32(s.attachment_count);
  io.U32(s.metadata_count);
  io.U32(s.chunk_count);
  io.U64(s.message_start_time);
  io.U64(s.message_end_time);
  io.IdMap(s.channel_message_counts, "channel_message_counts");
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<Metadata>& m) {
  io.String(m.name, "name");
  io.Map(m.values, "metadata");
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<MetadataIndex>& m) {
  io.U64(m.offset);
  io.U64(m.length);
  io.String(m.name, "name");
}

template <typename Io>
void Fields(Io& io, typename Io::template Ref<SummaryOffset>& s) {
  io.U8(s.group_opcode);
  io.U64(s.group_start);
  io.U64(s.group_length);
}

template <typename Record>
void WriteRecord(ByteWriter& w, Opcode op, const Record& record) {
  RecordScope scope(w, op);
  Out out{w};
  Fields<Out>(out, record);
}

template <typename Record>
Record ParseRecord(const RecordView& r) {
  ByteReader reader = r.Reader();
  In in{reader};
  Record record;
  Fields<In>(in, record);
  return record;  // fields added by later format versions are ignored
}

}  // namespace

std::string OpcodeName(std::uint8_t opcode) {
  static const char* const kNames[] = {
      "Header",     "Footer",        "Schema",         "Channel",        "Message",
      "Chunk",      "Message Index", "Chunk Index",    "Attachment",     "Attachment Index",
      "Statistics", "Metadata",      "Metadata Index", "Summary Offset", "Data End"};
  if (opcode >= 0x01 && opcode <= 0x0F) return kNames[opcode - 1];
  static const char kHex[] = "0123456789abcdef";
  return std::string("opcode 0x") + kHex[opcode >> 4] + kHex[opcode & 0xF];
}

std::string_view CompressionName(Compression c) {
  switch (c) {
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
    case Compression::kNone:
      break;
  }
  return "";
}

void WriteHeader(ByteWriter& w, const Header& h) { WriteRecord(w, Opcode::kHeader, h); }

void WriteFooter(ByteWriter& w, const Footer& f) { WriteRecord(w, Opcode::kFooter, f); }

void WriteSchema(ByteWriter& w, const Schema& s) { WriteRecord(w, Opcode::kSchema, s); }

void WriteChannel(ByteWriter& w, const Channel& c) { WriteRecord(w, Opcode::kChannel, c); }

void WriteMessage(ByteWriter& w, const MessageView& m) {
  // The hot path of a recording: the prefix and fixed fields in one append.
  std::uint8_t head[kRecordPrefix + 22];
  std::size_t at = 0;
  const auto put = [&](std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) head[at++] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  put(static_cast<std::uint8_t>(Opcode::kMessage), 1);
  put(22 + m.data.size, 8);
  put(m.channel_id, 2);
  put(m.sequence, 4);
  put(m.log_time, 8);
  put(m.publish_time, 8);
  w.Raw(ByteView(head, sizeof head));
  w.Raw(m.data);
}

void WriteChunk(ByteWriter& w, const ChunkHead& head, ByteView compressed_records) {
  RecordScope r(w, Opcode::kChunk);
  w.U64(head.message_start_time);
  w.U64(head.message_end_time);
  w.U64(head.uncompressed_size);
  w.U32(head.uncompressed_crc);
  w.String(head.compression);
  w.U64(compressed_records.size);
  w.Raw(compressed_records);
}

void WriteMessageIndex(ByteWriter& w, std::uint16_t channel_id,
                       const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  RecordScope r(w, Opcode::kMessageIndex);
  w.U16(channel_id);
  w.U32(static_cast<std::uint32_t>(entries.size() * 16));
  for (const auto& [time, offset] : entries) {
    w.U64(time);
    w.U64(offset);
  }
}

void WriteChunkIndex(ByteWriter& w, const ChunkIndex& c) { WriteRecord(w, Opcode::kChunkIndex, c); }

void WriteStatistics(ByteWriter& w, const Statistics& s) { WriteRecord(w, Opcode::kStatistics, s); }

void WriteMetadata(ByteWriter& w, const Metadata& m) { WriteRecord(w, Opcode::kMetadata, m); }

void WriteMetadataIndex(ByteWriter& w, const MetadataIndex& m) {
  WriteRecord(w, Opcode::kMetadataIndex, m);
}

void WriteSummaryOffset(ByteWriter& w, const SummaryOffset& s) {
  WriteRecord(w, Opcode::kSummaryOffset, s);
}

void WriteDataEnd(ByteWriter& w, std::uint32_t data_section_crc) {
  RecordScope r(w, Opcode::kDataEnd);
  w.U32(data_section_crc);
}

RecordView NextRecord(ByteView region, std::uint64_t base, std::size_t* pos) {
  const std::size_t left = region.size - *pos;
  RecordView r;
  r.offset = base + *pos;
  if (left < kRecordPrefix) {
    throw McapError(
        r.offset, "",
        "truncated record: " + std::to_string(left) + " bytes left, a record needs at least 9");
  }
  r.opcode = region.data[*pos];
  const std::uint64_t length = LoadLe(region.data + *pos + 1, 8);
  if (length > left - kRecordPrefix) {
    throw McapError(r.offset, OpcodeName(r.opcode),
                    "record length " + std::to_string(length) + " runs past the end (" +
                        std::to_string(left - kRecordPrefix) + " bytes left)");
  }
  r.content = ByteView(region.data + *pos + kRecordPrefix, static_cast<std::size_t>(length));
  *pos += kRecordPrefix + static_cast<std::size_t>(length);
  return r;
}

Header ParseHeader(const RecordView& r) { return ParseRecord<Header>(r); }

Footer ParseFooter(const RecordView& r) {
  if (r.content.size != 20) {
    r.Reader().Fail("a Footer has 20 bytes, this one " + std::to_string(r.content.size));
  }
  return ParseRecord<Footer>(r);
}

Schema ParseSchema(const RecordView& r) { return ParseRecord<Schema>(r); }

Channel ParseChannel(const RecordView& r) { return ParseRecord<Channel>(r); }

MessageView ParseMessage(const RecordView& r) {
  ByteReader in = r.Reader();
  MessageView m;
  m.channel_id = in.U16();
  m.sequence = in.U32();
  m.log_time = in.U64();
  m.publish_time = in.U64();
  m.data = in.Rest();
  return m;
}

ChunkRecord ParseChunk(const RecordView& r) {
  ByteReader in = r.Reader();
  ChunkRecord c;
  c.head.message_start_time = in.U64();
  c.head.message_end_time = in.U64();
  c.head.uncompressed_size = in.U64();
  c.head.uncompressed_crc = in.U32();
  c.head.compression = in.String("compression");
  c.records = in.Bytes64("records");
  c.records_offset = in.offset() - c.records.size;
  if (c.head.message_start_time > c.head.message_end_time) {
    in.Fail("message_start_time " + std::to_string(c.head.message_start_time) +
            " is after message_end_time " + std::to_string(c.head.message_end_time));
  }
  return c;
}

MessageIndexRecord ParseMessageIndex(const RecordView& r) {
  ByteReader in = r.Reader();
  MessageIndexRecord index;
  index.channel_id = in.U16();
  const ByteView entries = in.Bytes32("records");
  if (entries.size % 16 != 0) {
    in.Fail("records array of " + std::to_string(entries.size) +
            " bytes is not a whole number of (timestamp, offset) pairs");
  }
  index.entries.reserve(entries.size / 16);
  for (std::size_t i = 0; i < entries.size; i += 16) {
    index.entries.emplace_back(LoadLe(entries.data + i, 8), LoadLe(entries.data + i + 8, 8));
  }
  return index;
}

ChunkIndex ParseChunkIndex(const RecordView& r) { return ParseRecord<ChunkIndex>(r); }

Statistics ParseStatistics(const RecordView& r) { return ParseRecord<Statistics>(r); }

Metadata ParseMetadata(const RecordView& r) { return ParseRecord<Metadata>(r); }

MetadataIndex ParseMetadataIndex(const RecordView& r) { return ParseRecord<MetadataIndex>(r); }

SummaryOffset ParseSummaryOffset(const RecordView& r) { return ParseRecord<SummaryOffset>(r); }

std::uint32_t ParseDataEnd(const RecordView& r) {
  ByteReader in = r.Reader();
  return in.U32();
}

}  // namespace hexswarm::mcap
