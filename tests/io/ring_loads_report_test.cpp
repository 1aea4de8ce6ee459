// Tests of io/ring_loads_report.hpp: in N with the payload's mass (the per-weight values times the
// weight), "n/a" in text and null in JSON with the reason without it; text lines fit 100 columns.
#include "hexapod/io/ring_loads_report.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "hexapod/analysis/design_analysis.hpp"
#include "hexapod/core/units.hpp"
#include "support/note_designs.hpp"

namespace hexapod::io::ring_loads_report_test {
namespace {

TEST(RingLoadsReport, InNewtonsWithAMassAndNotAvailableWithout) {
  Design d = support::note_design(2);
  const RingLoads loads = analyze_ring_loads(d.geometry, analyze(d.geometry).forces);
  nlohmann::json without;
  add_ring_loads_json(d, loads, without);
  EXPECT_TRUE(without["ring_loads"]["fixed"][0]["worst_force_N"].is_null());
  EXPECT_TRUE(without["ring_loads"]["weight_N"].is_null());
  EXPECT_EQ(without["ring_loads"]["not_in_N"], "needs payload.mass");
  EXPECT_NE(ring_loads_text(d, loads).find("forces in N: n/a (needs payload.mass)"),
            std::string::npos);

  d.payload.mass = 3000;
  nlohmann::json with;
  add_ring_loads_json(d, loads, with);
  const double weight = 3000 * units::kStandardGravity;
  EXPECT_DOUBLE_EQ(with["ring_loads"]["motion"][1]["worst_force_N"].get<double>(),
                   loads.motion[1].worst_per_weight * weight);
  EXPECT_DOUBLE_EQ(with["ring_loads"]["fixed"][2]["worst_couple_Nm"].get<double>(),
                   loads.fixed[2].worst_couple_per_weight * weight);
  EXPECT_EQ(with["ring_loads"]["motion"][0]["legs"], nlohmann::json::array({1, 6}));
  std::istringstream text(ring_loads_text(d, loads));
  for (std::string line; std::getline(text, line);) EXPECT_LE(line.size(), 100u) << line;
}

}  // namespace
}  // namespace hexapod::io::ring_loads_report_test
