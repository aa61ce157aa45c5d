#include <gtest/gtest.h>

#include "aria_test_util.hpp"
#include "gazecast/data/aria/csv_table.hpp"
#include "gazecast/data/aria/eye_gaze.hpp"

namespace gazecast::aria {
namespace {

TEST(AriaCsvTable, KeepsLineNumbersAndFindsColumnsByName) {
  const CsvTable table = CsvTable::FromText("a,b,c\r\n1,2,3\r\n\r\n4,5,6\n", "t.csv");
  ASSERT_EQ(table.Rows().size(), 2u);
  EXPECT_EQ(table.Rows()[0].line, 2);
  EXPECT_EQ(table.Rows()[1].line, 4);  // the blank line 3 is skipped but counted
  EXPECT_EQ(table.RequireColumn("c"), 2u);
  EXPECT_FALSE(table.HasColumn("d"));
  try {
    table.RequireColumn("d");
    FAIL() << "expected a CsvError";
  } catch (const CsvError& e) {
    EXPECT_STREQ(e.what(), "t.csv:1: missing column d");
  }
  EXPECT_THROW(CsvTable::FromText("\n\n", "empty.csv"), CsvError);
  EXPECT_THROW(CsvTable::Read("/nonexistent/file.csv"), CsvError);
}

TEST(AriaCsvTable, RowReaderNamesFileLineAndColumn) {
  const CsvTable table = CsvTable::FromText("n,i,o\n1.5,7,\nx,7,1\n1,7.5,1\nnan,7,1\n1,7\n", "r.csv");
  auto message = [&](size_t row, auto read) -> std::string {
    try {
      read(RowReader(table, table.Rows()[row]));
    } catch (const CsvError& e) {
      return e.what();
    }
    return "";
  };
  const RowReader good(table, table.Rows()[0]);
  EXPECT_DOUBLE_EQ(good.Number(0), 1.5);
  EXPECT_EQ(good.Integer(1), 7);
  EXPECT_FALSE(good.OptionalNumber(2).has_value());
  EXPECT_EQ(message(0, [](const RowReader& r) { r.Number(2); }),
            "r.csv:2: column o: empty value, expected a number");
  EXPECT_EQ(message(1, [](const RowReader& r) { r.Number(0); }), "r.csv:3: column n: 'x' is not a number");
  EXPECT_EQ(message(2, [](const RowReader& r) { r.Integer(1); }),
            "r.csv:4: column i: '7.5' is not an integer");
  EXPECT_EQ(message(3, [](const RowReader& r) { r.Number(0); }),
            "r.csv:5: column n: 'nan' is not a finite number");
  EXPECT_EQ(message(4, [](const RowReader&) {}), "r.csv:6: expected 3 columns, got 2");
}

// Bad rows in a real layout: skipped and reported with their line numbers, or fatal under kFail.
TEST(AriaCsvTable, BadGazeRowsAreReportedWithTheirLineNumbers) {
  test::ScratchDir dir("aria_csv");
  const std::string path = dir.Write("generalized_eye_gaze.csv",
                                     "tracking_timestamp_us,yaw_rads_cpf,pitch_rads_cpf,yaw_low_rads_cpf,"
                                     "pitch_low_rads_cpf,yaw_high_rads_cpf,"
                                     "pitch_high_rads_cpf,depth_m,session_uid\n"
                                     "100,0.1,0.2,0,0,0,0,,s\n"       // line 2: good, empty depth
                                     "200,0.1x,0.2,0,0,0,0,,s\n"      // line 3: malformed number
                                     "300,0.1,0.2,0,0,0,0,s\n"        // line 4: a column short
                                     "400,NaN,0.2,0,0,0,0,1.0,s\n"    // line 5: NaN
                                     "500,0.1,0.2,0,0,0,0,1.0,s\n");  // line 6: good
  const EyeGazeData data = ReadEyeGaze(path, BadRowPolicy::kSkip);
  ASSERT_EQ(data.samples.size(), 2u);
  EXPECT_EQ(data.report.rows_read, 2u);
  ASSERT_EQ(data.report.skipped_rows.size(), 3u);
  EXPECT_EQ(data.report.skipped_rows[0], path + ":3: column yaw_rads_cpf: '0.1x' is not a number");
  EXPECT_EQ(data.report.skipped_rows[1], path + ":4: expected 9 columns, got 8");
  EXPECT_EQ(data.report.skipped_rows[2], path + ":5: column yaw_rads_cpf: 'NaN' is not a finite number");
  EXPECT_FALSE(data.samples[0].depth_m.has_value());
  EXPECT_DOUBLE_EQ(*data.samples[1].depth_m, 1.0);
  try {
    ReadEyeGaze(path, BadRowPolicy::kFail);
    FAIL() << "expected a CsvError";
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: column yaw_rads_cpf: '0.1x' is not a number");
  }
}

}  // namespace
}  // namespace gazecast::aria
