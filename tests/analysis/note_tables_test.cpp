// The note's printed tables against our analysis:
//   Eqs. 8, 9, 12, 13, 16, 17 within 0.002 of every legible entry, except the documented entries
//   where the note's one-sided finite motions move the printed value further; those must be
//   reproduced by re-running the note's method (note_method.hpp) to 0.001;
//   Eqs. 10, 11, 14, 15, 18, 19 and Table 5 within 0.02; max |F/w| about 0.60 for configuration 1;
//   zenith forces 0.231 and 0.227; the Eq. 20 unit check.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/analysis/note_method.hpp"
#include "hexapod/analysis/note_values.hpp"
#include "hexapod/core/compliance.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::note_tables_test {
namespace {

// Three printed decimals: half a unit of rounding plus one unit in the last place.
constexpr double kMatrixTolerance = 0.002;
// Two printed decimals.
constexpr double kVectorTolerance = 0.02;
// How closely the note's own method must reproduce an exception: a quarter of the 0.004 that the
// rounding of two printed decimals of a finite difference can reach, twice the largest seen.
constexpr double kNoteMethodTolerance = 0.001;

bool listed(const note::Matrix& m, int i, int j) {
  for (const note::Exception& e : note::finite_motion_exceptions())
    if (m.equation == std::string(e.equation) && e.row == i && e.col == j) return true;
  return false;
}

struct Results {
  Mat6<double> ours, note_method;
};

Results results_for(const note::Matrix& m) {
  const Geometry<double> g = ring_geometry(note::configuration(m.configuration));
  const PlaneAnalysis plane = analyze_plane(g, m.plane);
  const Mat6<double> fd = finite_motion_jacobian(g, m.plane);
  if (m.is_inverse) return {plane.inverse, fd.inverse()};
  return {plane.jacobian, fd};
}

TEST(NoteTables, MatricesMatchWithinTolerance) {
  int checked = 0;
  for (const note::Matrix& m : note::matrices()) {
    const Results r = results_for(m);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!m.legible[i][j] || listed(m, i, j)) continue;
        EXPECT_NEAR(r.ours(i, j), m.printed[i][j], kMatrixTolerance)
            << m.equation << " row " << i + 1 << " column " << j + 1;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 36 - 1 - static_cast<int>(note::finite_motion_exceptions().size()));
}

TEST(NoteTables, ExceptionsAreTheNotesFiniteMotions) {
  for (const note::Matrix& m : note::matrices()) {
    const Results r = results_for(m);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!listed(m, i, j)) continue;
        // Listed only when really beyond the tolerance, so the list cannot grow stale.
        EXPECT_GT(std::abs(r.ours(i, j) - m.printed[i][j]), kMatrixTolerance)
            << m.equation << " row " << i + 1 << " column " << j + 1;
        EXPECT_NEAR(r.note_method(i, j), m.printed[i][j], kNoteMethodTolerance)
            << m.equation << " row " << i + 1 << " column " << j + 1;
      }
    }
  }
}

TEST(NoteTables, NotesMethodReproducesEveryPrintedEntry) {
  for (const note::Matrix& m : note::matrices()) {
    const Results r = results_for(m);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!m.legible[i][j]) continue;
        EXPECT_NEAR(r.note_method(i, j), m.printed[i][j], kNoteMethodTolerance)
            << m.equation << " row " << i + 1 << " column " << j + 1;
      }
    }
  }
}

TEST(NoteTables, Eq9MissingEntryIsTheMirrorOfItsNeighbour) {
  // The printed second row has five numbers; by the design's mirror symmetry the missing fourth
  // entry equals minus the third (-0.260).
  const PlaneAnalysis p =
      analyze_plane(ring_geometry(note::configuration(1)), ReferencePoint::kMotionPlate);
  EXPECT_NEAR(p.inverse(1, 3), -0.260, kMatrixTolerance);
}

TEST(NoteTables, ResolutionVectorsMatch) {
  for (const note::Vector& v : note::vectors()) {
    const PlaneAnalysis p =
        analyze_plane(ring_geometry(note::configuration(v.configuration)), v.plane);
    const Vec6<double> ours =
        v.kind == note::VectorKind::kSigma ? p.sigma_per_sigma_L : p.h_per_S_L;
    for (int k = 0; k < 6; ++k) {
      if (!v.legible[k]) continue;
      EXPECT_NEAR(ours[k], v.printed[k], kVectorTolerance)
          << v.equation << " configuration " << v.configuration << " axis " << k;
    }
  }
}

TEST(NoteTables, SigmaOfRotationsDoesNotDependOnThePlane) {
  // Moving the reference point changes only how rotations map to translations (Eq. 16 vs 12).
  const Geometry<double> g = ring_geometry(note::configuration(2));
  const PlaneAnalysis mp = analyze_plane(g, ReferencePoint::kMotionPlate);
  const PlaneAnalysis fp = analyze_plane(g, ReferencePoint::kFocalPlane);
  for (int k = 2; k < 6; ++k) EXPECT_NEAR(mp.sigma_per_sigma_L[k], fp.sigma_per_sigma_L[k], 1e-12);
  EXPECT_GT(fp.sigma_per_sigma_L[0], mp.sigma_per_sigma_L[0] + 0.5);
}

TEST(NoteTables, MaximumForceOfConfiguration1IsAbout06) {
  const Analysis a = analyze(ring_geometry(note::configuration(1)));
  // "about 0.6": the exact maximum is 0.6026.
  EXPECT_NEAR(a.forces.max_abs_per_weight, note::kMaxForcePerWeight, 0.005);
  EXPECT_LT(a.forces.max_abs_per_weight, note::kRuleOfThumbForcePerWeight);
}

TEST(NoteTables, VerticalForces) {
  const Analysis a1 = analyze(ring_geometry(note::configuration(1)));
  const Analysis a2 = analyze(ring_geometry(note::configuration(2)));
  for (int i = 0; i < kLegs; ++i) {
    // Printed to three decimals.
    EXPECT_NEAR(a1.forces.zenith_per_weight[i], note::kZenithForceConfiguration1, 0.0005);
    EXPECT_NEAR(a2.forces.zenith_per_weight[i], note::kZenithForceConfiguration2, 0.0005);
  }
  // Six legs carry the weight: their vertical components sum to it (f_z = 0.733 for config 2).
  EXPECT_NEAR(a2.forces.zenith_per_weight.sum() * a2.motion_plate.jacobian(0, 2), 1.0, 1e-12);
}

TEST(NoteTables, Eq20UnitCheck) {
  const double area = units::kPi * std::pow(units::kInch / 2, 2);
  EXPECT_NEAR(area, 5.07e-4, 0.005e-4);  // the note's A
  const double um_per_kgf =
      bar_compliance(0.68, area, 200e9) * units::kStandardGravity / units::kUm;
  EXPECT_NEAR(um_per_kgf, note::kEq20UmPerKgf, 0.0005);  // printed to three decimals
}

TEST(NoteTables, StepSizesAfterEq19) {
  const Analysis a = analyze(ring_geometry(note::configuration(2)));
  // The note: lateral 16 um (50/3.2), tip and tilt 3 um (2/0.6); its "6 um (10/1.36)" for focus
  // is an arithmetic slip, 10/1.36 = 7.35.
  EXPECT_NEAR(*a.steps.allowed_step[kX] / units::kUm, 50 / 3.2477, 1e-3);
  EXPECT_NEAR(*a.steps.allowed_step[kZ] / units::kUm, 10 / 1.3644, 1e-3);
  EXPECT_NEAR(a.steps.required_step / units::kUm, 2 / 0.6052, 1e-3);
  EXPECT_EQ(a.steps.limiting_axis, kThetaX);
  EXPECT_NEAR(a.steps.required_step / units::kUm, note::kStepTipTiltUm, 0.5);
}

}  // namespace
}  // namespace hexapod::note_tables_test
