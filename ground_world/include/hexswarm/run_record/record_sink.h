// Where a run recorder's channels and messages go: an MCAP file
// (McapRecordSink), a live view (the cli's LiveFeed sink), or both. Each
// message is encoded once and handed to every sink.
#ifndef HEXSWARM_RUN_RECORD_RECORD_SINK_H_
#define HEXSWARM_RUN_RECORD_RECORD_SINK_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "hexswarm/record/mcap_writer.h"

namespace hexswarm::run_record {

struct ChannelSpec {
  std::string topic;
  std::string message_encoding;  // "json", "cdr"
  std::string schema_name;       // "foxglove.Grid", "hexswarm::msg::Tick"
  std::string schema_encoding;   // "jsonschema", "omgidl"
  std::string_view schema;       // its text (lives as long as the program)
  std::map<std::string, std::string> metadata;  // domain, partition, vendor
};

class RecordSink {
 public:
  virtual ~RecordSink() = default;
  // Returns the sink's id of the channel.
  virtual std::uint32_t AddChannel(const ChannelSpec& spec) = 0;
  virtual void Write(std::uint32_t channel, std::uint64_t log_time, const std::uint8_t* data,
                     std::size_t size) = 0;
  virtual void WriteMetadata(const std::string& name,
                             const std::map<std::string, std::string>& values) {
    (void)name;
    (void)values;
  }
  // The run is over (or interrupted): finish what is written.
  virtual void Close() {}
};

// An MCAP file (zstd chunks of 1 MiB; each schema once).
class McapRecordSink : public RecordSink {
 public:
  // Throws McapError when the file cannot be created.
  explicit McapRecordSink(const std::string& path, mcap::McapWriterOptions options = {});
  std::uint32_t AddChannel(const ChannelSpec& spec) override;
  void Write(std::uint32_t channel, std::uint64_t log_time, const std::uint8_t* data,
             std::size_t size) override;
  void WriteMetadata(const std::string& name,
                     const std::map<std::string, std::string>& values) override;
  void Close() override;
  std::uint64_t bytes_written() const { return writer_.bytes_written(); }
  const mcap::Statistics& statistics() const { return writer_.statistics(); }

 private:
  mcap::McapWriter writer_;
  std::map<std::string, std::uint16_t> schemas_;  // by name
};

}  // namespace hexswarm::run_record

#endif  // HEXSWARM_RUN_RECORD_RECORD_SINK_H_
