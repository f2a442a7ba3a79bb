// Where an MCAP writer's bytes go: a file (each Write reaches the kernel at
// once, so a process killed with SIGKILL loses nothing written) or memory.
#ifndef HEXSWARM_RECORD_BYTE_SINK_H_
#define HEXSWARM_RECORD_BYTE_SINK_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hexswarm/record/mcap_types.h"

namespace hexswarm::mcap {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  // Writes all of `bytes` or throws McapError.
  virtual void Write(ByteView bytes) = 0;
  // Called after each complete chunk and at the end of the file.
  virtual void Flush() = 0;
};

// A file, created or truncated. Writes go straight to the file descriptor
// (no user-space buffer); with `sync`, Flush also waits for the disk
// (fdatasync), which only a power loss needs.
class FileSink : public ByteSink {
 public:
  explicit FileSink(const std::string& path, bool sync = false);
  ~FileSink() override;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  void Write(ByteView bytes) override;
  void Flush() override;

 private:
  std::string path_;
  int fd_ = -1;
  bool sync_;
};

class MemorySink : public ByteSink {
 public:
  explicit MemorySink(std::vector<std::uint8_t>* out) : out_(out) {}
  void Write(ByteView bytes) override {
    out_->insert(out_->end(), bytes.data, bytes.data + bytes.size);
  }
  void Flush() override {}

 private:
  std::vector<std::uint8_t>* out_;
};

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_BYTE_SINK_H_
