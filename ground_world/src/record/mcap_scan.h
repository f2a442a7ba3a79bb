// What the reader learns from a file: the linear scan of the data section
// (mcap_data_scan.cc) and the check of the summary against it
// (mcap_summary_check.cc). Internal to the reader.
#ifndef HEXSWARM_RECORD_MCAP_SCAN_H_
#define HEXSWARM_RECORD_MCAP_SCAN_H_

#include <cstdint>
#include <list>
#include <map>
#include <utility>
#include <vector>

#include "hexswarm/record/mcap_reader.h"
#include "mcap_records.h"

namespace hexswarm::mcap {

inline constexpr std::uint32_t kNoChunk = 0xFFFFFFFFu;

// Where one message is: in chunk `chunk` (its uncompressed records) or, for
// kNoChunk, in the file, at `offset` of its record.
struct MessageLoc {
  std::uint64_t log_time = 0;
  std::uint64_t offset = 0;
  std::uint32_t chunk = kNoChunk;
  std::uint16_t channel = 0;
};

struct ScanState {
  ByteView file;
  McapReadOptions options;
  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Metadata> metadata;
  std::vector<MetadataIndex> metadata_indexes;  // as found in the data
  Statistics stats;                             // as counted in the data
  std::vector<ChunkIndex> chunk_indexes;        // as found in the data
  std::vector<ChunkRecord> chunks;
  std::vector<MessageLoc> messages;
  ReadReport report;
  std::uint64_t data_end = 0;  // offset just past the Data End record

  // Decompressed chunks, most recent first (ForEachMessage).
  mutable std::list<std::pair<std::uint32_t, std::vector<std::uint8_t>>> cache;
};

// Scans from the Header to Data End, committing each complete record to *s
// (report.valid_bytes follows). Throws McapError at the first fault.
void ScanDataSection(ScanState* s);

// Checks the footer, the summary and the summary offsets against what the
// scan found (the file must end with Footer and magic). Throws McapError.
void CheckSummary(ScanState* s);

// Checks `schema`/`channel` against one with the same id seen before.
void AddSchema(ScanState* s, Schema schema, std::uint64_t offset);
void AddChannel(ScanState* s, Channel channel, std::uint64_t offset);

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_MCAP_SCAN_H_
