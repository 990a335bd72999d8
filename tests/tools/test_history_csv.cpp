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

// The typed summary round-trips through its JSON: every typed field and the
// stages' figures come back as written; the schema version is recorded, a
// newer one is refused and a file without one reads as version 1.
TEST(SummaryJson, TypedSummaryRoundTripsAndCarriesItsSchemaVersion) {
  foisph::cases::RunSummary s;
  s.scene = "cases/scenes/bird_plate.toml";
  s.status = "aborted";
  s.reason = "time step collapsed";
  s.particles = 5400;
  s.steps = 1274;
  s.pitch_m = 8e-3;
  s.impulse_Ns = 570.3;
  s.peak_force_filtered_N = 3.7e6;
  s.stage_seconds["sph_rates"] = 1.25;
  s.bodies.push_back({"bird", 5400, 8e-3, 4.6e-4, 0.114, 0.228, 2.3e-3, 0.0102});
  s.figures["shells"] = nlohmann::json::array({{{"name", "plate"}}});
  const nlohmann::json j = foisph::cases::to_json(s);
  EXPECT_EQ(j["schema_version"], foisph::cases::kSummarySchemaVersion);
  EXPECT_FALSE(j.contains("filter_skipped"));  // optional fields only when set
  const foisph::cases::RunSummary r = foisph::cases::run_summary_from_json(j);
  EXPECT_EQ(foisph::cases::to_json(r), j);
  EXPECT_EQ(r.reason.value(), "time step collapsed");
  EXPECT_EQ(r.bodies.at(0).particles, 5400u);
  EXPECT_EQ(r.figures["shells"][0]["name"], "plate");

  nlohmann::json newer = j;
  newer["schema_version"] = foisph::cases::kSummarySchemaVersion + 1;
  EXPECT_THROW(foisph::cases::run_summary_from_json(newer), std::runtime_error);
  nlohmann::json older = j;
  older.erase("schema_version");
  EXPECT_EQ(foisph::cases::run_summary_from_json(older).schema_version, 1);
  nlohmann::json wrong = j;
  wrong["steps"] = "many";
  EXPECT_THROW(foisph::cases::run_summary_from_json(wrong), std::runtime_error);
}
