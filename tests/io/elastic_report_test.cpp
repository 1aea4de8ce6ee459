// Tests of io/elastic_report.hpp: where the payload's inertia comes from, in words.
#include "hexapod/io/elastic_report.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hexapod::io::elastic_report_test
