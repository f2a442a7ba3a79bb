// The wire form of each MCAP record: writing one into a buffer, splitting a
// region into records, and parsing each record's content (fields the format
// may add later are ignored, as the specification asks).
#ifndef HEXSWARM_RECORD_MCAP_RECORDS_H_
#define HEXSWARM_RECORD_MCAP_RECORDS_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "byte_io.h"
#include "hexswarm/record/mcap_types.h"

namespace hexswarm::mcap {

inline constexpr std::size_t kRecordPrefix = 9;  // opcode + uint64 length
inline constexpr std::size_t kFooterRecordSize = kRecordPrefix + 20;

// The fields of a Chunk before its records.
struct ChunkHead {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
};

struct ChunkRecord {
  ChunkHead head;
  ByteView records;                  // still compressed
  std::uint64_t records_offset = 0;  // file offset of records.data[0]
};

struct MessageIndexRecord {
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> entries;  // log_time, offset
};

// Writing. Each appends one whole record (opcode, length, content).
void WriteHeader(ByteWriter& w, const Header& h);
void WriteFooter(ByteWriter& w, const Footer& f);
void WriteSchema(ByteWriter& w, const Schema& s);
void WriteChannel(ByteWriter& w, const Channel& c);
void WriteMessage(ByteWriter& w, const MessageView& m);
void WriteChunk(ByteWriter& w, const ChunkHead& head, ByteView compressed_records);
void WriteMessageIndex(ByteWriter& w, std::uint16_t channel_id,
                       const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries);
void WriteChunkIndex(ByteWriter& w, const ChunkIndex& c);
void WriteStatistics(ByteWriter& w, const Statistics& s);
void WriteMetadata(ByteWriter& w, const Metadata& m);
void WriteMetadataIndex(ByteWriter& w, const MetadataIndex& m);
void WriteSummaryOffset(ByteWriter& w, const SummaryOffset& s);
void WriteDataEnd(ByteWriter& w, std::uint32_t data_section_crc);

// One record of a region, as found by NextRecord.
struct RecordView {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // of the opcode byte, in the file
  ByteView content;
  std::uint64_t size() const { return kRecordPrefix + content.size; }
  ByteReader Reader() const {
    return ByteReader(content, offset + kRecordPrefix, OpcodeName(opcode));
  }
};

// Splits `region` (whose first byte is at file offset `base`) at *pos into
// the next record and advances *pos past it. Throws McapError when the record
// prefix or its content runs past the region's end.
RecordView NextRecord(ByteView region, std::uint64_t base, std::size_t* pos);

// Parsing a record's content. Each throws McapError on a malformed field.
Header ParseHeader(const RecordView& r);
Footer ParseFooter(const RecordView& r);
Schema ParseSchema(const RecordView& r);
Channel ParseChannel(const RecordView& r);
MessageView ParseMessage(const RecordView& r);
ChunkRecord ParseChunk(const RecordView& r);
MessageIndexRecord ParseMessageIndex(const RecordView& r);
ChunkIndex ParseChunkIndex(const RecordView& r);
Statistics ParseStatistics(const RecordView& r);
Metadata ParseMetadata(const RecordView& r);
MetadataIndex ParseMetadataIndex(const RecordView& r);
SummaryOffset ParseSummaryOffset(const RecordView& r);
std::uint32_t ParseDataEnd(const RecordView& r);

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_MCAP_RECORDS_H_
