// The design vector (src/hexapod/design/parametrization.hpp): the note's configurations round-trip
// through both parametrisations, the symmetric pattern is enforced, and ceres::Jet carries exact
// derivatives from the design variables to the geometry.
#include "hexapod/design/parametrization.hpp"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/kinematics.hpp"

namespace hexapod::parametrization_test {
namespace {

constexpr double kDeg = units::kDeg;
// Ring values are copied or summed once: rounding of a few ulps of 2 pi.
constexpr double kRoundTrip = 1e-12;
// Central differences with h = 1e-6 m on lengths of ~0.7 m: truncation ~h^2 |L'''| ~ 1e-12,
// rounding ~ eps L / h ~ 1e-10.
constexpr double kCentralDifference = 1e-8;

double angle_difference(double a, double b) { return std::remainder(a - b, 2 * units::kPi); }

void expect_same_rings(const RingParameters<double>& a, const RingParameters<double>& b) {
  EXPECT_NEAR(a.motion_radius, b.motion_radius, kRoundTrip);
  EXPECT_NEAR(a.fixed_radius, b.fixed_radius, kRoundTrip);
  EXPECT_NEAR(a.plate_separation, b.plate_separation, kRoundTrip);
  EXPECT_NEAR(a.joint_separation, b.joint_separation, kRoundTrip);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(angle_difference(a.alpha[i], b.alpha[i]), 0, kRoundTrip) << "alpha " << i + 1;
    EXPECT_NEAR(angle_difference(a.beta[i], b.beta[i]), 0, kRoundTrip) << "beta " << i + 1;
  }
  EXPECT_NEAR(a.delta0, b.delta0, kRoundTrip);
  EXPECT_NEAR(a.cm_above_plate, b.cm_above_plate, kRoundTrip);
  EXPECT_NEAR(a.focal_above_cm, b.focal_above_cm, kRoundTrip);
}

TEST(Parametrization, VariablesAreNamedOnce) {
  for (const Parametrization p : {Parametrization::kSymmetric, Parametrization::kFree}) {
    std::set<std::string> names;
    for (const DesignVariable& v : design_variables(p)) names.insert(v.name);
    EXPECT_EQ(names.size(), design_variables(p).size());
  }
  EXPECT_EQ(design_variables(Parametrization::kSymmetric).size(), 10u);
  EXPECT_EQ(design_variables(Parametrization::kFree).size(), 19u);
}

TEST(Parametrization, NoteConfigurationsRoundTrip) {
  for (const int which : {1, 2}) {
    const RingParameters<double> rings = note::configuration(which);
    for (const Parametrization p : {Parametrization::kSymmetric, Parametrization::kFree}) {
      const std::vector<double> values = values_from_rings(p, rings);
      ASSERT_EQ(values.size(), design_variables(p).size());
      expect_same_rings(rings_from_values(p, values), rings);
    }
  }
}

TEST(Parametrization, SymmetricValuesOfConfigurationTwo) {
  const std::vector<double> v =
      values_from_rings(Parametrization::kSymmetric, note::configuration(2));
  EXPECT_NEAR(v[4], 10 * kDeg, kRoundTrip);  // motion pair half-angle (Table 1: 10, 110, 130, ...)
  EXPECT_NEAR(v[5], 10 * kDeg, kRoundTrip);  // fixed pair half-angle (50, 70, ...)
  EXPECT_NEAR(v[6], 60 * kDeg, kRoundTrip);  // fixed pairs centred 60 deg from the motion pairs
  const std::vector<double> one =
      values_from_rings(Parametrization::kSymmetric, note::configuration(1));
  EXPECT_NEAR(one[4], 0, kRoundTrip);  // configuration 1: the joints of a pair coincide
  EXPECT_NEAR(one[5], 0, kRoundTrip);
}

TEST(Parametrization, SymmetricRejectsAnAsymmetricDesign) {
  RingParameters<double> rings = note::configuration(2);
  rings.alpha[3] += 1 * kDeg;
  try {
    values_from_rings(Parametrization::kSymmetric, rings);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("motion_ring_angles[4]"), std::string::npos) << e.what();
  }
  expect_same_rings(
      rings_from_values(Parametrization::kFree, values_from_rings(Parametrization::kFree, rings)),
      rings);
  EXPECT_THROW(rings_from_values(Parametrization::kFree, std::vector<double>(3)),
               std::invalid_argument);
}

// d(leg lengths)/d(each symmetric variable) with ceres::Jet equals central differences.
TEST(Parametrization, JetDerivativesMatchCentralDifferences) {
  using Jet = ceres::Jet<double, 10>;
  const Parametrization p = Parametrization::kSymmetric;
  const std::vector<double> x = values_from_rings(p, note::configuration(2));
  std::vector<Jet> xj(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) xj[k] = Jet(x[k], static_cast<int>(k));
  const Geometry<Jet> gj = ring_geometry(rings_from_values(p, xj));
  const Vec6<Jet> lengths = leg_lengths(gj, gj.base_T_platform_nominal);
  const auto lengths_at = [&](const std::vector<double>& values) {
    const Geometry<double> g = ring_geometry(rings_from_values(p, values));
    return Vec6<double>(leg_lengths(g, g.base_T_platform_nominal));
  };
  constexpr double h = 1e-6;
  for (std::size_t k = 0; k < x.size(); ++k) {
    std::vector<double> up = x, down = x;
    up[k] += h;
    down[k] -= h;
    const Vec6<double> numeric = (lengths_at(up) - lengths_at(down)) / (2 * h);
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(lengths[i].v[k], numeric[i], kCentralDifference)
          << design_variables(p)[k].name << ", leg " << i + 1;
  }
}

}  // namespace
}  // namespace hexapod::parametrization_test
