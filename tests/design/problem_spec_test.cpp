// The problem statement's tables (src/hexapod/design/problem_spec.hpp): every metric and constraint
// family has one name that reads back, and each metric's aggregate says how it may be optimized.
#include "hexapod/design/problem_spec.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hexapod::problem_spec_test {
namespace {

TEST(ProblemSpec, MetricNamesAreUniqueAndIndexed) {
  std::set<std::string> names;
  for (std::size_t k = 0; k < metric_infos().size(); ++k) {
    const MetricInfo& info = metric_infos()[k];
    names.insert(info.name);
    EXPECT_EQ(metric_index(info.metric), k);
    EXPECT_EQ(&metric_info(info.metric), &info);
    EXPECT_GT(info.unit_si, 0);
  }
  EXPECT_EQ(names.size(), metric_infos().size());
  EXPECT_EQ(metric_info(Metric::kFirstMode).aggregate, Aggregate::kMin);
  EXPECT_EQ(metric_info(Metric::kAllowedStep).aggregate, Aggregate::kMin);
  EXPECT_EQ(metric_info(Metric::kMaxForcePerWeight).aggregate, Aggregate::kMax);
  EXPECT_STREQ(metric_info(Metric::kAllowedStep).unit, "um");
}

TEST(ProblemSpec, ConstraintFamilyNamesRoundTrip) {
  for (int k = 0; k < 7; ++k) {
    const auto family = static_cast<ConstraintFamily>(k);
    ConstraintFamily back;
    ASSERT_TRUE(constraint_family_from_name(constraint_family_name(family), &back));
    EXPECT_EQ(back, family);
  }
  ConstraintFamily unused;
  EXPECT_FALSE(constraint_family_from_name("resolutions", &unused));
}

}  // namespace
}  // namespace hexapod::problem_spec_test
