// Tests of io/check_report.hpp: the verdict line, the text table, the JSON (values in each row's
// display unit) and the Markdown report (escaped cells, the provenance table, the figures) of a
// check of the note's configuration 2 against small requirement sets that pass and that fail,
// and of a hand-built result whose texts contain '|'.
#include "hexapod/io/check_report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "hexapod/analysis/check.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/check_row_text.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::check_report_test {
namespace {

using support::lines_of;

constexpr double kMm = units::kMm;
constexpr double kUm = units::kUm;
constexpr double kArcsec = units::kArcsec;
// JSON values are the SI values divided by the display unit: exact up to that division.
constexpr double kUnitRelative = 1e-12;
// A number printed with d decimals is within half a unit of its last digit (plus rounding).
double half_last_digit(const std::string& number) {
  const std::size_t dot = number.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(number.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9);
}

const CheckContext kContext{
    "configs/decam-configuration-2.yaml", "test-requirements.yaml",
    RunProvenance{{"hexapod", "check"},
                  {file_input("design", "configs/decam-configuration-2.yaml", "d"),
                   file_input("requirements", "test-requirements.yaml", "r")},
                  {},
                  "1.0",
                  "abc"}};

Provenance assumed(const std::string& basis) { return {SourceKind::kAssumption, basis}; }

// Tolerances on x (25 um) and z, a 3 um step and a 25 kN rating, a small box with a +-15 mm
// stroke: configuration 2 meets them all.
Requirements passing_requirements() {
  Requirements r;
  r.name = "test requirements";
  r.source = "check_report_test";
  r.plane = ReferencePoint::kFocalPlane;
  r.tolerances = ToleranceRequirement{assumed("tolerances"), {}};
  r.tolerances->half_width[0] = 25 * kUm;
  r.tolerances->half_width[2] = 5 * kUm;
  r.actuator = ActuatorRequirement{assumed("actuator"), 3 * kUm, 25e3};
  r.range_of_motion = RangeOfMotionRequirement{assumed("box"), {}};
  r.range_of_motion->axes[0] = AxisRange{-1 * kMm, 1 * kMm};
  r.range_of_motion->axes[3] = AxisRange{-100 * kArcsec, 100 * kArcsec};
  StrokeRequirement stroke;
  stroke.provenance = assumed("stroke");
  stroke.min.fill(-15 * kMm);
  stroke.max.fill(15 * kMm);
  r.stroke = stroke;
  return r;
}

// The same with x held to +-1 um and z to +-0.5 um: resolution.x and resolution.z fail (a motion
// limit such as the load rating would fail the range rows as well).
Requirements failing_requirements() {
  Requirements r = passing_requirements();
  r.tolerances->half_width[0] = 1 * kUm;
  r.tolerances->half_width[2] = 0.5 * kUm;
  return r;
}

CheckOptions fast() {
  CheckOptions o;
  o.range.samples = 32;
  return o;
}

const CheckResult& passing() {
  static const CheckResult r = run_check(note::design(2), passing_requirements(), fast());
  return r;
}

const CheckResult& failing() {
  static const CheckResult r = run_check(note::design(2), failing_requirements(), fast());
  return r;
}

// A result built by hand, with '|' in the driver and basis texts, and a row not evaluated because
// another fails at the nominal pose.
CheckResult hand_built() {
  CheckResult r;
  r.design_name = "hand design";
  r.requirements_name = "hand requirements";
  r.plane = ReferencePoint::kCentreOfMass;
  r.rows.push_back({"load", assumed("rating | assumed"), Sense::kAtMost, 25e3, 17e3, 8e3,
                    CheckStatus::kPass, std::nullopt, "N", 1,
                    LoadDetail{1, 0.5825, Vec6<double>::Zero()}});
  r.rows.push_back({"conditioning", assumed("assumed"), Sense::kAtMost, 10, 12, -2,
                    CheckStatus::kFail, std::nullopt, "", 1,
                    ConditioningDetail{0.5, Vec6<double>::Zero()}});
  const Provenance rfi{SourceKind::kRfi, "RFI"};
  r.rows.push_back({"first_mode", rfi, Sense::kAtLeast, 20, 35.5, 15.5, CheckStatus::kPass,
                    std::nullopt, "Hz", 1, FirstModeDetail{"a | b | c", {}}});
  r.rows.push_back({"range.box", assumed("box"), Sense::kAtLeast, 1, std::nullopt, std::nullopt,
                    CheckStatus::kNotEvaluated,
                    FailsAtNominalPose{MotionConstraint::kConditioning, "conditioning"}, "", 1,
                    RangeDetail{}});
  r.verdict = CheckVerdict::kFail;
  return r;
}

// The SI size of a unit the text shows.
double unit_si(const std::string& unit) {
  if (unit == "um") return kUm;
  if (unit == "mm") return kMm;
  if (unit == "m") return 1;
  if (unit == "arcsec") return kArcsec;
  if (unit == "deg") return units::kDeg;
  return 1;  // N, Hz, a ratio
}

int unescaped_bars(const std::string& line) {
  int count = 0;
  for (std::size_t k = 0; k < line.size(); ++k)
    if (line[k] == '|' && (k == 0 || line[k - 1] != '\\')) ++count;
  return count;
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// No "nan", "inf" or "infinity" as a word (a non-finite number printed).
void expect_only_finite_numbers(const std::string& text) {
  static const std::regex non_finite(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
  EXPECT_FALSE(std::regex_search(text, non_finite)) << text;
}

TEST(CheckReport, TheRequirementSetsGiveTheExpectedRows) {
  // Guards the fixtures: the rows the other tests read, and which of them fail.
  std::vector<std::string> ids;
  for (const CheckRow& row : passing().rows) ids.push_back(row.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"resolution.x", "resolution.z", "load", "range.x",
                                           "range.theta_x", "range.box", "stroke"}));
  EXPECT_EQ(passing().verdict, CheckVerdict::kPass);
  EXPECT_EQ(failing().verdict, CheckVerdict::kFail);
  for (const CheckRow& row : failing().rows)
    EXPECT_EQ(row.status == CheckStatus::kPass,
              row.id != "resolution.x" && row.id != "resolution.z")
        << row.id;
}

TEST(CheckReport, VerdictCountsTheFailuresAndWhatTheyLeaveUnevaluated) {
  EXPECT_EQ(check_verdict(passing()), "PASS: all 7 requirements pass");
  EXPECT_EQ(check_verdict(failing()), "FAIL: 2 requirements fail, 5 pass");
  EXPECT_EQ(check_verdict(hand_built()),
            "FAIL: 1 requirement fails, 1 not evaluated because of it, 2 pass");
  CheckResult incomplete = hand_built();
  incomplete.rows[1].status = CheckStatus::kPass;
  incomplete.rows[3].not_evaluated_because = MissingDesignData{DesignDatum::kLegs};
  incomplete.verdict = CheckVerdict::kIncomplete;
  EXPECT_EQ(check_verdict(incomplete),
            "INCOMPLETE: 1 not evaluated for missing design data, 3 pass");
  const std::string text = check_text(incomplete, kContext);
  EXPECT_NE(text.find("\n    not evaluated: the design has no legs block\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\n  not evaluated because the design has no legs block: range.box\n"),
            std::string::npos)
      << text;
}

TEST(CheckReport, TextHasAHeaderALinePerRowAndEndsWithTheVerdict) {
  const CheckResult hand = hand_built();
  // The margin column and the result: "<sign><number>[ <unit>]  PASS|FAIL|NOT EVALUATED", what
  // drives the row on the indented lines below it.
  const std::regex margin_and_result(
      R"(  ([+-]?[0-9]+(\.[0-9]+)?|n/a)( ([A-Za-z]+))?  (PASS|FAIL|NOT EVALUATED)$)");
  for (const CheckResult* r : {&passing(), &failing(), &hand}) {
    const std::string text = check_text(*r, kContext);
    const std::vector<std::string> lines = lines_of(text);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], "hexapod check: " + r->design_name + " against " + r->requirements_name);
    EXPECT_NE(text.find("\n" + provenance_text(kContext.provenance, "")), std::string::npos);
    EXPECT_NE(text.find("requirements: " + kContext.requirements_origin + " (sha256 "),
              std::string::npos);
    int headers = 0;
    for (const std::string& line : lines)
      if (starts_with(line, "requirement ") && line.find("  result") != std::string::npos)
        ++headers;
    EXPECT_EQ(headers, 1);
    for (const CheckRow& row : r->rows) {
      SCOPED_TRACE(row.id);
      std::vector<std::size_t> matching;
      for (std::size_t k = 0; k < lines.size(); ++k)
        if (starts_with(lines[k], row.id + " ")) matching.push_back(k);
      ASSERT_EQ(matching.size(), 1u);
      const std::string& line = lines[matching[0]];
      EXPECT_LE(line.size(), 100u) << line;
      std::smatch m;
      ASSERT_TRUE(std::regex_search(line, m, margin_and_result)) << line;
      EXPECT_EQ(m[5].str(), check_status_text(row.status));
      if (row.margin) {
        EXPECT_EQ(m[1].str()[0], *row.margin >= 0 ? '+' : '-') << "a met requirement's margin is +";
        EXPECT_EQ(m[4].str().empty(), row.unit.empty());
        const double margin = std::stod(m[1].str());
        EXPECT_NEAR(margin, *row.margin / unit_si(m[4].str()), half_last_digit(m[1].str()));
      } else {
        EXPECT_EQ(m[1].str(), "n/a");
      }
      // The driver, wrapped onto the lines below, indented by 4.
      std::string driver;
      for (std::size_t k = matching[0] + 1; k < lines.size() && starts_with(lines[k], "    ");
           ++k) {
        EXPECT_LE(lines[k].size(), 100u) << lines[k];
        driver += (driver.empty() ? "" : " ") + lines[k].substr(4);
      }
      EXPECT_EQ(driver, check_driver_text(row));
    }
    const auto verdict = std::find(lines.begin(), lines.end(), check_verdict(*r));
    ASSERT_NE(verdict, lines.end());
    if (r->verdict == CheckVerdict::kPass) {
      EXPECT_EQ(lines.back(), check_verdict(*r));
    }
    EXPECT_EQ(text.back(), '\n');
    expect_only_finite_numbers(text);
  }
}

TEST(CheckReport, ADesignWithoutReferencePointsIsSaidOnce) {
  EXPECT_EQ(check_text(passing(), kContext).find("reference points:"), std::string::npos);
  CheckContext context = kContext;
  context.reference_points_given = false;
  const std::string text = check_text(passing(), context);
  const std::size_t at = text.find("\nreference points: the design gives none");
  EXPECT_NE(at, std::string::npos) << text;
  EXPECT_EQ(text.find("reference points:", at + 2), std::string::npos) << "once";
  EXPECT_EQ(support::line_wider_than(text, 100), "");
}

TEST(CheckReport, JsonHasTheVerdictAndEveryRowInItsDisplayUnit) {
  for (const CheckResult* r : {&passing(), &failing()}) {
    const nlohmann::json j = check_json(*r, kContext);
    const bool pass = r->verdict == CheckVerdict::kPass;
    EXPECT_EQ(j.at("verdict"), pass ? "pass" : "fail");
    EXPECT_EQ(j.at("summary"), check_verdict(*r));
    EXPECT_EQ(j.at("design").at("name"), "DECam configuration 2");
    EXPECT_EQ(j.at("design").at("file"), kContext.design_origin);
    EXPECT_EQ(j.at("requirement_set").at("file"), kContext.requirements_origin);
    EXPECT_EQ(j.at("plane"), "focal_plane");
    const nlohmann::json& rows = j.at("requirements");
    ASSERT_EQ(rows.size(), r->rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const CheckRow& row = r->rows[k];
      const nlohmann::json& x = rows[k];
      SCOPED_TRACE(row.id);
      EXPECT_EQ(x.at("id"), row.id);
      EXPECT_EQ(x.at("unit"), row.unit);
      EXPECT_EQ(x.at("status"), row.status == CheckStatus::kPass ? "pass" : "fail");
      EXPECT_TRUE(x.at("not_evaluated_because").is_null());
      EXPECT_EQ(x.at("driver"), check_driver_text(row));
      EXPECT_EQ(x.at("requirement"), check_requirement_text(row));
      for (const char* key : {"required", "achieved", "margin"}) ASSERT_TRUE(x.at(key).is_number());
      const double scale = 1 / row.unit_si;
      EXPECT_NEAR(x.at("required").get<double>(), row.required * scale,
                  kUnitRelative * std::abs(row.required * scale));
      EXPECT_NEAR(x.at("achieved").get<double>(), *row.achieved * scale,
                  kUnitRelative * std::abs(*row.achieved * scale));
      EXPECT_NEAR(x.at("margin").get<double>(), *row.margin * scale,
                  kUnitRelative * std::abs(*row.margin * scale));
      EXPECT_EQ(x.at("margin").get<double>() >= 0, row.status == CheckStatus::kPass);
    }
    // A +-25 um tolerance on x is a 50 um resolution requirement, shown in um; a +-5 um one on z,
    // 10 um; the load rating in N; the range scales as ratios.
    EXPECT_EQ(rows[0].at("id"), "resolution.x");
    EXPECT_EQ(rows[0].at("unit"), "um");
    EXPECT_NEAR(rows[0].at("required").get<double>(), pass ? 50 : 2, kUnitRelative * 50);
    EXPECT_EQ(rows[0].at("sense"), "at_most");
    EXPECT_NEAR(rows[1].at("required").get<double>(), pass ? 10 : 1, kUnitRelative * 10);
    EXPECT_EQ(rows[2].at("unit"), "N");
    EXPECT_NEAR(rows[2].at("required").get<double>(), 25e3, kUnitRelative * 25e3);
    EXPECT_EQ(rows[5].at("id"), "range.box");
    EXPECT_EQ(rows[5].at("unit"), "");
    EXPECT_EQ(rows[5].at("sense"), "at_least");
    EXPECT_EQ(rows[5].at("required"), 1);
    EXPECT_EQ(rows[6].at("unit"), "mm");
    ASSERT_TRUE(j.contains("range_of_motion"));
    EXPECT_EQ(j.at("range_of_motion").at("samples"), 32);
    const nlohmann::json& scales = j.at("range_of_motion").at("largest_scale");
    EXPECT_EQ(scales.size(), 3u);  // x, theta_x and the box
    EXPECT_EQ(scales.at("box").get<double>(), r->range->box_scale.scale);
    expect_only_finite_numbers(j.dump());
  }
  const nlohmann::json hand = check_json(hand_built(), kContext);
  EXPECT_FALSE(hand.contains("range_of_motion"));
  EXPECT_EQ(hand.at("verdict"), "fail");
  // A row not evaluated: null values and the cause, once.
  const nlohmann::json& box = hand.at("requirements").at(3);
  EXPECT_EQ(box.at("status"), "not_evaluated");
  EXPECT_TRUE(box.at("achieved").is_null());
  EXPECT_TRUE(box.at("margin").is_null());
  EXPECT_TRUE(box.at("driver").is_null());
  EXPECT_EQ(box.at("not_evaluated_because"),
            "the Jacobian condition fails at the nominal pose (conditioning)");
}

// The rows of the Markdown table under `heading`, up to the next blank line.
std::vector<std::string> table_rows(const std::string& markdown, const std::string& heading) {
  const std::vector<std::string> lines = lines_of(markdown);
  std::vector<std::string> rows;
  bool in_section = false;
  for (const std::string& line : lines) {
    if (starts_with(line, "## ")) in_section = line == heading;
    if (!in_section) continue;
    if (starts_with(line, "|")) rows.push_back(line);
  }
  return rows;
}

TEST(CheckReport, MarkdownTablesHaveARowPerRequirementAndEscapeBars) {
  for (const CheckResult& r : {passing(), failing(), hand_built()}) {
    SCOPED_TRACE(r.requirements_name);
    const std::string md = check_markdown(r, kContext, {});
    EXPECT_TRUE(starts_with(md, "# " + r.design_name + " against " + r.requirements_name + "\n"));
    EXPECT_NE(md.find("**" + check_verdict(r) + "**"), std::string::npos);
    // Header and separator, then a row per requirement, each with 7 columns: 8 unescaped bars.
    const std::vector<std::string> requirements = table_rows(md, "## Requirements");
    ASSERT_EQ(requirements.size(), r.rows.size() + 2);
    for (const std::string& line : requirements) EXPECT_EQ(unescaped_bars(line), 8) << line;
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      const std::string& line = requirements[k + 2];
      EXPECT_TRUE(starts_with(line, "| `" + r.rows[k].id + "` ")) << line;
      EXPECT_NE(line.find("| " + std::string(check_status_text(r.rows[k].status)) + " |"),
                std::string::npos)
          << line;
    }
    // The provenance table: requirement, source, basis.
    const std::vector<std::string> provenance =
        table_rows(md, "## Where each requirement comes from");
    ASSERT_EQ(provenance.size(), r.rows.size() + 2);
    for (const std::string& line : provenance) EXPECT_EQ(unescaped_bars(line), 4) << line;
    for (std::size_t k = 0; k < r.rows.size(); ++k)
      EXPECT_TRUE(starts_with(provenance[k + 2], "| `" + r.rows[k].id + "` | " +
                                                     source_kind_name(r.rows[k].provenance.kind)))
          << provenance[k + 2];
    EXPECT_EQ(md.find("## Figures"), std::string::npos) << "no figures given";
    expect_only_finite_numbers(md);
  }
  // The driver "|F/w|" is there, escaped.
  const std::string md = check_markdown(hand_built(), kContext, {});
  EXPECT_NE(md.find("\\|F/w\\| 0.5825"), std::string::npos);
  EXPECT_NE(md.find("a \\| b \\| c"), std::string::npos);
  EXPECT_NE(md.find("| `load` | assumption | rating \\| assumed |"), std::string::npos) << md;
}

TEST(CheckReport, MarkdownLinksEachFigureOnce) {
  const std::vector<ReportFigure> figures = {{"check-legs.png", "Leg lengths over the range"},
                                             {"check-scales.png", "The largest scales"}};
  const std::string md = check_markdown(passing(), kContext, figures);
  ASSERT_NE(md.find("\n## Figures\n"), std::string::npos);
  std::size_t images = 0;
  for (std::size_t at = md.find("!["); at != std::string::npos; at = md.find("![", at + 1))
    ++images;
  EXPECT_EQ(images, figures.size());
  for (const ReportFigure& f : figures)
    EXPECT_NE(md.find("![" + f.caption + "](" + f.file + ")"), std::string::npos) << f.file;
  expect_only_finite_numbers(md);
}

}  // namespace
}  // namespace hexapod::io::check_report_test
