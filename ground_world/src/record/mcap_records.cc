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

}  // namespace

std::string OpcodeName(std::uint8_t opcode) {
  static const char* const kNames[] = {
      "Header",     "Footer",     "Schema",         "Channel",     "Message",
      "Chunk",      "Message Index", "Chunk Index", "Attachment",  "Attachment Index",
      "Statistics", "Metadata",   "Metadata Index", "Summary Offset", "Data End"};
  if (opcode >= 0x01 && opcode <= 0x0F) return kNames[opcode - 1];
  static const char kHex[] = "0123456789abcdef";
  return std::string("opcode 0x") + kHex[opcode >> 4] + kHex[opcode & 0xF];
}

std::string_view CompressionName(Compression c) {
  switch (c) {
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
    case Compression::kNone: break;
  }
  return "";
}

void WriteHeader(ByteWriter& w, const Header& h) {
  RecordScope r(w, Opcode::kHeader);
  w.String(h.profile);
  w.String(h.library);
}

void WriteFooter(ByteWriter& w, const Footer& f) {
  RecordScope r(w, Opcode::kFooter);
  w.U64(f.summary_start);
  w.U64(f.summary_offset_start);
  w.U32(f.summary_crc);
}

void WriteSchema(ByteWriter& w, const Schema& s) {
  RecordScope r(w, Opcode::kSchema);
  w.U16(s.id);
  w.String(s.name);
  w.String(s.encoding);
  w.Bytes32(s.data);
}

void WriteChannel(ByteWriter& w, const Channel& c) {
  RecordScope r(w, Opcode::kChannel);
  w.U16(c.id);
  w.U16(c.schema_id);
  w.String(c.topic);
  w.String(c.message_encoding);
  w.StringMap(c.metadata);
}

void WriteMessage(ByteWriter& w, const MessageView& m) {
  RecordScope r(w, Opcode::kMessage);
  w.U16(m.channel_id);
  w.U32(m.sequence);
  w.U64(m.log_time);
  w.U64(m.publish_time);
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

void WriteMessageIndex(ByteWriter& w, const MessageIndexRecord& index) {
  RecordScope r(w, Opcode::kMessageIndex);
  w.U16(index.channel_id);
  w.U32(static_cast<std::uint32_t>(index.entries.size() * 16));
  for (const auto& [time, offset] : index.entries) {
    w.U64(time);
    w.U64(offset);
  }
}

void WriteChunkIndex(ByteWriter& w, const ChunkIndex& c) {
  RecordScope r(w, Opcode::kChunkIndex);
  w.U64(c.message_start_time);
  w.U64(c.message_end_time);
  w.U64(c.chunk_start_offset);
  w.U64(c.chunk_length);
  w.U16U64Map(c.message_index_offsets);
  w.U64(c.message_index_length);
  w.String(c.compression);
  w.U64(c.compressed_size);
  w.U64(c.uncompressed_size);
}

void WriteStatistics(ByteWriter& w, const Statistics& s) {
  RecordScope r(w, Opcode::kStatistics);
  w.U64(s.message_count);
  w.U16(s.schema_count);
  w.U32(s.channel_count);
  w.U32(s.attachment_count);
  w.U32(s.metadata_count);
  w.U32(s.chunk_count);
  w.U64(s.message_start_time);
  w.U64(s.message_end_time);
  w.U16U64Map(s.channel_message_counts);
}

void WriteMetadata(ByteWriter& w, const Metadata& m) {
  RecordScope r(w, Opcode::kMetadata);
  w.String(m.name);
  w.StringMap(m.values);
}

void WriteMetadataIndex(ByteWriter& w, const MetadataIndex& m) {
  RecordScope r(w, Opcode::kMetadataIndex);
  w.U64(m.offset);
  w.U64(m.length);
  w.String(m.name);
}

void WriteSummaryOffset(ByteWriter& w, const SummaryOffset& s) {
  RecordScope r(w, Opcode::kSummaryOffset);
  w.U8(s.group_opcode);
  w.U64(s.group_start);
  w.U64(s.group_length);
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
    throw McapError(r.offset, "", "truncated record: " + std::to_string(left) +
                                      " bytes left, a record needs at least 9");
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

Header ParseHeader(const RecordView& r) {
  ByteReader in = r.Reader();
  Header h;
  h.profile = in.String("profile");
  h.library = in.String("library");
  return h;
}

Footer ParseFooter(const RecordView& r) {
  ByteReader in = r.Reader();
  if (r.content.size != 20) in.Fail("a Footer has 20 bytes, this one " + std::to_string(r.content.size));
  Footer f;
  f.summary_start = in.U64();
  f.summary_offset_start = in.U64();
  f.summary_crc = in.U32();
  return f;
}

Schema ParseSchema(const RecordView& r) {
  ByteReader in = r.Reader();
  Schema s;
  s.id = in.U16();
  s.name = in.String("name");
  s.encoding = in.String("encoding");
  s.data = in.Bytes32("data").ToVector();
  return s;
}

Channel ParseChannel(const RecordView& r) {
  ByteReader in = r.Reader();
  Channel c;
  c.id = in.U16();
  c.schema_id = in.U16();
  c.topic = in.String("topic");
  c.message_encoding = in.String("message_encoding");
  c.metadata = in.StringMap("metadata");
  return c;
}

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

ChunkIndex ParseChunkIndex(const RecordView& r) {
  ByteReader in = r.Reader();
  ChunkIndex c;
  c.message_start_time = in.U64();
  c.message_end_time = in.U64();
  c.chunk_start_offset = in.U64();
  c.chunk_length = in.U64();
  c.message_index_offsets = in.U16U64Map("message_index_offsets");
  c.message_index_length = in.U64();
  c.compression = in.String("compression");
  c.compressed_size = in.U64();
  c.uncompressed_size = in.U64();
  return c;
}

Statistics ParseStatistics(const RecordView& r) {
  ByteReader in = r.Reader();
  Statistics s;
  s.message_count = in.U64();
  s.schema_count = in.U16();
  s.channel_count = in.U32();
  s.attachment_count = in.U32();
  s.metadata_count = in.U32();
  s.chunk_count = in.U32();
  s.message_start_time = in.U64();
  s.message_end_time = in.U64();
  s.channel_message_counts = in.U16U64Map("channel_message_counts");
  return s;
}

Metadata ParseMetadata(const RecordView& r) {
  ByteReader in = r.Reader();
  Metadata m;
  m.name = in.String("name");
  m.values = in.StringMap("metadata");
  return m;
}

MetadataIndex ParseMetadataIndex(const RecordView& r) {
  ByteReader in = r.Reader();
  MetadataIndex m;
  m.offset = in.U64();
  m.length = in.U64();
  m.name = in.String("name");
  return m;
}

SummaryOffset ParseSummaryOffset(const RecordView& r) {
  ByteReader in = r.Reader();
  SummaryOffset s;
  s.group_opcode = in.U8();
  s.group_start = in.U64();
  s.group_length = in.U64();
  return s;
}

std::uint32_t ParseDataEnd(const RecordView& r) {
  ByteReader in = r.Reader();
  return in.U32();
}

}  // namespace hexswarm::mcap
