#include "hexswarm/record/byte_sink.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hexswarm/record/mcap_error.h"

namespace hexswarm::mcap {
namespace {

[[noreturn]] void FailIo(const std::string& what, const std::string& path) {
  throw McapError(0, "", what + " '" + path + "': " + std::strerror(errno), ExitCode::kFailure);
}

}  // namespace

FileSink::FileSink(const std::string& path, bool sync) : path_(path), sync_(sync) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) FailIo("cannot create", path);
}

FileSink::~FileSink() {
  if (fd_ >= 0) ::close(fd_);
}

void FileSink::Write(ByteView bytes) {
  std::size_t done = 0;
  while (done < bytes.size) {
    const ssize_t n = ::write(fd_, bytes.data + done, bytes.size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) FailIo("cannot write", path_);
    done += static_cast<std::size_t>(n);
  }
}

void FileSink::Flush() {
  if (sync_ && ::fdatasync(fd_) != 0) FailIo("cannot sync", path_);
}

}  // namespace hexswarm::mcap
