// CSV fields as RFC 4180 (and Python's csv module) write and read them.
#include "hexswarm/sweep/csv.h"

#include <gtest/gtest.h>

namespace hexswarm::sweep {
namespace {

TEST(CsvTest, QuotesOnlyWhatMustBeQuoted) {
  EXPECT_EQ(CsvField("whrnn-src/d4/16x16"), "whrnn-src/d4/16x16");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvRecord({"x", "", "y,z"}), "x,,\"y,z\"");
}

TEST(CsvTest, ReadsBackWhatItWrites) {
  const std::vector<std::string> fields = {"", "plain", "a,b", "\"quoted\"", "q\"in,side", ""};
  const auto back = ParseCsvRecord(CsvRecord(fields));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, fields);
  EXPECT_EQ(*ParseCsvRecord(""), std::vector<std::string>{""});
  EXPECT_EQ(*ParseCsvRecord("a,,b,"), (std::vector<std::string>{"a", "", "b", ""}));
}

TEST(CsvTest, RefusesARecordCutInsideAQuote) {
  EXPECT_FALSE(ParseCsvRecord("a,\"b,c").has_value());
  EXPECT_FALSE(ParseCsvRecord("a,\"b\"c").has_value());
}

}  // namespace
}  // namespace hexswarm::sweep
