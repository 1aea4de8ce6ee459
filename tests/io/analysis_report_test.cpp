// The analysis report (io/analysis_report.hpp): the text and JSON of `hexapod analyze` for the
// note's configuration 2, and for a tolerance set with no axis, where no step is required and
// nothing prints as infinity.
#include "hexapod/io/analysis_report.hpp"

#include <gtest/gtest.h>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/sha256.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::analysis_report_test {
namespace {

const ReportContext kContext{
    "test design file", "test tolerances",
    RunProvenance{{"hexapod", "analyze"}, {file_input("design", "d.yaml", "x")}, {}, "1.0", "r"}};

TEST(AnalysisReport, TextAndJsonOfConfigurationTwo) {
  const Design design = note::design(2);
  const Analysis a = analyze(design.geometry);
  const std::string text = analysis_text(design, a, kContext);
  // The header names the input with its short hash, and the JSON carries the provenance.
  EXPECT_NE(text.find("\n  design: d.yaml (sha256 " + sha256_hex("x").substr(0, 12) + ")\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n  hexapod 1.0, revision r\n"), std::string::npos) << text;
  EXPECT_NE(text.find("tolerances: test tolerances"), std::string::npos);
  EXPECT_NE(
      text.find("allowed actuator step: 3.30 um at the nominal pose, focal plane (set by theta_x)"),
      std::string::npos);
  const nlohmann::json j = analysis_json(design, a, kContext);
  EXPECT_NEAR(j["steps"]["required_um"].get<double>(), a.steps.required_step / units::kUm, 1e-12);
  EXPECT_EQ(j["steps"]["limiting_axis"], "theta_x");
  EXPECT_EQ(j["provenance"], provenance_json(kContext.provenance));
  EXPECT_EQ(j["steps"]["allowed_um"].size(), 5u);  // x, y, z, theta_x, theta_y have tolerances
}

TEST(AnalysisReport, ADesignWithoutReferencePointsIsSaidOnce) {
  Design design = note::design(2);
  const Analysis a = analyze(design.geometry);
  EXPECT_EQ(analysis_text(design, a, kContext).find("reference points:"), std::string::npos);
  design.reference_points_given = false;
  const std::string text = analysis_text(design, a, kContext);
  const std::size_t at = text.find(
      "\n  reference points: the design gives none, so the motion "
      "plate, the centre of mass and the focal\n    plane are all the "
      "platform frame's origin\n");
  EXPECT_NE(at, std::string::npos) << text;
  EXPECT_EQ(text.find("reference points:", at + 4), std::string::npos) << "once";
}

TEST(AnalysisReport, NoToleranceMeansNoRequiredStep) {
  const Design design = note::design(2);
  AnalysisOptions options;
  options.tolerances = Tolerances{ReferencePoint::kFocalPlane, {}};
  const Analysis a = analyze(design.geometry, options);
  ASSERT_EQ(a.steps.limiting_axis, -1);
  const std::string text = analysis_text(design, a, kContext);
  EXPECT_NE(text.find("no axis has a tolerance: no actuator step is required"), std::string::npos);
  EXPECT_EQ(text.find("allowed actuator step:"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  const nlohmann::json j = analysis_json(design, a, kContext);
  EXPECT_TRUE(j["steps"]["required_um"].is_null());
  EXPECT_TRUE(j["steps"]["limiting_axis"].is_null());
  EXPECT_TRUE(j["steps"]["allowed_um"].empty());
  EXPECT_EQ(j.dump().find("inf"), std::string::npos);
}

TEST(AnalysisReport, TextFitsOneHundredColumnsInUnitsThatReadWell) {
  Design design = note::design(2);
  design.source = "a source long enough to need wrapping: " + std::string(80, 'x') + " and more";
  std::string many_words = "a tolerance source of many words:";
  for (int k = 0; k < 30; ++k) many_words += " word";
  const ReportContext context{"test design file", many_words};
  const Analysis a = analyze(design.geometry);
  const std::string text = analysis_text(design, a, context);
  EXPECT_EQ(support::line_wider_than(text, 100), "");
  const std::vector<std::string> lines = support::lines_of(text);
  // The long source continues on an indented line.
  const int source = support::find_line(lines, "  source: a source long enough");
  ASSERT_GT(source, 0);
  EXPECT_EQ(lines[source + 1].rfind("    x", 0), 0u) << lines[source + 1];
  // The focal plane is 1375 mm above the base: in m; the motion plate's 697 mm stays in mm.
  EXPECT_NE(text.find("Jacobian at the focal plane (z = 1.375 m; note Eq. 16)"), std::string::npos);
  EXPECT_NE(text.find("Jacobian at the motion plate (z = 697.0 mm; note Eqs. 8, 12)"),
            std::string::npos);
  // One unit for the allowed steps, in the header; each tolerance with its own.
  EXPECT_NE(text.find("  axis             tolerance    h/S_L    allowed step [um]\n"
                      "  x                +-25.0 um   3.2477                15.40\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  theta_x      +-1.00 arcsec   0.6052                 3.30\n"),
            std::string::npos);
}

}  // namespace
}  // namespace hexapod::io::analysis_report_test
