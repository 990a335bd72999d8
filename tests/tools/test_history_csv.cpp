// Reading history.csv (format: header line, '#' comments, %.17g numbers).
#include <gtest/gtest.h>

#include <sstream>

#include "tools/verify/history_csv.h"
#include "tools/verify/summary_json.h"

using namespace foisph::verify;

TEST(HistoryCsv, ColumnsByName) {
  std::istringstream in(
      "# foisph history\n"
      "time_s,force_N,force_plate_N,kinetic_J,internal_J,contact_J,total_J\n"
      "0,0,0,64980,0,0,64980\n"
      "\n"
      "# a comment between rows\n"
      "1.0000000000000001e-05, 12345.678901234567 ,1e3,64000,900,80,64980\n");
  const CsvTable t = read_csv(in);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.names().size(), 7u);
  EXPECT_TRUE(t.has("force_plate_N"));
  EXPECT_FALSE(t.has("force"));
  EXPECT_EQ(t.column("force_N")[1], 12345.678901234567);  // %.17g round-trips exactly
  EXPECT_EQ(t.first()[1], 1.0000000000000001e-05);
  EXPECT_THROW(t.column("pressure_Pa"), std::out_of_range);
}

TEST(HistoryCsv, ErrorsNameTheLine) {
  std::istringstream short_row("time_s,force_N\n0,1\n2\n");
  try {
    read_csv(short_row, "h.csv");
    FAIL() << "no error for a short row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("h.csv:3"), std::string::npos) << e.what();
  }
  std::istringstream bad_number("time_s,force_N\n0,abc\n");
  EXPECT_THROW(read_csv(bad_number), std::runtime_error);
  std::istringstream empty("# nothing\n");
  EXPECT_THROW(read_csv(empty), std::runtime_error);
}

TEST(SummaryJson, MissingFileIsNotOk) { EXPECT_FALSE(summary_is_ok("/nonexistent/summary.json")); }
