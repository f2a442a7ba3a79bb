// The records of an MCAP file (format version 0), as the writer takes them and
// the reader returns them. Times are nanoseconds since an epoch the file's
// user understands (for a simulated run: step x tick period, see
// step_clock.h).
#ifndef HEXSWARM_RECORD_MCAP_TYPES_H_
#define HEXSWARM_RECORD_MCAP_TYPES_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hexswarm::mcap {

// A read-only view of bytes (std::span is C++20).
struct ByteView {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  ByteView() = default;
  ByteView(const std::uint8_t* d, std::size_t n) : data(d), size(n) {}
  ByteView(const std::vector<std::uint8_t>& v) : data(v.data()), size(v.size()) {}  // NOLINT
  std::vector<std::uint8_t> ToVector() const { return {data, data + size}; }
};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// "Chunk", "Message Index", ...; "opcode 0x42" for one the format does not know.
std::string OpcodeName(std::uint8_t opcode);

// Chunk compression; the names on the wire are "", "zstd" and "lz4" (LZ4 frame).
enum class Compression { kNone, kZstd, kLz4 };
std::string_view CompressionName(Compression c);

// The 8 bytes that start and end every MCAP file.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

using KeyValues = std::map<std::string, std::string>;

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;  // "omgidl", "jsonschema", ...
  std::vector<std::uint8_t> data;
  friend bool operator==(const Schema& a, const Schema& b) {
    return a.id == b.id && a.name == b.name && a.encoding == b.encoding && a.data == b.data;
  }
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr", "json", ...
  KeyValues metadata;
  friend bool operator==(const Channel& a, const Channel& b) {
    return a.id == b.id && a.schema_id == b.schema_id && a.topic == b.topic &&
           a.message_encoding == b.message_encoding && a.metadata == b.metadata;
  }
};

// A message as the reader hands it out: `data` points into the reader.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  ByteView data;
};

struct Metadata {
  std::string name;
  KeyValues values;
  friend bool operator==(const Metadata& a, const Metadata& b) {
    return a.name == b.name && a.values == b.values;
  }
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  friend bool operator==(const Statistics& a, const Statistics& b) {
    return a.message_count == b.message_count && a.schema_count == b.schema_count &&
           a.channel_count == b.channel_count && a.attachment_count == b.attachment_count &&
           a.metadata_count == b.metadata_count && a.chunk_count == b.chunk_count &&
           a.message_start_time == b.message_start_time &&
           a.message_end_time == b.message_end_time &&
           a.channel_message_counts == b.channel_message_counts;
  }
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;  // the whole record, opcode and length included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
  friend bool operator==(const ChunkIndex& a, const ChunkIndex& b) {
    return a.message_start_time == b.message_start_time &&
           a.message_end_time == b.message_end_time &&
           a.chunk_start_offset == b.chunk_start_offset && a.chunk_length == b.chunk_length &&
           a.message_index_offsets == b.message_index_offsets &&
           a.message_index_length == b.message_index_length && a.compression == b.compression &&
           a.compressed_size == b.compressed_size && a.uncompressed_size == b.uncompressed_size;
  }
};

struct MetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
  friend bool operator==(const MetadataIndex& a, const MetadataIndex& b) {
    return a.offset == b.offset && a.length == b.length && a.name == b.name;
  }
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_MCAP_TYPES_H_
