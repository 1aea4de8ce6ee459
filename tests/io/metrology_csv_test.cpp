// Tests of io/metrology_csv.hpp: every accepted form (units, orientations, column orders,
// comments, optional columns, quoting) reads to the expected SI values; the canonical writer's
// output reads back to the same rows; every bad input is reported at its file, line and column.
#include "hexapod/io/metrology_csv.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_limits.hpp"

namespace hexapod::io::metrology_csv_test {
namespace {

constexpr double kMm = units::kMm;
constexpr double kUm = units::kUm;
constexpr double kDeg = units::kDeg;
constexpr double kArcsec = units::kArcsec;

// A rotation from a quaternion and from the equivalent angles: each element is a sum of a few
// products of numbers of magnitude <= 1, so the two differ by a few roundings (~1e-16).
constexpr double kRotationAgreement = 1e-15;
// The round trip: the writer keeps 15 significant digits (<= 5e-15 relative in each value; for
// angles near 180 deg that is ~1e-14 rad), well inside the 1e-12 m and 1e-12 rad the calibration's
// simulated data are promised.
constexpr double kRoundTripLength_m = 1e-12;
constexpr double kRoundTripRotation = 1e-12;

const std::string kHeader =
    "pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm,weight\n";
const std::string kRow = "p1,1.5,-2.25,700,0.1,-0.2,0.3,690.5,691,692,693,694,695,2\n";

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

MetrologyData read(const std::string& text) { return read_metrology_text(text, "m.csv"); }

// The message of the InputError that reading `text` (as "m.csv") throws.
std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for\n" << text;
  return "";
}

// `row` (one line) with its 1-based cell `column` replaced by `cell`.
std::string with_cell(const std::string& row, int column, const std::string& cell) {
  std::vector<std::string> cells;
  std::string current;
  for (const char c : row.substr(0, row.size() - 1)) {
    if (c == ',') {
      cells.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  cells.push_back(current);
  cells[column - 1] = cell;
  std::string out = cells[0];
  for (std::size_t k = 1; k < cells.size(); ++k) out += "," + cells[k];
  return out + "\n";
}

double max_difference(const Mat3<double>& a, const Mat3<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// The values of kRow, in SI, computed as the reader does (value times the unit): equal exactly.
void expect_row_values(const MetrologyRow& row) {
  EXPECT_EQ(row.pose_id, "p1");
  EXPECT_EQ(row.base_T_platform.translation, Vec3<double>(1.5 * kMm, -2.25 * kMm, 700 * kMm));
  EXPECT_EQ(row.base_T_platform.rotation, tip_tilt_twist(0.1 * kDeg, -0.2 * kDeg, 0.3 * kDeg));
  Vec6<double> readings;
  readings << 690.5 * kMm, 691 * kMm, 692 * kMm, 693 * kMm, 694 * kMm, 695 * kMm;
  EXPECT_EQ(row.readings, readings);
  EXPECT_EQ(row.weight, 2.0);
}

TEST(MetrologyCsvTest, ReadsTheCanonicalFormToSi) {
  const MetrologyData data =
      read("# two poses\n" + kHeader + kRow + "p2,0,0,690,0,0,0,1,2,3,4,5,6,0.5\n");
  EXPECT_EQ(data.source, "m.csv");
  EXPECT_EQ(data.orientation_columns, "rx_deg,ry_deg,rz_deg");
  ASSERT_EQ(data.rows.size(), 2u);
  expect_row_values(data.rows[0]);
  EXPECT_EQ(data.rows[0].line, 3);
  EXPECT_EQ(data.rows[1].pose_id, "p2");
  EXPECT_EQ(data.rows[1].line, 4);
  EXPECT_EQ(data.rows[1].base_T_platform.rotation, Mat3<double>::Identity());
  EXPECT_EQ(data.rows[1].weight, 0.5);
}

TEST(MetrologyCsvTest, AnglesInRadiansAndArcseconds) {
  const MetrologyData rad = read(
      "x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
      "0,0,700,0.01,-0.02,0.5,1,2,3,4,5,6\n");
  EXPECT_EQ(rad.orientation_columns, "rx_rad,ry_rad,rz_rad");
  EXPECT_EQ(rad.rows[0].base_T_platform.rotation, tip_tilt_twist(0.01, -0.02, 0.5));

  const MetrologyData arcsec = read(
      "x_mm,y_mm,z_mm,rx_arcsec,ry_arcsec,rz_arcsec,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
      "0,0,700,12.5,-30,600,1,2,3,4,5,6\n");
  EXPECT_EQ(arcsec.orientation_columns, "rx_arcsec,ry_arcsec,rz_arcsec");
  EXPECT_EQ(arcsec.rows[0].base_T_platform.rotation,
            tip_tilt_twist(12.5 * kArcsec, -30 * kArcsec, 600 * kArcsec));
}

TEST(MetrologyCsvTest, LengthsInMetresAndMicrometres) {
  const MetrologyData m = read(
      "x_m,y_m,z_m,rx_deg,ry_deg,rz_deg,L1_m,L2_m,L3_m,L4_m,L5_m,L6_m\n"
      "0.0015,-0.002,0.7,0,0,0,0.69,0.691,0.692,0.693,0.694,0.695\n");
  EXPECT_EQ(m.rows[0].base_T_platform.translation, Vec3<double>(0.0015, -0.002, 0.7));
  Vec6<double> readings_m;
  readings_m << 0.69, 0.691, 0.692, 0.693, 0.694, 0.695;
  EXPECT_EQ(m.rows[0].readings, readings_m);

  const MetrologyData um = read(
      "x_um,y_um,z_um,rx_deg,ry_deg,rz_deg,L1_um,L2_um,L3_um,L4_um,L5_um,L6_um\n"
      "15,-20,700000,0,0,0,-5,0,5.5,10,-12.25,3\n");
  EXPECT_EQ(um.rows[0].base_T_platform.translation, Vec3<double>(15 * kUm, -20 * kUm, 0.7));
  Vec6<double> readings_um;
  readings_um << -5 * kUm, 0, 5.5 * kUm, 10 * kUm, -12.25 * kUm, 3 * kUm;
  EXPECT_EQ(um.rows[0].readings, readings_um);
}

TEST(MetrologyCsvTest, ReadingsInRevolutionsAndCountsAreKeptInTheirUnit) {
  const MetrologyData rev = read(
      "pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_rev,L2_rev,L3_rev,L4_rev,L5_rev,L6_rev\n"
      "p1,0,0,700,0,0,0,0.5,-1.25,2,3,4,12.75\n");
  EXPECT_EQ(rev.reading_unit, ReadingUnit::kRevolution);
  EXPECT_EQ(rev.reading_symbol, "rev");
  EXPECT_EQ(rev.reading_column.name, "L1_rev");
  EXPECT_EQ(rev.reading_column.column, 8);
  EXPECT_EQ(rev.reading_column.line, 1);
  Vec6<double> revolutions;
  revolutions << 0.5, -1.25, 2, 3, 4, 12.75;
  EXPECT_EQ(rev.rows[0].readings, revolutions);

  const MetrologyData count = read(
      "# counts\nL1_count,L2_count,L3_count,L4_count,L5_count,L6_count,x_m,y_m,z_m,qw,qx,qy,qz\n"
      "1000000,-2,3,4,5,60000000,0,0,0.7,1,0,0,0\n");
  EXPECT_EQ(count.reading_unit, ReadingUnit::kCount);
  EXPECT_EQ(count.reading_column.column, 1);
  EXPECT_EQ(count.reading_column.line, 2);
  EXPECT_EQ(count.rows[0].readings[0], 1e6);
  EXPECT_EQ(count.rows[0].readings[5], 6e7);

  const MetrologyData mm = read(kHeader + kRow);
  EXPECT_EQ(mm.reading_unit, ReadingUnit::kLength);
  EXPECT_EQ(mm.reading_symbol, "mm");
}

TEST(MetrologyCsvTest, QuaternionGivesTheRotationOfTheEquivalentAngles) {
  const double rx = 10 * kDeg, ry = -20 * kDeg, rz = 30 * kDeg;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ());
  char row[256];
  std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g,0,0,700,1,2,3,4,5,6\n", q.w(), q.x(),
                q.y(), q.z());
  const MetrologyData data =
      read(std::string("qw,qx,qy,qz,x_mm,y_mm,z_mm,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n") + row);
  EXPECT_EQ(data.orientation_columns, "qw,qx,qy,qz");
  EXPECT_EQ(data.orientation_form, OrientationForm::kQuaternion);
  EXPECT_LE(max_difference(data.rows[0].base_T_platform.rotation, tip_tilt_twist(rx, ry, rz)),
            kRotationAgreement);
  EXPECT_EQ(data.rows[0].orientation_values, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()))
      << "the columns as read, by name";
}

TEST(MetrologyCsvTest, AQuaternionWrittenScalarLastReadsRightUnderThatConvention) {
  // x, y, z, w under the columns qw, qx, qy, qz: the slip a tracker's export invites.
  const double rx = 10 * kDeg, ry = -20 * kDeg, rz = 30 * kDeg;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ());
  char row[256];
  std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g,0,0,700,1,2,3,4,5,6\n", q.x(), q.y(),
                q.z(), q.w());
  const MetrologyData data =
      read(std::string("qw,qx,qy,qz,x_mm,y_mm,z_mm,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n") + row);
  EXPECT_GT(max_difference(data.rows[0].base_T_platform.rotation, tip_tilt_twist(rx, ry, rz)), 0.1)
      << "read as documented: another rotation";
  const std::vector<std::vector<Measurement>> alternatives = alternative_measurements(data);
  const std::vector<OrientationConvention> conventions =
      alternative_conventions(OrientationForm::kQuaternion);
  ASSERT_EQ(alternatives.size(), conventions.size());
  ASSERT_EQ(conventions[0], OrientationConvention::kQuaternionXyzw);
  EXPECT_LE(max_difference(alternatives[0][0].base_T_platform.rotation, tip_tilt_twist(rx, ry, rz)),
            kRotationAgreement);
  // The rest of the row is the same under every convention.
  const std::vector<Measurement> documented = metrology_measurements(data);
  EXPECT_EQ(alternatives[0][0].base_T_platform.translation,
            documented[0].base_T_platform.translation);
  EXPECT_EQ(alternatives[0][0].readings, documented[0].readings);
  EXPECT_EQ(
      measurements_under(data, OrientationConvention::kQuaternionWxyz)[0].base_T_platform.rotation,
      documented[0].base_T_platform.rotation);
  EXPECT_THROW(measurements_under(data, OrientationConvention::kAnglesZyx), std::invalid_argument);
}

TEST(MetrologyCsvTest, AnglesKeepTheirValuesForTheOtherConventions) {
  const MetrologyData data = read(kHeader + kRow);
  EXPECT_EQ(data.orientation_form, OrientationForm::kAngles);
  EXPECT_EQ(data.rows[0].orientation_values,
            Eigen::Vector4d(0.1 * kDeg, -0.2 * kDeg, 0.3 * kDeg, 0));
  const std::vector<Measurement> reversed =
      measurements_under(data, OrientationConvention::kAnglesZyx);
  EXPECT_LE(max_difference(reversed[0].base_T_platform.rotation,
                           rot_z(0.3 * kDeg) * rot_y(-0.2 * kDeg) * rot_x(0.1 * kDeg)),
            kRotationAgreement);
  EXPECT_EQ(alternative_measurements(data).size(), 3u);
}

TEST(MetrologyCsvTest, QuaternionWithinTheToleranceIsNormalised) {
  // |q| = 1 + 5e-7, inside kUnitQuaternionTolerance: read as the rotation by 90 deg about z.
  const double scale = 1 + 5e-7;
  char row[256];
  std::snprintf(row, sizeof row, "0,0,700,%.17g,0,0,%.17g,1,2,3,4,5,6\n", scale * std::sqrt(0.5),
                scale * std::sqrt(0.5));
  const MetrologyData data =
      read(std::string("x_mm,y_mm,z_mm,qw,qx,qy,qz,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n") + row);
  EXPECT_LE(max_difference(data.rows[0].base_T_platform.rotation, rot_z(90 * kDeg)),
            kRotationAgreement);
}

TEST(MetrologyCsvTest, ColumnsInAnyOrder) {
  const MetrologyData data = read(
      "L6_mm,weight,rz_deg,L1_mm,z_mm,ry_deg,L2_mm,y_mm,L3_mm,rx_deg,L4_mm,x_mm,L5_mm,pose_id\n"
      "695,2,0.3,690.5,700,-0.2,691,-2.25,692,0.1,693,1.5,694,p1\n");
  expect_row_values(data.rows[0]);
  EXPECT_EQ(data.orientation_columns, "rx_deg,ry_deg,rz_deg");
}

TEST(MetrologyCsvTest, CommentsAndBlankLinesAreSkippedButCounted) {
  const MetrologyData data =
      read("\xEF\xBB\xBF# measured 2024-05-01\r\n\r\n  # indented comment\n" + kHeader + "\n" +
           kRow + "# between rows\n\t\n" + with_cell(kRow, 1, "p2") + "\n");
  ASSERT_EQ(data.rows.size(), 2u);
  EXPECT_EQ(data.rows[0].line, 6);
  EXPECT_EQ(data.rows[1].line, 9);
}

TEST(MetrologyCsvTest, CrLfLineEndsAndSpacesAroundCells) {
  const MetrologyData data = read(
      " pose_id , x_mm,y_mm "
      ",z_mm,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm,weight\r\n"
      "p1 ,\t1.5, -2.25,700,0.1,-0.2,0.3,690.5,691,692,693,694,695, 2 \r\n");
  expect_row_values(data.rows[0]);
}

TEST(MetrologyCsvTest, OptionalColumnsTakeTheirDefaults) {
  const MetrologyData data = read(
      "x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
      "0,0,700,0,0,0,1,2,3,4,5,6\n"
      "# the data row number, not the line\n"
      "0,0,701,0,0,0,1,2,3,4,5,6\n");
  ASSERT_EQ(data.rows.size(), 2u);
  EXPECT_EQ(data.rows[0].pose_id, "1");
  EXPECT_EQ(data.rows[1].pose_id, "2");
  EXPECT_EQ(data.rows[0].weight, 1.0);
  EXPECT_EQ(data.rows[1].weight, 1.0);
}

TEST(MetrologyCsvTest, QuotedCellsAndAnyPoseIdText) {
  const MetrologyData data =
      read(kHeader + with_cell(kRow, 1, "\"a, \"\"b\"\"\"") + with_cell(kRow, 1, "\"#2\"") +
           with_cell(kRow, 1, "pose 3 (after re-zero)") + with_cell(kRow, 1, "\" 4 \""));
  ASSERT_EQ(data.rows.size(), 4u);
  EXPECT_EQ(data.rows[0].pose_id, "a, \"b\"");
  EXPECT_EQ(data.rows[1].pose_id, "#2");
  EXPECT_EQ(data.rows[2].pose_id, "pose 3 (after re-zero)");
  EXPECT_EQ(data.rows[3].pose_id, " 4 ");
}

TEST(MetrologyCsvTest, NumbersInEveryDecimalSpelling) {
  const MetrologyData data = read(kHeader +
                                  "p1,+1.5,-2.25e0,7e2,.1,-0.2,0.3E0,690.5,691,692,693,"
                                  "694,695,2.\n");
  expect_row_values(data.rows[0]);
}

TEST(MetrologyCsvTest, ReadsAFile) {
  const std::string path = ::testing::TempDir() + "/metrology_csv_test.csv";
  std::ofstream(path) << kHeader << kRow;
  const MetrologyData data = read_metrology_file(path);
  EXPECT_EQ(data.source, path);
  expect_row_values(data.rows[0]);
  std::filesystem::remove(path);
}

TEST(MetrologyCsvTest, RoundTripGivesBackTheRows) {
  MetrologyData data;
  data.source = "simulated";
  const std::vector<Vec3<double>> angles_rad = {
      {0, 0, 0}, {1e-5, -2e-5, 3e-6}, {0.1, -0.2, 0.3}, {-3.0, 1.2, 2.9}, {0.5, 1.5, -0.5}};
  const std::vector<std::string> ids = {"p1", "a, \"b\"", "#3", " spaced ", "5"};
  for (std::size_t j = 0; j < angles_rad.size(); ++j) {
    MetrologyRow row;
    row.pose_id = ids[j];
    row.base_T_platform.rotation =
        tip_tilt_twist(angles_rad[j][0], angles_rad[j][1], angles_rad[j][2]);
    row.base_T_platform.translation =
        Vec3<double>(1.234567890123e-3 * j, -0.0987654321 / (j + 1), 0.6987654321234567 + 1e-7 * j);
    for (int i = 0; i < kLegs; ++i) row.readings[i] = 0.69 + 0.001234567891 * i - 1e-9 * j;
    row.weight = 0.25 + j;
    data.rows.push_back(row);
  }
  const std::string text = metrology_csv(data, {"simulated metrology", "seed 1\nnoise 1 um"});
  EXPECT_TRUE(text.starts_with(
      "# simulated metrology\n# seed 1\n# noise 1 um\n"
      "pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm,weight\n"))
      << text;

  const MetrologyData back = read(text);
  EXPECT_EQ(back.orientation_columns, "rx_deg,ry_deg,rz_deg");
  ASSERT_EQ(back.rows.size(), data.rows.size());
  for (std::size_t j = 0; j < data.rows.size(); ++j) {
    const MetrologyRow& a = data.rows[j];
    const MetrologyRow& b = back.rows[j];
    EXPECT_EQ(b.pose_id, a.pose_id);
    EXPECT_EQ(b.line, static_cast<int>(j) + 5);
    EXPECT_LE((b.base_T_platform.translation - a.base_T_platform.translation).cwiseAbs().maxCoeff(),
              kRoundTripLength_m)
        << j;
    EXPECT_LE(max_difference(b.base_T_platform.rotation, a.base_T_platform.rotation),
              kRoundTripRotation)
        << j;
    EXPECT_LE((b.readings - a.readings).cwiseAbs().maxCoeff(), kRoundTripLength_m) << j;
    EXPECT_EQ(b.weight, a.weight) << j;
  }
}

const std::string kEulerHeader =
    "pose_id,x_mm,y_mm,z_mm,phi_deg,theta_deg,gamma_deg,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm,"
    "weight\n";

TEST(MetrologyCsvTest, EulerAnglesAreTheNotesZyz) {
  const MetrologyData data =
      read(kEulerHeader + "p1,1.5,-2.25,700,30,0.5,-45,690.5,691,692,693,694,695,2\n");
  EXPECT_EQ(data.orientation_form, OrientationForm::kEulerZyz);
  EXPECT_EQ(data.orientation_columns, "phi_deg,theta_deg,gamma_deg");
  const MetrologyRow& row = data.rows[0];
  EXPECT_LE(
      max_difference(row.base_T_platform.rotation, euler_zyz(30 * kDeg, 0.5 * kDeg, -45 * kDeg)),
      kRotationAgreement);
  EXPECT_EQ(row.orientation_values, Eigen::Vector4d(30 * kDeg, 0.5 * kDeg, -45 * kDeg, 0));
  // The other conventions of the form re-read the same values.
  const std::vector<std::vector<Measurement>> others = alternative_measurements(data);
  ASSERT_EQ(others.size(), 2u);
  EXPECT_LE(max_difference(others[1][0].base_T_platform.rotation,
                           row.base_T_platform.rotation.transpose()),
            kRotationAgreement);
}

// Written in the Euler form and read back: rotation -> Euler angles -> rotation, with the gimbal
// pose theta = 0 (written phi + gamma, 0, 0), theta = 180 deg and poses near them.
TEST(MetrologyCsvTest, EulerRoundTripGivesBackTheRowsAtTheGimbalPoseToo) {
  std::vector<Measurement> measured;
  const std::vector<Vec3<double>> euler = {{0.3, 0, 0.5},
                                           {0.1, 1e-8, -0.2},
                                           {-2.0, 0.01, 3.0},
                                           {1.0, 1.2, 2.9},
                                           {0.4, units::kPi, -0.1}};
  for (std::size_t j = 0; j < euler.size(); ++j) {
    Measurement m;
    m.base_T_platform.rotation = euler_zyz(euler[j][0], euler[j][1], euler[j][2]);
    m.base_T_platform.translation = Vec3<double>(1e-3 * j, -2e-3, 0.7);
    for (int i = 0; i < kLegs; ++i) m.readings[i] = 0.69 + 1e-3 * i;
    measured.push_back(m);
  }
  const MetrologyData data =
      metrology_data("simulated", measured, LegReadings{}, OrientationForm::kEulerZyz);
  const std::string text = metrology_csv(data, {});
  EXPECT_TRUE(text.starts_with(kEulerHeader)) << text;
  EXPECT_NE(text.find("\nP1,0,-2,700,45.8366236104659,0,0,"), std::string::npos)
      << "theta = 0: phi carries phi + gamma = 0.8 rad, gamma is 0\n"
      << text;
  const MetrologyData back = read(text);
  ASSERT_EQ(back.rows.size(), measured.size());
  for (std::size_t j = 0; j < measured.size(); ++j)
    EXPECT_LE(
        max_difference(back.rows[j].base_T_platform.rotation, measured[j].base_T_platform.rotation),
        kRoundTripRotation)
        << j;
}

TEST(MetrologyCsvTest, AMalformedEulerAngleNamesItsRowAndColumn) {
  const std::string row = "p1,1.5,-2.25,700,30,0.5,-45,690.5,691,692,693,694,695,2\n";
  EXPECT_TRUE(
      Contains(error_of(kEulerHeader + row + with_cell(with_cell(row, 1, "p2"), 6, "0.5deg")),
               "m.csv:3: column theta_deg (column 6): '0.5deg' is not a number"));
  EXPECT_TRUE(Contains(error_of(kEulerHeader + with_cell(row, 7, "")),
                       "m.csv:2: column gamma_deg (column 7): empty cell"));
  EXPECT_TRUE(Contains(error_of(kEulerHeader + with_cell(row, 5, "400")),
                       "m.csv:2: column phi_deg (column 5): '400' is out of range"));
}

TEST(MetrologyCsvTest, CanonicalValuesAreWrittenBackAsTheyWere) {
  const std::string row = "p1,1.5,-2.25,700,0.1,-0.2,0.3,690.5,-0.001,0,693,694,695,2\n";
  EXPECT_EQ(metrology_csv(read(kHeader + row), {}), kHeader + row);
}

// Errors: the file.

TEST(MetrologyCsvTest, UnreadableFile) {
  try {
    read_metrology_file("/nonexistent/m.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "/nonexistent/m.csv: cannot open"));
  }
}

TEST(MetrologyCsvTest, EmptyFileOrNoHeaderOrNoRows) {
  EXPECT_TRUE(Contains(error_of(""), "m.csv: no header row (the file is empty"));
  EXPECT_TRUE(Contains(error_of("# only\n\n# comments\n"), "m.csv: no header row"));
  EXPECT_TRUE(Contains(error_of("# c\n" + kHeader + "# no rows\n"),
                       "m.csv:2: no data rows after the header"));
}

// Errors: the header.

TEST(MetrologyCsvTest, UnknownColumnWithDidYouMean) {
  const std::string message = error_of("pose_id,x_nm,y_mm,z_mm\n");
  EXPECT_TRUE(Contains(message,
                       "m.csv:1: column x_nm (column 2): unknown column, did you mean "
                       "'x_mm'? (known columns: pose_id; x_mm, y_mm, z_mm (or _m, _um)"));
  EXPECT_TRUE(Contains(error_of("# c\nx_mm,y_mm,z_mm,temperature_C\n"),
                       "m.csv:2: column temperature_C (column 4): unknown column (known columns:"));
  EXPECT_TRUE(Contains(error_of("x_mm,,y_mm\n"), "m.csv:1: column 2: empty column name"));
}

TEST(MetrologyCsvTest, DuplicateColumn) {
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,x_mm\n"),
                       "m.csv:1: column x_mm (column 4): duplicate column: column 1 (x_mm) "
                       "already gives x"));
  EXPECT_TRUE(Contains(error_of("L1_mm,L1_m\n"),
                       "m.csv:1: column L1_m (column 2): duplicate column: column 1 (L1_mm) "
                       "already gives L1"));
  EXPECT_TRUE(Contains(error_of("weight,pose_id,weight\n"),
                       "m.csv:1: column weight (column 3): duplicate column: column 1 (weight)"));
}

TEST(MetrologyCsvTest, MixedUnitsInAGroup) {
  EXPECT_TRUE(Contains(error_of("pose_id,x_mm,y_m,z_mm\n"),
                       "m.csv:1: column y_m (column 3): unit m differs from column 2 (x_mm); x, y "
                       "and z take one unit"));
  EXPECT_TRUE(Contains(error_of("rx_deg,ry_arcsec\n"),
                       "m.csv:1: column ry_arcsec (column 2): unit arcsec differs from column 1 "
                       "(rx_deg); rx, ry and rz take one unit"));
  EXPECT_TRUE(Contains(error_of("L1_um,L2_um,L3_mm\n"),
                       "m.csv:1: column L3_mm (column 3): unit mm differs from column 1 (L1_um); "
                       "L1 to L6 take one unit"));
}

TEST(MetrologyCsvTest, MissingRequiredColumns) {
  const std::string legs = ",L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n";
  EXPECT_TRUE(Contains(error_of("rx_deg,ry_deg,rz_deg" + legs),
                       "m.csv:1: missing columns x_mm, y_mm and z_mm (or _m, _um) (the position "
                       "needs x, y and z)"));
  EXPECT_TRUE(Contains(error_of("x_um,y_um,rx_deg,ry_deg,rz_deg" + legs),
                       "m.csv:1: missing column z_um (the position needs x, y and z)"));
  EXPECT_TRUE(Contains(error_of("x_m,y_m,z_m,rx_deg,ry_deg,rz_deg,L1_mm,L2_mm,L3_mm,L5_mm\n"),
                       "m.csv:1: missing columns L4_mm and L6_mm (the leg readings are L1 to L6)"));
  EXPECT_TRUE(Contains(error_of("x_m,y_m,z_m,rx_deg,ry_deg,rz_deg\n"),
                       "m.csv:1: missing columns L1_mm, L2_mm, L3_mm, L4_mm, L5_mm and L6_mm (or "
                       "_m, _um, _rev, _count)"));
}

TEST(MetrologyCsvTest, OrientationBothNeitherOrPartial) {
  const std::string legs = ",L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n";
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,qw,qx,qy,qz" + legs),
                       "m.csv:1: two orientations: angles (column 4, rx_deg) and a quaternion "
                       "(column 7, qw); give one of them"));
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm" + legs),
                       "m.csv:1: no orientation: give rx_deg, ry_deg, rz_deg (or _rad, _arcsec), "
                       "qw, qx, qy, qz or phi_deg, theta_deg, gamma_deg (or _rad, _arcsec)"));
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,qw,qx,qy,qz,phi_deg,theta_deg,gamma_deg" + legs),
                       "m.csv:1: two orientations: a quaternion (column 4, qw) and Euler angles "
                       "(column 8, phi_deg); give one of them"));
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,phi_rad,gamma_rad" + legs),
                       "m.csv:1: missing column theta_rad (the Euler angles are phi, theta and "
                       "gamma)"));
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,qw,qx,qz" + legs),
                       "m.csv:1: missing column qy (the quaternion is qw, qx, qy, qz)"));
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,rz_rad" + legs),
                       "m.csv:1: missing columns rx_rad and ry_rad (the angles are rx, ry and "
                       "rz)"));
}

// Errors: the rows and cells.

TEST(MetrologyCsvTest, WrongNumberOfCells) {
  EXPECT_TRUE(Contains(error_of(kHeader + kRow + "p2,1,2,3\n"),
                       "m.csv:3: expected 14 cells (one per header column), found 4"));
  EXPECT_TRUE(Contains(error_of(kHeader + "# c\n" + kRow.substr(0, kRow.size() - 1) + ",\n"),
                       "m.csv:3: expected 14 cells (one per header column), found 15"));
}

TEST(MetrologyCsvTest, EmptyOrNonNumericCells) {
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 3, " ")),
                       "m.csv:2: column y_mm (column 3): empty cell"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 1, "")),
                       "m.csv:2: column pose_id (column 1): empty cell"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 8, "abc")),
                       "m.csv:2: column L1_mm (column 8): 'abc' is not a number"));
  for (const char* bad : {"1.5e", "1.5 mm", "0x10", "1..5", "--1", "+-1", "1 2"}) {
    EXPECT_TRUE(
        Contains(error_of(kHeader + with_cell(kRow, 5, bad)),
                 "m.csv:2: column rx_deg (column 5): '" + std::string(bad) + "' is not a number"));
  }
}

TEST(MetrologyCsvTest, NonFiniteCells) {
  for (const char* bad : {"nan", "NaN", "inf", "-Infinity"}) {
    EXPECT_TRUE(
        Contains(error_of(kHeader + with_cell(kRow, 2, bad)),
                 "m.csv:2: column x_mm (column 2): '" + std::string(bad) + "' is not finite"));
  }
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 14, "1e400")),
                       "m.csv:2: column weight (column 14): '1e400' is not finite (it overflows "
                       "a double)"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 9, "1e-400")),
                       "m.csv:2: column L2_mm (column 9): '1e-400' underflows a double"));
}

TEST(MetrologyCsvTest, OutOfRangeMagnitudes) {
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 4, "-1e6")),
                       "m.csv:2: column z_mm (column 4): '-1e6' is out of range: the magnitude "
                       "may be at most 100000 mm (100 m)"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 13, "100001")),
                       "m.csv:2: column L6_mm (column 13): '100001' is out of range"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 7, "361")),
                       "m.csv:2: column rz_deg (column 7): '361' is out of range: the magnitude "
                       "may be at most 360 deg (one turn)"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 14, "2e6")),
                       "m.csv:2: column weight (column 14): '2e6' is out of range: the weight "
                       "may be at most 1e+06"));
  EXPECT_NO_THROW(read(kHeader + with_cell(kRow, 14, "1e6")));
  // The limits themselves are accepted.
  EXPECT_NO_THROW(read(kHeader + with_cell(with_cell(kRow, 7, "-360"), 4, "1e5")));
  // Readings in revolutions and counts have their own.
  std::string rev_header = kHeader, count_header = kHeader;
  for (std::size_t at; (at = rev_header.find("_mm,", rev_header.find("L1"))) != std::string::npos;)
    rev_header.replace(at, 3, "_rev");
  for (std::size_t at;
       (at = count_header.find("_mm,", count_header.find("L1"))) != std::string::npos;)
    count_header.replace(at, 3, "_count");
  EXPECT_TRUE(Contains(error_of(rev_header + with_cell(kRow, 9, "2e7")),
                       "m.csv:2: column L2_rev (column 9): '2e7' is out of range: the magnitude "
                       "may be at most 1e+07 rev"));
  EXPECT_TRUE(Contains(error_of(count_header + with_cell(kRow, 9, "-2e15")),
                       "m.csv:2: column L2_count (column 9): '-2e15' is out of range: the "
                       "magnitude may be at most 1e+15 count"));
  EXPECT_NO_THROW(read(rev_header + with_cell(kRow, 9, "1e7")));
}

TEST(MetrologyCsvTest, WeightMustBePositive) {
  for (const char* bad : {"0", "-0", "-1"}) {
    EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 14, bad)),
                         "m.csv:2: column weight (column 14): the weight must be > 0, got '" +
                             std::string(bad) + "'"));
  }
}

TEST(MetrologyCsvTest, DuplicatePoseId) {
  EXPECT_TRUE(Contains(error_of(kHeader + kRow + with_cell(kRow, 1, "p2") + "# c\n" + kRow),
                       "m.csv:5: column pose_id (column 1): pose_id 'p1' is already used on "
                       "line 2"));
}

TEST(MetrologyCsvTest, NonUnitQuaternion) {
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,qw,qx,qy,qz,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
                                "0,0,700,1,0,0,0,1,2,3,4,5,6\n"
                                "0,0,700,1.01,0,0,0,1,2,3,4,5,6\n"),
                       "m.csv:3: the quaternion (qw, qx, qy, qz) has norm 1.01, not 1 (to 1e-06)"));
  EXPECT_TRUE(Contains(error_of("x_mm,y_mm,z_mm,qw,qx,qy,qz,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm\n"
                                "0,0,700,0,0,0,0,1,2,3,4,5,6\n"),
                       "m.csv:2: the quaternion (qw, qx, qy, qz) has norm 0, not 1"));
}

TEST(MetrologyCsvTest, BadQuoting) {
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 1, "\"p1")),
                       "m.csv:2: column 1: unterminated quote"));
  EXPECT_TRUE(Contains(error_of(kHeader + with_cell(kRow, 1, "\"p1\" x")),
                       "m.csv:2: column 1: text after the closing quote"));
}

TEST(MetrologyCsv, MeasurementsAndRowsConvertBothWays) {
  std::vector<Measurement> measured(2);
  measured[0].base_T_platform.translation = Vec3<double>(0.001, 0.002, 0.7);
  measured[0].readings << 1, 2, 3, 4, 5, 6;
  measured[1].weight = 0.5;
  measured[1].base_T_platform.rotation = tip_tilt_twist(0.01, -0.02, 0.03);
  const MetrologyData data = metrology_data("sim", measured, LegReadings{});
  EXPECT_EQ(data.source, "sim");
  EXPECT_EQ(data.orientation_form, OrientationForm::kAngles);
  EXPECT_LE(max_difference(tip_tilt_twist(data.rows[1].orientation_values[0],
                                          data.rows[1].orientation_values[1],
                                          data.rows[1].orientation_values[2]),
                           measured[1].base_T_platform.rotation),
            kRotationAgreement);
  ASSERT_EQ(data.rows.size(), 2u);
  EXPECT_EQ(data.rows[0].pose_id, "P1");
  EXPECT_EQ(data.rows[1].pose_id, "P2");
  EXPECT_EQ(data.rows[1].line, 0);
  EXPECT_EQ(data.rows[1].weight, 0.5);
  const std::vector<Measurement> back = metrology_measurements(data);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].base_T_platform.translation, measured[0].base_T_platform.translation);
  EXPECT_EQ(back[0].readings, measured[0].readings);
  EXPECT_EQ(back[1].weight, 0.5);
}

TEST(MetrologyCsv, TheWriterGivesTheReadingsInTheDesignsUnit) {
  std::vector<Measurement> measured(1);
  measured[0].base_T_platform.translation = Vec3<double>(0, 0, 0.7);
  measured[0].readings << 0.5, 1.25, 2, 3, 4, 12.123456789012;
  LegReadings rev;
  rev.unit = ReadingUnit::kRevolution;
  LegReadings um;
  um.length_unit_m = kUm;
  const std::string rev_text = metrology_csv(metrology_data("sim", measured, rev), {});
  EXPECT_NE(rev_text.find(",L1_rev,L2_rev,L3_rev,L4_rev,L5_rev,L6_rev,weight\n"), std::string::npos)
      << rev_text;
  EXPECT_NE(rev_text.find(",0.5,1.25,2,3,4,12.123456789012,1\n"), std::string::npos) << rev_text;
  const MetrologyData back = read(rev_text);
  EXPECT_EQ(back.reading_unit, ReadingUnit::kRevolution);
  EXPECT_EQ(back.rows[0].readings, measured[0].readings);

  measured[0].readings << 0.69, 0.691, 0.692, 0.693, 0.694, 0.695;
  const std::string um_text = metrology_csv(metrology_data("sim", measured, um), {});
  EXPECT_NE(um_text.find(",L1_um,"), std::string::npos) << um_text;
  EXPECT_NE(um_text.find(",690000,691000,"), std::string::npos) << um_text;
  EXPECT_LE((read(um_text).rows[0].readings - measured[0].readings).cwiseAbs().maxCoeff(),
            kRoundTripLength_m);
}

// The unit check of data against a design: the kind must agree (mm and um readings are both
// lengths), and a mismatch names the data's column and the design.
TEST(MetrologyCsv, ReadingsOfAnotherKindThanTheDesignsAreAnError) {
  const std::string rev_csv =
      "# poses\npose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_rev,L2_rev,L3_rev,L4_rev,L5_rev,"
      "L6_rev\np1,0,0,700,0,0,0,1,2,3,4,5,6\n";
  LegReadings length_design, um_design, rev_design;
  um_design.length_unit_m = kUm;
  rev_design.unit = ReadingUnit::kRevolution;
  EXPECT_NO_THROW(check_reading_unit(read(kHeader + kRow), um_design, "d.yaml"));
  EXPECT_NO_THROW(check_reading_unit(read(rev_csv), rev_design, "d.yaml"));
  try {
    check_reading_unit(read(rev_csv), length_design, "d.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.csv:2: column L1_rev (column 8): readings in rev (revolutions), but the design "
              "d.yaml takes lengths (readings.unit mm): give the readings as L1_mm to L6_mm, or "
              "the design readings.unit rev with gains in mm/rev");
  }
  try {
    check_reading_unit(read(kHeader + kRow), rev_design, "d.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.csv:1: column L1_mm (column 8): readings in mm (lengths), but the design d.yaml "
              "takes revolutions (readings.unit rev): give the readings as L1_rev to L6_rev, or "
              "the design readings.unit mm with bare-number gains");
  }
}

TEST(MetrologyCsvTest, AColumnWithoutItsUnitDrawsTheUnitNotAnotherColumn) {
  const std::string message = error_of("pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1,L2\n");
  EXPECT_TRUE(Contains(message,
                       "m.csv:1: column L1 (column 8): unknown column, did you mean 'L1_mm'? (the "
                       "name carries the unit: L1_mm, L1_m, L1_um, L1_rev or L1_count) (known "
                       "columns:"));
  EXPECT_FALSE(Contains(message, "'qw'"));
  EXPECT_TRUE(Contains(error_of("pose_id,X_MM\n"), "did you mean 'x_mm'?"));
  EXPECT_TRUE(Contains(error_of("pose_id,rx\n"),
                       "did you mean 'rx_deg'? (the name carries the "
                       "unit: rx_deg, rx_rad or rx_arcsec)"));
}

TEST(MetrologyCsvTest, AHugeCellIsCutInTheMessage) {
  const std::string cell(1048576, '9');
  const std::string bad = with_cell(kRow, 8, cell + "x");
  EXPECT_EQ(error_of(kHeader + bad), "m.csv:2: column L1_mm (column 8): '" + std::string(60, '9') +
                                         "\u2026' (1048577 characters) is not a number");
  const std::string header = "pose_id," + std::string(100000, 'c') + "\n";
  EXPECT_LT(error_of(header).size(), 600u);
}

TEST(MetrologyCsvTest, LineEndsOfEveryKind) {
  for (const std::string end : {"\n", "\r\n", "\r"}) {
    std::string text = "# c" + end + kHeader.substr(0, kHeader.size() - 1) + end;
    text += kRow.substr(0, kRow.size() - 1) + end + with_cell(kRow, 1, "p2");
    const MetrologyData data = read(text);
    ASSERT_EQ(data.rows.size(), 2u) << end.size();
    EXPECT_EQ(data.rows[1].line, 4);
    EXPECT_EQ(data.rows[1].pose_id, "p2");
  }
}

TEST(MetrologyCsvTest, AtMostTheMaxPosesRows) {
  std::string text = kHeader;
  for (int i = 0; i < kMaxPoses; ++i) text += with_cell(kRow, 1, "p" + std::to_string(i));
  EXPECT_EQ(read(text).rows.size(), static_cast<std::size_t>(kMaxPoses));
  text += with_cell(kRow, 1, "one-more");
  EXPECT_EQ(error_of(text), "m.csv:" + std::to_string(kMaxPoses + 2) +
                                ": more than 100000 data rows, the most a metrology CSV may hold");
}

}  // namespace
}  // namespace hexapod::io::metrology_csv_test
