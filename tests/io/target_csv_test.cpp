// Tests of io/target_csv.hpp (and the cell reader it shares, io/csv_reader.hpp): the target form
// is told from the pose form by its header; columns in any order and units read to SI; an
// unsighted target is three empty cells; the canonical writer's output reads back; every bad
// input is reported at its file, line and column.
#include "hexapod/io/target_csv.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/input_limits.hpp"
#include "support/input_errors.hpp"

namespace hexapod::io::target_csv_test {
namespace {

constexpr double kMm = units::kMm;
// 15 significant digits of values up to ~2 m: 2e-15 m relative, far inside 1e-12 m.
constexpr double kRoundTrip_m = 1e-12;

const std::string kHeader =
    "pose_id,T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,T2_y_mm,T2_z_mm,T3_x_mm,T3_y_mm,T3_z_mm,"
    "L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n";
const std::string kRow = "P1,1,2,3,4,5,6,7,8,9,690,691,692,693,694,695\n";

TargetData read(const std::string& text) { return read_target_text(text, "t.csv"); }

std::string error_of(const std::string& text) {
  return support::input_error_of([&] { read(text); });
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

TEST(TargetCsv, IsToldFromThePoseFormByItsHeader) {
  EXPECT_TRUE(is_target_csv(kHeader + kRow));
  EXPECT_TRUE(is_target_csv("# a comment\n\n\xEF\xBB\xBF" + kHeader));
  EXPECT_TRUE(is_target_csv("\"B1_x_m\",L1_mm\n"));
  EXPECT_FALSE(is_target_csv("pose_id,x_mm,y_mm,z_mm,qw,qx,qy,qz,L1_mm\n"));
  EXPECT_FALSE(is_target_csv("L1_mm,T1_x\n"));  // no unit: not a target column
  EXPECT_FALSE(is_target_csv(""));
}

TEST(TargetCsv, ReadsColumnsInAnyOrderAndUnits) {
  const TargetData d = read(
      "# tracker export\n"
      "L6_um,T2_z_m,T2_y_m,T2_x_m,T1_x_m,T1_y_m,T1_z_m,T3_x_m,T3_y_m,T3_z_m,L1_um,L2_um,L3_um,"
      "L4_um,L5_um,weight\n"
      "6,0.3,0.2,0.1,1,2,3,-1,-2,-3,1,2,3,4,5,2.5\n");
  ASSERT_EQ(d.rows.size(), 1u);
  EXPECT_EQ(d.rows[0].pose_id, "1");  // the data row's number without a pose_id
  EXPECT_EQ(d.rows[0].line, 3);
  EXPECT_EQ(d.platform_targets, 3);
  EXPECT_EQ(d.base_targets, 0);
  const TargetMeasurement& m = d.measurements[0];
  EXPECT_EQ(*m.platform_tracker[0], Vec3<double>(1, 2, 3));
  EXPECT_EQ(*m.platform_tracker[1], Vec3<double>(0.1, 0.2, 0.3));
  EXPECT_EQ(m.readings[5], 6 * units::kUm);
  EXPECT_EQ(m.readings[0], 1 * units::kUm);
  EXPECT_EQ(m.weight, 2.5);
}

TEST(TargetCsv, AnUnsightedTargetIsThreeEmptyCells) {
  const TargetData d = read(
      "T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,T2_y_mm,T2_z_mm,T3_x_mm,T3_y_mm,T3_z_mm,T4_x_mm,T4_y_mm,"
      "T4_z_mm,B1_x_mm,B1_y_mm,B1_z_mm,B2_x_mm,B2_y_mm,B2_z_mm,B3_x_mm,B3_y_mm,B3_z_mm,L1_mm,"
      "L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
      "1,2,3,4,5,6,7,8,9,,,,1,1,1,2,2,2,3,3,3,1,2,3,4,5,6\n"
      ",,,4,5,6,7,8,9,1,2,3,,,,2,2,2,3,3,3,1,2,3,4,5,6\n"
      "1,2,3,4,5,6,7,8,9,1,2,3,1,1,1,,,,,,,1,2,3,4,5,6\n");
  EXPECT_EQ(d.platform_targets, 4);
  EXPECT_EQ(d.base_targets, 3);
  EXPECT_FALSE(d.measurements[0].platform_tracker[3].has_value());
  EXPECT_FALSE(d.measurements[1].platform_tracker[0].has_value());
  EXPECT_FALSE(d.measurements[1].base_tracker[0].has_value());
  EXPECT_EQ(*d.measurements[2].base_tracker[0], Vec3<double>(1, 1, 1) * kMm);
  EXPECT_FALSE(d.measurements[2].base_tracker[2].has_value());
}

TEST(TargetCsv, TheCanonicalFormReadsBack) {
  TargetMeasurement m;
  m.platform_tracker = {Vec3<double>(1.234567890123, -2.1, 0.3), std::nullopt,
                        Vec3<double>(0.1, 0.2, 0.3), Vec3<double>(-1.5, 1.25, 2e-7)};
  m.base_tracker = {Vec3<double>(3, 2, 1), Vec3<double>(-3, 2, 1), Vec3<double>(0, -2, 1)};
  m.readings << 0.6901234567891, 0.691, 0.692, 0.693, 0.694, -0.0005;
  m.weight = 0.25;
  TargetMeasurement n = m;
  n.platform_tracker[1] = Vec3<double>(7, 8, 9);
  n.platform_tracker[0].reset();
  TargetData data = target_data("sim", {m, n}, LegReadings{});
  data.rows[1].pose_id = "a, \"quoted\" id";
  const std::string text = target_csv(data, {"first comment", "two\nlines"});
  EXPECT_EQ(text.rfind("# first comment\n# two\n# lines\npose_id,T1_x_mm,T1_y_mm,T1_z_mm,", 0), 0u)
      << text;
  const TargetData back = read(text);
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[0].pose_id, "P1");
  EXPECT_EQ(back.rows[1].pose_id, "a, \"quoted\" id");
  for (std::size_t k = 0; k < 2; ++k) {
    const TargetMeasurement& want = data.measurements[k];
    const TargetMeasurement& got = back.measurements[k];
    for (std::size_t j = 0; j < 4; ++j) {
      ASSERT_EQ(got.platform_tracker[j].has_value(), want.platform_tracker[j].has_value());
      if (want.platform_tracker[j]) {
        EXPECT_LT((*got.platform_tracker[j] - *want.platform_tracker[j]).norm(), kRoundTrip_m);
      }
    }
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_LT((*got.base_tracker[c] - *want.base_tracker[c]).norm(), kRoundTrip_m);
    EXPECT_LT((got.readings - want.readings).cwiseAbs().maxCoeff(), kRoundTrip_m);
    EXPECT_EQ(got.weight, want.weight);
  }
}

// Readings in revolutions or counts are read and written in their unit, like the pose form's;
// the unit names the first reading column for check_reading_unit.
TEST(TargetCsv, ReadingsInRevolutionsAndCountsReadBack) {
  const std::string three =
      "T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,T2_y_mm,T2_z_mm,T3_x_mm,T3_y_mm,T3_z_mm";
  const std::string revs = ",L1_rev,L2_rev,L3_rev,L4_rev,L5_rev,L6_rev\n";
  const TargetData rev = read(three + revs + "1,2,3,4,5,6,7,8,9,1.5,2,3,4,5,123456.75\n");
  EXPECT_EQ(rev.reading_unit, ReadingUnit::kRevolution);
  EXPECT_EQ(rev.reading_symbol, "rev");
  EXPECT_EQ(rev.reading_column.name, "L1_rev");
  EXPECT_EQ(rev.reading_column.column, 10);
  EXPECT_EQ(rev.measurements[0].readings[0], 1.5);
  EXPECT_EQ(rev.measurements[0].readings[5], 123456.75);
  LegReadings counts;
  counts.unit = ReadingUnit::kCount;
  const TargetData written = target_data("sim", rev.measurements, counts);
  const std::string text = target_csv(written, {});
  EXPECT_TRUE(Contains(text, ",L1_count,L2_count,L3_count,L4_count,L5_count,L6_count,weight\n"));
  const TargetData back = read(text);
  EXPECT_EQ(back.reading_unit, ReadingUnit::kCount);
  EXPECT_EQ(back.measurements[0].readings, rev.measurements[0].readings);
  EXPECT_TRUE(Contains(error_of(three + revs + "1,2,3,4,5,6,7,8,9,1,2,3,4,5,2e7\n"),
                       "column L6_rev (column 15): '2e7' is out of range: the magnitude may be at "
                       "most 1e+07 rev"));
  EXPECT_TRUE(Contains(error_of(three + ",L1_rev,L2_rev,L3_rev,L4_rev,L5_rev,L6_mm\n"),
                       "column L6_mm (column 15): unit mm differs from the readings' rev"));
  EXPECT_TRUE(Contains(error_of(three + ",T4_x_rev" + revs),
                       "column T4_x_rev (column 10): unknown column"));
  EXPECT_NO_THROW(check_reading_unit(back, counts, "d.yaml"));
  const std::string mismatch =
      support::input_error_of([&] { check_reading_unit(rev, LegReadings{}, "d.yaml"); });
  EXPECT_TRUE(Contains(mismatch,
                       "t.csv:1: column L1_rev (column 10): readings in rev "
                       "(revolutions), but the design d.yaml takes lengths"));
}

TEST(TargetCsv, TrackedMetrologyDataNamesTheRows) {
  const TargetData d = read(kHeader + kRow);
  Pose<double> pose;
  pose.translation = Vec3<double>(0.1, 0.2, 0.7);
  const MetrologyData m = tracked_metrology_data(d, {pose});
  EXPECT_EQ(m.source, "t.csv");
  ASSERT_EQ(m.rows.size(), 1u);
  EXPECT_EQ(m.rows[0].pose_id, "P1");
  EXPECT_EQ(m.rows[0].line, 2);
  EXPECT_EQ(m.rows[0].base_T_platform.translation, pose.translation);
  EXPECT_EQ(m.rows[0].readings, d.measurements[0].readings);
}

TEST(TargetCsv, BadHeadersNameTheColumn) {
  EXPECT_TRUE(Contains(error_of(""), "t.csv: no header row"));
  EXPECT_TRUE(Contains(error_of("name: x\ngeometry: {}\n"), "t.csv:1: this looks like a design"));
  const std::string readings = ",L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n";
  const std::string three =
      "T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,T2_y_mm,T2_z_mm,T3_x_mm,T3_y_mm,T3_z_mm";
  EXPECT_TRUE(Contains(error_of("t1_x_mm" + readings),
                       "t.csv:1: column t1_x_mm (column 1): unknown column, did you mean "
                       "'T1_x_mm'?"));
  EXPECT_TRUE(Contains(error_of("T1_x" + readings),
                       "did you mean 'T1_x_mm'? (the name carries the unit: T1_x_mm, T1_x_m or "
                       "T1_x_um)"));
  EXPECT_TRUE(Contains(error_of(three + ",x_mm" + readings),
                       "column x_mm (column 10): a column of the pose form"));
  EXPECT_TRUE(Contains(error_of(three + ",T1_x_mm" + readings),
                       "column T1_x_mm (column 10): duplicate column: column 1 has the same name"));
  EXPECT_TRUE(Contains(error_of("T1_x_mm,T1_y_mm,T1_z_mm,T2_x_um,T2_y_mm,T2_z_mm" + readings),
                       "column T2_x_um (column 4): unit um differs from the targets' mm"));
  EXPECT_TRUE(Contains(error_of(three + ",T5_x_mm,T5_y_mm,T5_z_mm" + readings),
                       "missing columns T4_x_mm, T4_y_mm and T4_z_mm (each target needs x, y and "
                       "z; targets are numbered T1 to T5 without gaps)"));
  EXPECT_TRUE(
      Contains(error_of("T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,T2_y_mm,T2_z_mm" + readings),
               "t.csv:1: the header names 2 platform targets; a pose needs at least three"));
  EXPECT_TRUE(Contains(error_of(three + ",B1_x_mm,B1_y_mm,B1_z_mm" + readings),
                       "the header names 1 base targets; they fix the tracker frame only from "
                       "three on"));
  EXPECT_TRUE(Contains(error_of(three + ",L1_mm,L2_mm,L3_mm,L4_mm,L5_mm\n"),
                       "missing column L6_mm (the leg readings are L1 to L6)"));
  EXPECT_TRUE(Contains(error_of(three + ",L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_m\n"),
                       "column L6_m (column 15): unit m differs from the readings' mm"));
  EXPECT_TRUE(
      Contains(error_of("L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"), "no platform target columns"));
  EXPECT_TRUE(Contains(error_of(three + ",T101_x_mm" + readings),
                       "column T101_x_mm (column 10): at most 100 targets of each kind"));
  EXPECT_TRUE(Contains(error_of(kHeader), "t.csv:1: no data rows after the header"));
}

TEST(TargetCsv, BadRowsNameTheLineAndCell) {
  EXPECT_TRUE(Contains(error_of(kHeader + "P1,1,2,3\n"),
                       "t.csv:2: expected 16 cells (one per header column), found 4"));
  EXPECT_TRUE(Contains(error_of(kHeader + "P1,1,,3,4,5,6,7,8,9,690,691,692,693,694,695\n"),
                       "t.csv:2: column T1_y_mm (column 3): empty cell, but T1_z_mm is given: "
                       "leave all three of a target's cells empty"));
  EXPECT_TRUE(Contains(error_of(kHeader + "P1,,,,4,5,6,7,8,9,690,691,692,693,694,695\n"),
                       "t.csv:2: pose 'P1' sights 2 platform targets (T2, T3); a pose needs at "
                       "least three"));
  EXPECT_TRUE(Contains(error_of(kHeader + "P1,1,2,x,4,5,6,7,8,9,690,691,692,693,694,695\n"),
                       "column T1_z_mm (column 4): 'x' is not a number"));
  EXPECT_TRUE(Contains(error_of(kHeader + "P1,1,2,3,4,5,6,7,8,9,690,691,,693,694,695\n"),
                       "column L3_mm (column 13): empty cell"));
  EXPECT_TRUE(Contains(error_of(kHeader + "P1,1,2,3e9,4,5,6,7,8,9,690,691,692,693,694,695\n"),
                       "column T1_z_mm (column 4): '3e9' is out of range: the magnitude may be at "
                       "most 100000 mm (100 m)"));
  EXPECT_TRUE(Contains(error_of(kHeader + kRow + kRow),
                       "t.csv:3: column pose_id (column 1): "
                       "pose_id 'P1' is already used on line 2"));
  EXPECT_TRUE(Contains(error_of("T1_x_mm,T1_y_mm,T1_z_mm,T2_x_mm,T2_y_mm,T2_z_mm,T3_x_mm,"
                                "T3_y_mm,T3_z_mm,T4_x_mm,T4_y_mm,T4_z_mm,L1_mm,L2_mm,L3_mm,"
                                "L4_mm,L5_mm,L6_mm,weight\n"
                                "1,2,3,4,5,6,7,8,9,,,,1,2,3,4,5,6,1\n"),
                       "t.csv: target T4 is not sighted at any pose"));
  EXPECT_TRUE(Contains(error_of(kHeader.substr(0, kHeader.size() - 1) + ",weight\n" +
                                kRow.substr(0, kRow.size() - 1) + ",0\n"),
                       "column weight (column 17): the weight must be > 0, got '0'"));
}

}  // namespace
}  // namespace hexapod::io::target_csv_test
