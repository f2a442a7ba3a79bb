// A run's row of runs.csv: written and read back, a cut row refused.
#include "hexswarm/sweep/sweep_record.h"

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/sweep/csv.h"

namespace hexswarm::sweep {
namespace {

RunMetrics Metrics() {
  RunMetrics m;
  m.finished = true;
  m.steps = 59;
  m.free_cells = 200;
  m.redundant_visits = 37;
  m.total_visits = 237;
  return m;
}

TEST(SweepRecordTest, ARowReadsBackItsRunAndResults) {
  const SweepPreset preset = GetPreset("tiny");
  RunSpec run;
  run.cell = 1;
  run.phase = Phase::kHeldout;
  run.param_id = 1;
  run.seed = 1002;
  const ParamSet params = ParamSetsFor(preset.cells[1].algorithm, preset.grid)[1];
  const std::string line = FormatRow(preset, run, params, Metrics(), "width=16;note=a,\"b\"");
  RunRow row;
  ASSERT_TRUE(ParseRow(line, &row)) << line;
  EXPECT_EQ(row.key, RunKey(preset, run));
  EXPECT_EQ(row.run.cell, 1);
  EXPECT_EQ(row.run.phase, Phase::kHeldout);
  EXPECT_EQ(row.run.param_id, 1);
  EXPECT_EQ(row.run.seed, 1002u);
  EXPECT_TRUE(row.finished);
  EXPECT_EQ(row.free_cells, 200);
  EXPECT_EQ(row.redundant_visits, 37u);
  // A scenario text with a comma and quotes stays one field.
  const auto fields = ParseCsvRecord(line);
  ASSERT_TRUE(fields.has_value());
  ASSERT_EQ(fields->size(), CsvColumns().size());
  EXPECT_EQ(fields->back(), "width=16;note=a,\"b\"");
}

TEST(SweepRecordTest, RefusesTheHeaderAndACutRow) {
  const SweepPreset preset = GetPreset("tiny");
  const std::string line = FormatRow(preset, RunSpec{}, ParamSet{}, Metrics(), "width=16");
  RunRow row;
  EXPECT_FALSE(ParseRow(CsvHeader(), &row));
  EXPECT_FALSE(ParseRow(line.substr(0, line.size() / 2), &row));
  EXPECT_FALSE(ParseRow("", &row));
}

TEST(SweepRecordTest, PhasesHaveStableNames) {
  for (Phase p : {Phase::kSelection, Phase::kHeldout, Phase::kHeldoutMtbf, Phase::kHeldoutSubarea}) {
    EXPECT_EQ(ParsePhase(ToString(p)), p);
  }
  EXPECT_THROW(ParsePhase("warmup"), Error);
}

}  // namespace
}  // namespace hexswarm::sweep
