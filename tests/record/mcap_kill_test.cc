// A recording whose process is killed with SIGKILL stays readable up to its
// last complete chunk: a child process writes, then kills itself mid-chunk.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "hexswarm/record/mcap_reader.h"
#include "hexswarm/record/mcap_writer.h"

namespace hexswarm::mcap {
namespace {

// The child: writes until 5 chunks are complete and 3 more messages sit in
// the open chunk, tells the parent how many messages the complete chunks
// hold, and dies without closing anything.
[[noreturn]] void RecordAndDie(const std::string& path, int report_fd) {
  McapWriterOptions options;
  options.chunk_size = 4096;
  McapWriter w(std::make_unique<FileSink>(path), options);
  w.WriteMetadata(Metadata{"run", {{"scenario", "kill"}}});
  const std::uint16_t c = w.AddChannel(0, "/frames", "json");
  std::uint64_t in_complete_chunks = 0;
  int after = -1;
  for (std::uint64_t i = 0;; ++i) {
    const std::string m = R"({"step":)" + std::to_string(i) + R"(,"pad":"0123456789abcdef"})";
    w.Write(c, i, i, ByteView(reinterpret_cast<const std::uint8_t*>(m.data()), m.size()));
    if (after < 0 && w.statistics().chunk_count == 5) {
      in_complete_chunks = i + 1;
      after = 0;
    } else if (after >= 0 && ++after == 3) {
      break;
    }
  }
  if (::write(report_fd, &in_complete_chunks, sizeof in_complete_chunks) !=
      static_cast<ssize_t>(sizeof in_complete_chunks)) {
    _exit(3);
  }
  ::raise(SIGKILL);
  _exit(4);  // not reached
}

TEST(McapKill, AKilledRecordingKeepsItsCompleteChunks) {
  const std::string path =
      ::testing::TempDir() + "/hexswarm_mcap_kill_" + std::to_string(::getpid()) + ".mcap";
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(fds[0]);
    RecordAndDie(path, fds[1]);
  }
  ::close(fds[1]);
  std::uint64_t expected = 0;
  ASSERT_EQ(::read(fds[0], &expected, sizeof expected), static_cast<ssize_t>(sizeof expected));
  ::close(fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  EXPECT_THROW(McapReader::OpenFile(path), McapError);
  McapReadOptions recover;
  recover.mode = ReadMode::kRecover;
  const McapReader r = McapReader::OpenFile(path, recover);
  EXPECT_FALSE(r.report().complete);
  EXPECT_EQ(r.report().chunks, 5u);
  EXPECT_EQ(r.report().messages, expected);
  ASSERT_EQ(r.metadata().size(), 1u);
  EXPECT_EQ(r.metadata()[0].values.at("scenario"), "kill");
  std::uint64_t next = 0;
  r.ForEachMessage([&](const MessageView& m) { EXPECT_EQ(m.log_time, next++); });
  EXPECT_EQ(next, expected);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace hexswarm::mcap
