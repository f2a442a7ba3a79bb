// The reader refuses truncated, corrupt and foreign files with what was
// wrong and where, and recovers interrupted recordings.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "hexswarm/record/crc32.h"
#include "hexswarm/record/mcap_reader.h"
#include "mcap_test_files.h"

namespace hexswarm::mcap {
namespace {

using Bytes = std::vector<std::uint8_t>;
using testing::WriteSample;

std::uint64_t Le64(const Bytes& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{b[at + i]} << (8 * i);
  return v;
}

void PutLe(Bytes* b, std::size_t at, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) (*b)[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// The error Open raises, or a failure when there is none.
McapError OpenError(const Bytes& file, McapReadOptions options = {}) {
  try {
    McapReader::Open(file, options);
  } catch (const McapError& e) {
    return e;
  }
  ADD_FAILURE() << "the file was accepted";
  return McapError(0, "", "none");
}

// The offset of the first record with this opcode after the header.
std::size_t FindRecord(const Bytes& file, Opcode op) {
  std::size_t pos = 8;
  while (pos + 9 <= file.size()) {
    if (file[pos] == static_cast<std::uint8_t>(op)) return pos;
    pos += 9 + static_cast<std::size_t>(Le64(file, pos + 1));
  }
  return 0;
}

bool Contains(const McapError& e, const std::string& text) {
  return std::string(e.what()).find(text) != std::string::npos;
}

TEST(McapReaderErrors, RefusesAForeignFile) {
  const Bytes png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13};
  const McapError e = OpenError(png);
  EXPECT_EQ(e.offset(), 0u);
  EXPECT_EQ(e.exit_code(), ExitCode::kBadInput);
  EXPECT_TRUE(Contains(e, "not an MCAP file")) << e.what();
  EXPECT_TRUE(Contains(OpenError(Bytes{}), "not an MCAP file"));
  Bytes v1 = WriteSample(Compression::kZstd, 3);
  v1[5] = '1';
  EXPECT_EQ(OpenError(v1).offset(), 5u);
}

TEST(McapReaderErrors, RefusesATruncatedFileAndNamesRecovery) {
  Bytes file = WriteSample(Compression::kZstd, 20);
  file.resize(file.size() - 100);
  const McapError e = OpenError(file);
  EXPECT_TRUE(Contains(e, "recovery mode")) << e.what();
}

TEST(McapReaderErrors, NamesTheChunkWhoseCrcIsWrong) {
  Bytes file = WriteSample(Compression::kLz4, 20);
  const std::size_t chunk = FindRecord(file, Opcode::kChunk);
  ASSERT_NE(chunk, 0u);
  // uncompressed_crc sits after the opcode, length and three uint64.
  file[chunk + 9 + 24] ^= 0x01;
  const McapError e = OpenError(file);
  EXPECT_EQ(e.offset(), chunk);
  EXPECT_EQ(e.record(), "Chunk");
  EXPECT_TRUE(Contains(e, "uncompressed_crc")) << e.what();
}

TEST(McapReaderErrors, NamesARecordLengthPastTheEnd) {
  Bytes file = WriteSample(Compression::kNone, 5);
  const std::size_t meta = FindRecord(file, Opcode::kMetadata);
  PutLe(&file, meta + 1, std::uint64_t{1} << 40, 8);
  const McapError e = OpenError(file);
  EXPECT_EQ(e.offset(), meta);
  EXPECT_EQ(e.record(), "Metadata");
  EXPECT_TRUE(Contains(e, "runs past the end")) << e.what();
}

TEST(McapReaderErrors, DataSectionAndSummaryCrcsAreChecked) {
  Bytes file = WriteSample(Compression::kNone, 5);
  // A byte of a message payload in the (uncompressed) first chunk: the chunk
  // CRC fails first. Fix the chunk CRC, and the data section CRC fails.
  const std::size_t chunk = FindRecord(file, Opcode::kChunk);
  const std::size_t records = chunk + 9 + 8 * 3 + 4 + 4 + 8;  // "" compression
  const std::size_t size = static_cast<std::size_t>(Le64(file, chunk + 9 + 16));
  file[records + size - 1] ^= 0x40;
  EXPECT_TRUE(Contains(OpenError(file), "uncompressed_crc"));
  PutLe(&file, chunk + 9 + 24, ComputeCrc32(ByteView(file.data() + records, size)), 4);
  const McapError e = OpenError(file);
  EXPECT_EQ(e.record(), "Data End") << e.what();

  Bytes summary = WriteSample(Compression::kNone, 5);
  const std::size_t footer = summary.size() - 8 - 29;
  const std::size_t summary_start = static_cast<std::size_t>(Le64(summary, footer + 9));
  summary[summary_start + 12] ^= 0x01;
  const McapError s = OpenError(summary);
  EXPECT_EQ(s.record(), "Footer");
  EXPECT_TRUE(Contains(s, "summary_crc")) << s.what();
}

TEST(McapReaderErrors, ALyingUncompressedSizeAllocatesNothing) {
  for (Compression c : {Compression::kZstd, Compression::kLz4}) {
    Bytes file = WriteSample(c, 5);
    const std::size_t chunk = FindRecord(file, Opcode::kChunk);
    PutLe(&file, chunk + 9 + 16, std::uint64_t{1} << 40, 8);  // 1 TiB
    EXPECT_TRUE(Contains(OpenError(file), "exceeds the limit")) << CompressionName(c);
    McapReadOptions huge;
    huge.max_chunk_size = ~std::uint64_t{0};
    const McapError e = OpenError(file, huge);
    EXPECT_TRUE(Contains(e, "decompresses to")) << e.what();
  }
}

TEST(McapReaderErrors, RecoveryReadsEveryCompleteChunk) {
  Bytes file = WriteSample(Compression::kZstd, 40);
  const McapReader whole = McapReader::Open(file);
  const std::size_t data_end = FindRecord(file, Opcode::kDataEnd);
  ASSERT_NE(data_end, 0u);
  // Cut just after each chunk's message indexes, and one byte before.
  for (const ChunkIndex& c : whole.chunk_indexes()) {
    const std::size_t end =
        static_cast<std::size_t>(c.chunk_start_offset + c.chunk_length + c.message_index_length);
    const Bytes cut(file.begin(), file.begin() + static_cast<long>(end));
    EXPECT_THROW(McapReader::Open(cut), McapError);
    McapReadOptions recover;
    recover.mode = ReadMode::kRecover;
    const McapReader r = McapReader::Open(cut, recover);
    EXPECT_FALSE(r.report().complete);
    EXPECT_EQ(r.report().valid_bytes, end);
    EXPECT_FALSE(r.report().stopped.empty());
    EXPECT_EQ(r.report().stopped.find("recovery mode"), std::string::npos) << r.report().stopped;
    std::uint64_t chunks = 0;
    std::uint64_t messages = 0;
    for (const ChunkIndex& k : whole.chunk_indexes()) {
      if (k.chunk_start_offset < end) ++chunks;
    }
    r.ForEachMessage([&](const MessageView&) { ++messages; });
    EXPECT_EQ(r.report().chunks, chunks);
    EXPECT_EQ(r.report().messages, messages);
    EXPECT_EQ(r.statistics().message_count, messages);

    const Bytes short_cut(
        file.begin(), file.begin() + static_cast<long>(c.chunk_start_offset + c.chunk_length - 1));
    const McapReader s = McapReader::Open(short_cut, recover);
    EXPECT_EQ(s.report().chunks, chunks - 1);
    EXPECT_LE(s.report().valid_bytes, c.chunk_start_offset);
  }
  McapReadOptions recover;
  recover.mode = ReadMode::kRecover;
  const McapReader complete = McapReader::Open(file, recover);
  EXPECT_TRUE(complete.report().complete);
  EXPECT_TRUE(complete.report().stopped.empty());
}

TEST(McapReaderErrors, RecoveryStillRefusesAForeignFile) {
  McapReadOptions recover;
  recover.mode = ReadMode::kRecover;
  EXPECT_THROW(McapReader::Open(Bytes(64, 0), recover), McapError);
}

}  // namespace
}  // namespace hexswarm::mcap
