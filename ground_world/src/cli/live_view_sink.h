// A run recorder's sink that feeds a live view (hexswarm::view::LiveFeed):
// the same channels and bytes as the recording, published as they come.
#ifndef HEXSWARM_GROUND_WORLD_CLI_LIVE_VIEW_SINK_H_
#define HEXSWARM_GROUND_WORLD_CLI_LIVE_VIEW_SINK_H_

#include "hexswarm/run_record/record_sink.h"
#include "hexswarm/view/live_feed.h"

namespace hexswarm::cli {

class LiveViewSink : public run_record::RecordSink {
 public:
  explicit LiveViewSink(view::LiveFeed* feed) : feed_(feed) {}
  std::uint32_t AddChannel(const run_record::ChannelSpec& spec) override;
  void Write(std::uint32_t channel, std::uint64_t log_time, const std::uint8_t* data,
             std::size_t size) override;
  void WriteMetadata(const std::string& name,
                     const std::map<std::string, std::string>& values) override;

 private:
  view::LiveFeed* feed_;
};

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_LIVE_VIEW_SINK_H_
