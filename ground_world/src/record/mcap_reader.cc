#include "hexswarm/record/mcap_reader.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "compression.h"
#include "hexswarm/record/mcap_error.h"
#include "mcap_scan.h"

namespace hexswarm::mcap {
namespace {

constexpr std::size_t kChunkCacheSize = 4;

void CheckLeadingMagic(ByteView file) {
  if (file.size < sizeof kMagic || std::memcmp(file.data, kMagic, 5) != 0) {
    throw McapError(0, "", "not an MCAP file (no leading magic)");
  }
  if (std::memcmp(file.data, kMagic, sizeof kMagic) != 0) {
    throw McapError(5, "", "unsupported MCAP version byte or damaged magic");
  }
}

// `hint`: name recovery mode in the error (not when recovering already).
void CheckTrailingMagic(ByteView file, bool hint) {
  const std::size_t min = 2 * sizeof kMagic + kRecordPrefix + kFooterRecordSize;
  if (file.size < min) {
    throw McapError(file.size, "",
                    "file of " + std::to_string(file.size) +
                        " bytes is too short for an MCAP file (truncated?)");
  }
  if (std::memcmp(file.data + file.size - sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    throw McapError(file.size - sizeof kMagic, "",
                    std::string("no closing magic: the file is truncated or not finished") +
                        (hint ? " (recovery mode reads it up to its last complete chunk)" : ""));
  }
}

void Finish(ScanState* s) {
  s->stats.schema_count = static_cast<std::uint16_t>(s->schemas.size());
  s->stats.channel_count = static_cast<std::uint32_t>(s->channels.size());
  std::stable_sort(
      s->messages.begin(), s->messages.end(),
      [](const MessageLoc& a, const MessageLoc& b) { return a.log_time < b.log_time; });
}

// Recovery: the scan keeps what it committed before the fault.
void Recover(ScanState* s) {
  try {
    ScanDataSection(s);
  } catch (const McapError& e) {
    s->report.stopped = e.what();
    return;
  }
  try {
    CheckTrailingMagic(s->file, false);
    CheckSummary(s);
    s->report.complete = true;
    s->report.valid_bytes = s->file.size;
  } catch (const McapError& e) {
    s->report.stopped = e.what();
  }
}

const std::vector<std::uint8_t>& CachedChunk(const ScanState& s, std::uint32_t chunk) {
  auto& cache = s.cache;
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->first == chunk) {
      cache.splice(cache.begin(), cache, it);
      return cache.front().second;
    }
  }
  const ChunkRecord& c = s.chunks[chunk];
  cache.emplace_front(
      chunk, Decompress(c.head.compression, c.records, c.head.uncompressed_size, c.records_offset));
  if (cache.size() > kChunkCacheSize) cache.pop_back();
  return cache.front().second;
}

}  // namespace

McapReader::McapReader() : state_(std::make_unique<ScanState>()) {}
McapReader::McapReader(McapReader&&) noexcept = default;
McapReader& McapReader::operator=(McapReader&&) noexcept = default;
McapReader::~McapReader() = default;

McapReader McapReader::Open(ByteView bytes, McapReadOptions options) {
  McapReader reader;
  ScanState* s = reader.state_.get();
  s->file = bytes;
  s->options = options;
  CheckLeadingMagic(bytes);
  if (options.mode == ReadMode::kRecover) {
    Recover(s);
  } else {
    CheckTrailingMagic(bytes, true);
    ScanDataSection(s);
    CheckSummary(s);
    s->report.complete = true;
    s->report.valid_bytes = bytes.size;
  }
  Finish(s);
  return reader;
}

McapReader McapReader::OpenFile(const std::string& path, McapReadOptions options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw McapError(0, "", "cannot open '" + path + "'");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (in.bad()) throw McapError(0, "", "cannot read '" + path + "'");
  McapReader reader = Open(ByteView(bytes), options);
  reader.owned_ = std::move(bytes);  // the vector's buffer does not move
  return reader;
}

const Header& McapReader::header() const { return state_->header; }
const std::map<std::uint16_t, Schema>& McapReader::schemas() const { return state_->schemas; }
const std::map<std::uint16_t, Channel>& McapReader::channels() const { return state_->channels; }
const std::vector<Metadata>& McapReader::metadata() const { return state_->metadata; }
const Statistics& McapReader::statistics() const { return state_->stats; }
const std::vector<ChunkIndex>& McapReader::chunk_indexes() const { return state_->chunk_indexes; }
const ReadReport& McapReader::report() const { return state_->report; }

const Channel* McapReader::FindChannel(const std::string& topic) const {
  for (const auto& [id, channel] : state_->channels) {
    if (channel.topic == topic) return &channel;
  }
  return nullptr;
}

void McapReader::ForEachMessage(const std::function<void(const MessageView&)>& visit,
                                const std::vector<std::uint16_t>& channels) const {
  const ScanState& s = *state_;
  for (const MessageLoc& loc : s.messages) {
    if (!channels.empty() &&
        std::find(channels.begin(), channels.end(), loc.channel) == channels.end()) {
      continue;
    }
    const ByteView region = loc.chunk == kNoChunk ? s.file : ByteView(CachedChunk(s, loc.chunk));
    std::size_t pos = static_cast<std::size_t>(loc.offset);
    visit(ParseMessage(NextRecord(region, 0, &pos)));
  }
}

}  // namespace hexswarm::mcap
