// Tests of io/kinematics_report.hpp: ik's and fk's text (header, units, one row per leg) and JSON
// (the same numbers in um, arcsec and mm) for configuration 2.
#include "hexapod/io/kinematics_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::kinematics_report_test {
namespace {

using support::lines_of;

using units::kArcsec;
using units::kUm;

const KinematicsContext kContext{"design.yaml", ReferencePoint::kFocalPlane};

TEST(KinematicsReport, IkTextAndJson) {
  const Design d = note::design(2);
  const LegLengthsForDisplacement ik = leg_lengths_for_displacement(
      d.geometry, kContext.about, Vec3<double>(25 * kUm, 0, 0), Vec3<double>(kArcsec, 0, 0), true);
  const std::vector<std::string> lines = lines_of(ik_text(d, ik, kContext));
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], "hexapod ik: " + d.name);  // the inputs follow, when a run is recorded
  EXPECT_EQ(lines[1],
            "  pose about the focal_plane: dx = 25.000 um, dy = 0.000 um, dz = 0.000 um; theta_x = "
            "1.000 arcsec, theta_y = 0.000 arcsec, theta_z = 0.000 arcsec (small-angle rotation, "
            "note Eq. 36)");
  EXPECT_EQ(lines[2], "  leg      length [mm]   change [um]");
  EXPECT_EQ(lines[3].rfind("  1     ", 0), 0u);
  const nlohmann::json j = ik_json(d, ik, kContext);
  EXPECT_EQ(j.at("reference"), "focal_plane");
  EXPECT_EQ(j.at("design").at("file"), "design.yaml");
  EXPECT_EQ(j.at("translation_um")[0].get<double>(), 25 * kUm / kUm);
  ASSERT_EQ(j.at("length_changes_um").size(), 6u);
  EXPECT_EQ(j.at("length_changes_um")[2].get<double>(),
            (ik.lengths[2] - ik.nominal_lengths[2]) / kUm);
  EXPECT_EQ(j.at("rotation"), "small-angle I + Mx tx + My ty + Mz tz (note Eq. 36)");
}

TEST(KinematicsReport, FkTextAndJson) {
  const Design d = note::design(2);
  Vec6<double> changes = Vec6<double>::Zero();
  changes[0] = 10 * kUm;
  const DisplacementForLengths fk =
      displacement_for_lengths(d.geometry, kContext.about, changes, true);
  ASSERT_EQ(fk.fk.status, FkStatus::kConverged);
  const std::vector<std::string> lines = lines_of(fk_text(d, fk, kContext));
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], "hexapod fk: " + d.name);
  EXPECT_EQ(lines[1], "  pose about the focal_plane (R = Rx Ry Rz, note Eq. 33):");
  EXPECT_EQ(lines[2].rfind("    dx = ", 0), 0u);
  EXPECT_EQ(lines[5].rfind("    theta_x = ", 0), 0u);
  EXPECT_EQ(lines[8].rfind("  converged in " + std::to_string(fk.fk.iterations) +
                               " Newton iterations; largest leg residual ",
                           0),
            0u);
  const nlohmann::json j = fk_json(d, fk, kContext);
  EXPECT_EQ(j.at("iterations"), fk.fk.iterations);
  EXPECT_EQ(j.at("rotation_arcsec")[1].get<double>(), fk.angles[1] / kArcsec);
  EXPECT_EQ(j.at("rotation_convention"), "R = Rx(theta_x) Ry(theta_y) Rz(theta_z) (note Eq. 33)");
}

}  // namespace
}  // namespace hexapod::io::kinematics_report_test
