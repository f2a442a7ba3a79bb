#include "live_view_sink.h"

namespace hexswarm::cli {

std::uint32_t LiveViewSink::AddChannel(const run_record::ChannelSpec& spec) {
  view::ViewChannel c;
  c.topic = spec.topic;
  c.encoding = spec.message_encoding;
  c.schema_name = spec.schema_name;
  c.schema = std::string(spec.schema);
  c.schema_encoding = spec.schema_encoding;
  return feed_->AddChannel(std::move(c));
}

void LiveViewSink::Write(std::uint32_t channel, std::uint64_t log_time, const std::uint8_t* data,
                         std::size_t size) {
  feed_->Publish(channel, log_time, view::MakePayload(data, size));
}

void LiveViewSink::WriteMetadata(const std::string& name,
                                 const std::map<std::string, std::string>& values) {
  if (name != "hexswarm" && name != "result") return;
  for (const auto& [key, value] : values) {
    if (key != "metrics") feed_->SetMetadata(key, value);
  }
}

}  // namespace hexswarm::cli
