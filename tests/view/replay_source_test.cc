// The replay source without a network: what it reads from a synthetic
// recording, its steps, seeking and the page's frame at a step.
#include "hexswarm/view/replay_source.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "hexswarm/record/mcap_error.h"
#include "hexswarm/record/mcap_reader.h"
#include "hexswarm/record/mcap_writer.h"
#include "synthetic_run.h"

namespace hexswarm::view {
namespace {

using nlohmann::json;
using view_test::SyntheticRun;

SyntheticRun SmallRun() { return view_test::Sized(6, 20, 12, 30); }

class ReplaySourceTest : public ::testing::Test {
 protected:
  SyntheticRun run_ = SmallRun();
  json expected_;
  view_test::TempRecording recording_{run_, "replay", &expected_};
  const std::string& path_ = recording_.path();
};

TEST_F(ReplaySourceTest, AdvertisesEveryChannelOfTheFileWithItsSchema) {
  ReplaySource source(path_);
  ASSERT_EQ(source.channels().size(), expected_["channels"].size());
  for (std::size_t i = 0; i < source.channels().size(); ++i) {
    const ViewChannel& c = source.channels()[i];
    const json& want = expected_["channels"][i];
    EXPECT_EQ(c.id, want["id"]);
    EXPECT_EQ(c.topic, want["topic"]);
    EXPECT_EQ(c.encoding, want["encoding"]);
    EXPECT_EQ(c.schema_name, want["schema_name"]);
    EXPECT_EQ(c.schema_encoding, want["schema_encoding"]);
    EXPECT_FALSE(c.schema.empty());
    EXPECT_EQ(c.latched, IsStateTopic(c.topic)) << c.topic;
    if (c.encoding == "cdr") {
      EXPECT_NE(c.schema.find("struct Observation"), std::string::npos);
    }
  }
  EXPECT_EQ(source.message_count(), expected_["messages"].get<std::size_t>());
  EXPECT_EQ(source.first_step(), 0);
  EXPECT_EQ(source.last_step(), run_.steps - 1);
  EXPECT_TRUE(source.warnings().empty());
}

TEST_F(ReplaySourceTest, FrameAtAStepShowsTheDronesWhereTheRecordingHasThem) {
  ReplaySource source(path_);
  for (int step : {0, 12, 29}) {
    const json f = json::parse(source.FrameJson(step));
    ASSERT_EQ(f["step"], step);
    const json& drones = f["scene"]["entities"][0];
    ASSERT_EQ(drones["id"], "drones");
    ASSERT_EQ(drones["spheres"].size(), std::size_t(run_.drones));
    for (int d = 0; d < run_.drones; ++d) {
      const view_test::Cell c = view_test::DroneCell(run_, d, step);
      EXPECT_DOUBLE_EQ(drones["spheres"][d]["pose"]["position"]["x"].get<double>(), c.x + 0.5);
      EXPECT_DOUBLE_EQ(drones["spheres"][d]["pose"]["position"]["y"].get<double>(), c.y + 0.5);
      const bool red = drones["spheres"][d]["color"]["r"].get<double>() > 0.5;
      EXPECT_EQ(red, !view_test::LinkUp(run_, d, step)) << "drone " << d << " step " << step;
    }
    EXPECT_EQ(f["metrics"]["coverage_percent"], expected_["steps"][step]["metrics"]["coverage_percent"]);
    EXPECT_EQ(f["curve"].size(), std::size_t(step + 1));
    EXPECT_EQ(f["grid"]["column_count"], run_.width);
  }
  EXPECT_EQ(json::parse(source.FrameJson(run_.link_down - 1))["events"].size(), 1u);  // run start
  const json f = json::parse(source.FrameJson(run_.link_up));
  ASSERT_EQ(f["events"].size(), 3u);  // run start, link down, link up
  EXPECT_EQ(f["events"][1]["message"], "drone 3: link down");
  EXPECT_EQ(f["events"][1]["step"], run_.link_down);
  EXPECT_EQ(f["events"][1]["level"], 3);  // warning
  EXPECT_EQ(f["events"][2]["step"], run_.link_up);
}

TEST_F(ReplaySourceTest, SeekPauseAndRate) {
  ReplaySource source(path_, ReplayOptions{2.0, false, true});
  json info = json::parse(source.InfoJson());
  EXPECT_EQ(info["mode"], "replay");
  EXPECT_EQ(info["playing"], false);
  EXPECT_EQ(info["step"], 0);
  EXPECT_EQ(info["first_step"], 0);
  EXPECT_EQ(info["last_step"], run_.steps - 1);
  EXPECT_EQ(info["rate"], 2.0);
  EXPECT_EQ(info["metadata"]["hexswarm"]["algorithm"], "synthetic");
  info = json::parse(source.Control({17, true, 4.0}));
  EXPECT_EQ(info["step"], 17);
  EXPECT_EQ(info["playing"], true);
  EXPECT_EQ(info["rate"], 4.0);
  EXPECT_EQ(json::parse(source.FrameJson(std::nullopt))["step"], 17);
  EXPECT_EQ(json::parse(source.Control({1000, std::nullopt, std::nullopt}))["step"], run_.steps - 1);
  EXPECT_THROW(ReplaySource(path_, ReplayOptions{0.0}), ViewError);
}

TEST_F(ReplaySourceTest, ReadsATruncatedRecordingUpToItsLastChunkAndRefusesAForeignFile) {
  run_.chunk_size = 8192;  // many chunks
  view_test::WriteSyntheticRecording(run_, path_);
  // Cut inside the middle chunk.
  const std::vector<mcap::ChunkIndex> chunks = mcap::McapReader::OpenFile(path_).chunk_indexes();
  ASSERT_GT(chunks.size(), 4u);
  std::filesystem::resize_file(path_, chunks[chunks.size() / 2].chunk_start_offset + 10);
  ReplaySource cut(path_);
  ASSERT_EQ(cut.warnings().size(), 1u);
  EXPECT_NE(cut.warnings()[0].find("incomplete"), std::string::npos) << cut.warnings()[0];
  EXPECT_GT(cut.message_count(), 0u);
  EXPECT_LT(cut.last_step(), run_.steps - 1);
  std::ofstream(path_, std::ios::trunc) << "this is not a recording\n";
  EXPECT_THROW(ReplaySource{path_}, mcap::McapError);
}

TEST(ReplaySourceNoMetrics, PlaysButCannotSeekWithoutSteps) {
  SyntheticRun run = SmallRun();
  view_test::TempRecording recording(run, "nometrics");
  const std::string& path = recording.path();
  {
    mcap::McapWriter w(std::make_unique<mcap::FileSink>(path));
    const std::uint16_t ch = w.AddChannel(0, "/world/grid", "json");
    const std::string text = "{}";
    w.Write(ch, 5, 5, mcap::ByteView(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    w.Close();
  }
  ReplaySource source(path);
  EXPECT_EQ(source.message_count(), 1u);
  EXPECT_EQ(source.first_step(), -1);
  try {
    source.Control({5, std::nullopt, std::nullopt});
    ADD_FAILURE() << "seeking without steps was accepted";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("no /world/metrics steps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hexswarm::view
