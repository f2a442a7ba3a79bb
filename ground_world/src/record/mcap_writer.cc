#include "hexswarm/record/mcap_writer.h"

#include <algorithm>
#include <string>

#include "byte_io.h"
#include "compression.h"
#include "hexswarm/record/mcap_error.h"
#include "mcap_records.h"

namespace hexswarm::mcap {

McapWriter::McapWriter(std::unique_ptr<ByteSink> sink, McapWriterOptions options)
    : sink_(std::move(sink)),
      options_(std::move(options)),
      compressor_(
          std::make_unique<ChunkCompressor>(options_.compression, options_.compression_level)) {
  ByteWriter w(&out_);
  w.Raw(ByteView(kMagic, sizeof kMagic));
  WriteHeader(w, Header{options_.profile, options_.library});
  Emit();
  sink_->Flush();
}

McapWriter::~McapWriter() {
  if (closed_ || failed_) return;
  try {
    Close();
  } catch (const McapError&) {  // NOLINT(bugprone-empty-catch): see the header
  }
}

void McapWriter::CheckOpen() const {
  if (failed_)
    throw McapError(file_offset_, "", "the writer failed before; it takes no more",
                    ExitCode::kFailure);
  if (closed_) throw McapError(file_offset_, "", "the writer is closed", ExitCode::kFailure);
}

void McapWriter::Emit() {
  try {
    sink_->Write(out_);
  } catch (...) {
    failed_ = true;
    throw;
  }
  if (!closed_) data_crc_.Update(out_);
  file_offset_ += out_.size();
  out_.clear();
}

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                                    ByteView data) {
  CheckOpen();
  if (schemas_.size() >= 0xFFFF)
    throw McapError(file_offset_, "Schema", "too many schemas", ExitCode::kFailure);
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data.ToVector()};
  ByteWriter w(&chunk_);
  WriteSchema(w, s);
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const KeyValues& metadata) {
  CheckOpen();
  if (schema_id > schemas_.size()) {
    throw McapError(file_offset_, "Channel", "unknown schema id " + std::to_string(schema_id),
                    ExitCode::kFailure);
  }
  if (channels_.size() >= 0xFFFF)
    throw McapError(file_offset_, "Channel", "too many channels", ExitCode::kFailure);
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding,
            metadata};
  ByteWriter w(&chunk_);
  WriteChannel(w, c);
  channels_.push_back(std::move(c));
  channel_state_.emplace_back();
  return channels_.back().id;
}

void McapWriter::Write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                       ByteView data) {
  CheckOpen();
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw McapError(file_offset_, "Message", "unknown channel id " + std::to_string(channel_id),
                    ExitCode::kFailure);
  }
  MessageView m;
  m.channel_id = channel_id;
  m.sequence = channel_state_[channel_id - 1].next_sequence++;
  m.log_time = log_time;
  m.publish_time = publish_time;
  m.data = data;
  AppendToChunk(m);
}

void McapWriter::Write(const MessageView& message) {
  CheckOpen();
  if (message.channel_id == 0 || message.channel_id > channels_.size()) {
    throw McapError(file_offset_, "Message",
                    "unknown channel id " + std::to_string(message.channel_id), ExitCode::kFailure);
  }
  channel_state_[message.channel_id - 1].next_sequence = message.sequence + 1;
  AppendToChunk(message);
}

void McapWriter::AppendToChunk(const MessageView& m) {
  ChannelState& channel = channel_state_[m.channel_id - 1];
  channel.chunk_entries.emplace_back(m.log_time, chunk_.size());
  ++channel.messages;
  ByteWriter w(&chunk_);
  WriteMessage(w, m);
  if (!chunk_has_messages_) {
    chunk_start_time_ = chunk_end_time_ = m.log_time;
    chunk_has_messages_ = true;
  }
  chunk_start_time_ = std::min(chunk_start_time_, m.log_time);
  chunk_end_time_ = std::max(chunk_end_time_, m.log_time);
  if (stats_.message_count == 0) stats_.message_start_time = stats_.message_end_time = m.log_time;
  stats_.message_start_time = std::min(stats_.message_start_time, m.log_time);
  stats_.message_end_time = std::max(stats_.message_end_time, m.log_time);
  ++stats_.message_count;
  if (chunk_.size() >= options_.chunk_size ||
      (options_.chunk_span_ns > 0 && chunk_end_time_ - chunk_start_time_ >= options_.chunk_span_ns)) {
    CloseChunk();
  }
}

void McapWriter::CloseChunk() {
  CheckOpen();
  if (chunk_.empty()) return;
  const bool compress = options_.compression != Compression::kNone;
  if (compress) compressor_->Compress(chunk_, &compressed_);
  const ByteView records = compress ? ByteView(compressed_) : ByteView(chunk_);
  ChunkHead head;
  head.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  head.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  head.uncompressed_size = chunk_.size();
  head.uncompressed_crc = ComputeCrc32(chunk_);
  head.compression = std::string(CompressionName(options_.compression));

  ChunkIndex index;
  index.message_start_time = head.message_start_time;
  index.message_end_time = head.message_end_time;
  index.chunk_start_offset = file_offset_;
  index.compression = head.compression;
  index.compressed_size = records.size;
  index.uncompressed_size = chunk_.size();
  ByteWriter w(&out_);
  WriteChunk(w, head, records);
  index.chunk_length = out_.size();
  for (std::size_t i = 0; i < channel_state_.size(); ++i) {
    auto& entries = channel_state_[i].chunk_entries;
    if (entries.empty()) continue;
    const auto by_time = [](const auto& a, const auto& b) { return a.first < b.first; };
    if (!std::is_sorted(entries.begin(), entries.end(), by_time)) {
      std::stable_sort(entries.begin(), entries.end(), by_time);
    }
    const auto channel = static_cast<std::uint16_t>(i + 1);
    index.message_index_offsets[channel] = file_offset_ + out_.size();
    WriteMessageIndex(w, channel, entries);
    entries.clear();
  }
  index.message_index_length = out_.size() - index.chunk_length;
  Emit();
  sink_->Flush();
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::WriteMetadata(const Metadata& metadata) {
  CheckOpen();
  ByteWriter w(&out_);
  mcap::WriteMetadata(w, metadata);
  metadata_indexes_.push_back(MetadataIndex{file_offset_, out_.size(), metadata.name});
  ++stats_.metadata_count;
  Emit();
  sink_->Flush();
}

void McapWriter::Close() {
  CheckOpen();
  CloseChunk();
  ByteWriter w(&out_);
  WriteDataEnd(w, data_crc_.Value());
  closed_ = true;  // from here on, bytes are not part of the data section
  Emit();
  WriteSummary();
  sink_->Flush();
}

void McapWriter::WriteSummaryGroups(std::vector<SummaryOffset>* offsets) {
  ByteWriter w(&out_);
  auto group = [&](Opcode op, auto&& write_all) {
    const std::size_t start = out_.size();
    write_all();
    if (out_.size() > start) {
      offsets->push_back(
          SummaryOffset{static_cast<std::uint8_t>(op), file_offset_ + start, out_.size() - start});
    }
  };
  group(Opcode::kSchema, [&] {
    for (const auto& s : schemas_) WriteSchema(w, s);
  });
  group(Opcode::kChannel, [&] {
    for (const auto& c : channels_) WriteChannel(w, c);
  });
  group(Opcode::kStatistics, [&] { WriteStatistics(w, stats_); });
  group(Opcode::kChunkIndex, [&] {
    for (const auto& c : chunk_indexes_) WriteChunkIndex(w, c);
  });
  group(Opcode::kMetadataIndex, [&] {
    for (const auto& m : metadata_indexes_) WriteMetadataIndex(w, m);
  });
}

void McapWriter::WriteSummary() {
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  for (std::size_t i = 0; i < channel_state_.size(); ++i) {
    if (channel_state_[i].messages > 0) {
      stats_.channel_message_counts[static_cast<std::uint16_t>(i + 1)] = channel_state_[i].messages;
    }
  }
  const std::uint64_t summary_start = file_offset_;
  std::vector<SummaryOffset> offsets;
  WriteSummaryGroups(&offsets);
  const std::uint64_t summary_offset_start = file_offset_ + out_.size();
  ByteWriter w(&out_);
  for (const auto& o : offsets) WriteSummaryOffset(w, o);
  Footer footer{summary_start, summary_offset_start, 0};
  WriteFooter(w, footer);
  // The summary CRC covers everything from the summary's start up to the
  // Footer's summary_crc field.
  footer.summary_crc = ComputeCrc32(ByteView(out_.data(), out_.size() - 4));
  out_.resize(out_.size() - kFooterRecordSize);
  WriteFooter(w, footer);
  w.Raw(ByteView(kMagic, sizeof kMagic));
  Emit();
}

}  // namespace hexswarm::mcap
