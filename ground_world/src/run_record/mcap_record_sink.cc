#include "hexswarm/record/byte_sink.h"
#include "hexswarm/run_record/record_sink.h"

namespace hexswarm::run_record {

McapRecordSink::McapRecordSink(const std::string& path, mcap::McapWriterOptions options)
    : writer_(std::make_unique<mcap::FileSink>(path), options) {}

std::uint32_t McapRecordSink::AddChannel(const ChannelSpec& spec) {
  auto schema = schemas_.find(spec.schema_name);
  if (schema == schemas_.end()) {
    const mcap::ByteView text(reinterpret_cast<const std::uint8_t*>(spec.schema.data()),
                              spec.schema.size());
    schema = schemas_
                 .emplace(spec.schema_name,
                          writer_.AddSchema(spec.schema_name, spec.schema_encoding, text))
                 .first;
  }
  return writer_.AddChannel(schema->second, spec.topic, spec.message_encoding,
                            mcap::KeyValues(spec.metadata.begin(), spec.metadata.end()));
}

void McapRecordSink::Write(std::uint32_t channel, std::uint64_t log_time, const std::uint8_t* data,
                           std::size_t size) {
  writer_.Write(static_cast<std::uint16_t>(channel), log_time, log_time, mcap::ByteView(data, size));
}

void McapRecordSink::WriteMetadata(const std::string& name,
                                   const std::map<std::string, std::string>& values) {
  writer_.WriteMetadata({name, mcap::KeyValues(values.begin(), values.end())});
}

void McapRecordSink::Close() { writer_.Close(); }

}  // namespace hexswarm::run_record
