// Tests of io/elastic_report.hpp: where the payload's inertia comes from, in words; the text
// fits 100 columns and gives each deflection row the unit its values read well in (um for the
// note's steel legs, mm for legs 100 times softer).
#include "hexapod/io/elastic_report.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/design_analysis.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::elastic_report_test {
namespace {

TEST(ElasticReport, InertiaSourceText) {
  EXPECT_EQ(inertia_source_text({}), "given");
  EXPECT_EQ(inertia_source_text({std::array<double, 2>{0.6, 1.5}}),
            "estimated as a solid cylinder of diameter 1.2 m and length 1.5 m about the camera "
            "axis");
  EXPECT_EQ(inertia_source_text({std::array<double, 2>{1.0 / 3, 2}}),
            "estimated as a solid cylinder of diameter 0.666667 m and length 2 m about the camera "
            "axis");
}

TEST(ElasticReport, DeflectionRowsInTheUnitTheirValuesReadWellIn) {
  Design d = note::design(2);
  d.payload.cylinder = {{0.6, 1.5}};
  const std::string steel = elastic_text(analyze_design(d, {}, {}).elastic);
  EXPECT_EQ(support::line_wider_than(steel, 100), "");
  EXPECT_NE(steel.find("  x [um]                   0.0    -227.0     227.0     453.9     227.0"),
            std::string::npos)
      << steel;
  EXPECT_NE(steel.find("  theta_z [arcsec]      0.0000    0.0000"), std::string::npos)
      << "rounding noise is zero to 4 decimals";
  EXPECT_NE(steel.find("Focus move of 10.00 mm along the camera axis"), std::string::npos);
  ASSERT_TRUE(d.legs);
  for (LegCompliance<double>& leg : *d.legs) leg.modulus /= 100;  // 22.7 mm of sag
  const std::string soft = elastic_text(analyze_design(d, {}, {}).elastic);
  EXPECT_NE(soft.find("  x [mm]                  0.00    -22.70     22.70     45.39     22.70"),
            std::string::npos)
      << soft;
  // A peak-to-peak range past 3600 arcsec puts the whole row in deg.
  EXPECT_NE(soft.find("  theta_x [deg]"), std::string::npos) << soft;
}

}  // namespace
}  // namespace hexapod::io::elastic_report_test
