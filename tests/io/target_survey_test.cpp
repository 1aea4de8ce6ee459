// Tests of io/target_survey.hpp: a survey reads to SI points in target order, writes back to the
// same, is told as its own kind of file, and every bad entry is reported at its line, column and
// key; the check against the data names both files.
#include "hexapod/io/target_survey.hpp"

#include <gtest/gtest.h>

#include <string>

#include "hexapod/core/units.hpp"
#include "hexapod/io/design_loader.hpp"
#include "support/input_errors.hpp"

namespace hexapod::io::target_survey_test {
namespace {

constexpr double kMm = units::kMm;
// 9 decimals of a mm: 1e-12 m.
constexpr double kWritten_m = 1e-12;

TargetSurvey read(const std::string& text) { return read_survey_text(text, "s.yaml"); }

std::string error_of(const std::string& text) {
  return support::input_error_of([&] { read(text); });
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\ndoes not contain\n'" << part << "'";
}

TEST(TargetSurvey, ReadsThePointsInTargetOrder) {
  const TargetSurvey s = read(
      "# nests surveyed 2026-11-02\n"
      "platform_targets:\n"
      "  T2: [0 mm, 612.5 mm, 0 mm]\n"
      "  T1: [612.5 mm, 0 mm, 0 mm]\n"
      "  T3: [-0.6125 m, 0 m, 10 um]\n"
      "base_targets:\n"
      "  B1: [786.5 mm, 0 mm, 0 mm]\n");
  ASSERT_EQ(s.platform.size(), 3u);
  EXPECT_EQ(s.platform[0], Vec3<double>(612.5, 0, 0) * kMm);
  EXPECT_EQ(s.platform[1], Vec3<double>(0, 612.5, 0) * kMm);
  EXPECT_NEAR(s.platform[2].z(), 10e-6, 1e-18);
  ASSERT_EQ(s.base.size(), 1u);
  EXPECT_TRUE(read("base_targets: {B1: [1 m, 0 m, 0 m]}\n").platform.empty());
}

TEST(TargetSurvey, WritesWhatItReads) {
  TargetSurvey s;
  s.platform = {Vec3<double>(0.6125, 1e-4, -0.001234567891), Vec3<double>(-0.3, 0.5, 0)};
  s.base = {Vec3<double>(0.8, 0, 0), Vec3<double>(0, 0.8, 0), Vec3<double>(-0.8, 0, 0)};
  const std::string text = survey_yaml(s, {"a survey"});
  EXPECT_EQ(text.rfind("# a survey\nplatform_targets:\n  T1: [612.500000000 mm, ", 0), 0u) << text;
  const TargetSurvey back = read(text);
  ASSERT_EQ(back.platform.size(), 2u);
  ASSERT_EQ(back.base.size(), 3u);
  for (std::size_t j = 0; j < 2; ++j)
    EXPECT_LT((back.platform[j] - s.platform[j]).norm(), kWritten_m);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_LT((back.base[c] - s.base[c]).norm(), kWritten_m);
}

TEST(TargetSurvey, BadEntriesNameTheirPlace) {
  EXPECT_TRUE(Contains(error_of("platform_targets:\n  T1: [1 mm, 2 mm]\n"),
                       "s.yaml:2:7: platform_targets.T1: expected 3 lengths [x, y, z], got 2"));
  EXPECT_TRUE(Contains(error_of("platform_targets:\n  T1: [1, 2 mm, 3 mm]\n"),
                       "s.yaml:2:8: platform_targets.T1[1]: missing unit"));
  EXPECT_TRUE(Contains(error_of("platform_targets:\n  T1: [1 mm, 2 mm, 3 mm]\n  T3: [1 mm, 2 mm, "
                                "3 mm]\n"),
                       "s.yaml:3:3: platform_targets.T3: expected a target name T1 to T2 "
                       "(numbered without gaps), got 'T3'"));
  EXPECT_TRUE(Contains(error_of("platform_targets:\n  B1: [1 mm, 2 mm, 3 mm]\n"),
                       "expected a target name T1 to T1"));
  EXPECT_TRUE(Contains(error_of("platform_target:\n  T1: [1 mm, 2 mm, 3 mm]\n"),
                       "s.yaml:1:1: platform_target: unknown key, did you mean "
                       "'platform_targets'?"));
  EXPECT_TRUE(Contains(error_of("platform_targets: {}\n"), "expected targets T1, ..."));
  EXPECT_TRUE(
      Contains(error_of("platform_targets:\n  T1: [1 mm, 2 mm, 3 mm]\n  T1: [1 mm, 2 mm, 3 mm]\n"),
               "duplicate key"));
}

TEST(TargetSurvey, IsAKindOfItsOwn) {
  EXPECT_TRUE(Contains(support::input_error_of([] {
                         load_design_text("platform_targets:\n  T1: [1 mm, 2 mm, 3 mm]\n", "s.yaml",
                                          {});
                       }),
                       "s.yaml:1:1: this looks like a target survey, not a design: give it to "
                       "`calibrate --targets`"));
  EXPECT_TRUE(Contains(error_of("name: x\ngeometry: {type: rings}\n"),
                       "this looks like a design, not a target survey"));
}

TEST(TargetSurvey, TheCheckAgainstTheDataNamesBothFiles) {
  TargetData data;
  data.source = "d.csv";
  data.platform_targets = 4;
  data.base_targets = 3;
  TargetSurvey s;
  s.platform.resize(3);
  EXPECT_TRUE(Contains(support::input_error_of([&] { check_survey_against(data, s, "s.yaml"); }),
                       "s.yaml: platform_targets gives 3 platform targets (T1 to T3), but d.csv "
                       "sights 4 platform targets (T1 to T4)"));
  s.platform.resize(4);
  EXPECT_TRUE(Contains(support::input_error_of([&] { check_survey_against(data, s, "s.yaml"); }),
                       "s.yaml: base_targets gives no base targets, but d.csv sights 3 base "
                       "targets (B1 to B3)"));
  EXPECT_TRUE(Contains(support::input_error_of([&] { check_survey_against(data, {}, ""); }),
                       "d.csv: the data sights 3 base targets (B1 to B3), whose positions in the "
                       "base frame a survey gives: --targets SURVEY with base_targets"));
  s.base.resize(3);
  EXPECT_NO_THROW(check_survey_against(data, s, "s.yaml"));
  data.base_targets = 0;
  EXPECT_TRUE(Contains(support::input_error_of([&] { check_survey_against(data, s, "s.yaml"); }),
                       "s.yaml: base_targets gives 3 base targets (B1 to B3), but d.csv sights "
                       "no base targets"));
}

}  // namespace
}  // namespace hexapod::io::target_survey_test
