// Verifies core/resolution.hpp and core/compliance.hpp: Eqs. 10-11 (row root-sum-squares and
// absolute row sums of the inverse Jacobian), the conversion of the Jacobian to the note's um and
// arcsec units, and the bar compliance of the note's Eq. 20.
#include "hexapod/core/resolution.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexapod/core/compliance.hpp"
#include "hexapod/core/units.hpp"

namespace hexapod::resolution_test {
namespace {

// Sums and norms of a few O(1) numbers: a few ulps.
constexpr double kRoundoff = 1e-14;
// The note's and our printed values carry four significant digits.
constexpr double kFourDigitsOfUmPerArcsec = 1e-4;
constexpr double kFourDigitsOfUmPerKgf = 1e-4;
constexpr double kThreeDigitsOfMPerN = 0.01e-9;
// The note rounds Eq. 20 to two significant digits.
constexpr double kNoteRounding = 0.0005;

// Rows chosen so that root-sum-squares and absolute sums are whole numbers and differ.
Mat6<double> hand_made_matrix() {
  Mat6<double> d;
  d << 3, 4, 0, 0, 0, 0,     //
      -1, 2, -2, 0, 0, 0,    //
      0, 0, 0, 0, 0, -7,     //
      1, 1, 1, 1, 0, 0,      //
      2, -3, 6, 0, 0, 0,     //
      -1, -1, -1, -1, 4, 0;  //
  return d;
}

TEST(ResolutionTest, SigmaPerSigmaLIsTheRowRootSumSquare) {
  const Vec6<double> expected = (Vec6<double>() << 5, 3, 7, 2, 7, std::sqrt(20.0)).finished();
  EXPECT_LT((sigma_per_sigma_L(hand_made_matrix()) - expected).cwiseAbs().maxCoeff(), kRoundoff);
}

TEST(ResolutionTest, HPerSLIsTheAbsoluteRowSum) {
  const Vec6<double> expected = (Vec6<double>() << 7, 5, 7, 4, 11, 8).finished();
  EXPECT_LT((h_per_S_L(hand_made_matrix()) - expected).cwiseAbs().maxCoeff(), kRoundoff);
}

TEST(ResolutionTest, UmPerArcsecPerMetreIs4Point8481) {
  EXPECT_NEAR(kUmPerArcsecPerM, (units::kPi / 648000) / 1e-6, kRoundoff);
  EXPECT_NEAR(kUmPerArcsecPerM, 4.8481, kFourDigitsOfUmPerArcsec);
}

TEST(ResolutionTest, NoteUnitsScaleOnlyTheRotationColumns) {
  const Mat6<double> si = hand_made_matrix();
  const Mat6<double> note = jacobian_in_note_units(si);
  EXPECT_LT((note.leftCols<3>() - si.leftCols<3>()).cwiseAbs().maxCoeff(), kRoundoff);
  EXPECT_LT((note.rightCols<3>() - kUmPerArcsecPerM * si.rightCols<3>()).cwiseAbs().maxCoeff(),
            kRoundoff);
}

TEST(ResolutionTest, Eq20OneInchSteelBarOf68Centimetres) {
  const double modulus = 200e9;  // Pa, steel
  const double length = 0.68;    // m, configuration 2's legs
  const double area = units::kPi * std::pow(units::kInch / 2, 2);
  const double compliance = bar_compliance(length, area, modulus);  // m/N
  EXPECT_NEAR(compliance, 6.71e-9, kThreeDigitsOfMPerN);
  const double um_per_kgf = compliance * units::kStandardGravity / units::kUm;
  EXPECT_NEAR(um_per_kgf, 0.0658, kFourDigitsOfUmPerKgf);
  EXPECT_NEAR(um_per_kgf, 0.066, kNoteRounding);  // the note's Eq. 20
}

}  // namespace
}  // namespace hexapod::resolution_test
