#include "hexapod/analysis/note_values.hpp"

#include "hexapod/core/units.hpp"

namespace hexapod::note {
namespace {

using Rows = std::array<std::array<double, 6>, 6>;
using Legible = std::array<std::array<bool, 6>, 6>;

constexpr Legible kAllLegible = {{{1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1}}};

// Eq. 9's second row is printed with five numbers, "-0.520 -0.260 0.260 0.260 0.520": the fourth
// entry is missing (the analytic row is -0.520 -0.260 0.260 -0.260 0.260 0.520).
constexpr Legible kEq9Legible = {{{1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 0, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1},
                                  {1, 1, 1, 1, 1, 1}}};

constexpr Rows kEq8 = {{{0.264, -0.640, 0.721, 0.000, -2.141, -1.902},
                        {-0.686, -0.091, 0.721, 1.855, 1.070, 1.903},
                        {0.423, 0.549, 0.721, 1.854, 1.071, -1.902},
                        {0.423, -0.548, 0.721, -1.855, 1.071, 1.903},
                        {-0.686, 0.092, 0.721, -1.854, 1.070, -1.902},
                        {0.264, 0.641, 0.721, 0.000, -2.141, 1.903}}};
constexpr Rows kEq9 = {{{0.000, -0.450, 0.451, 0.450, -0.451, 0.000},
                        {-0.520, -0.260, 0.260, 0.0, 0.260, 0.520},
                        {0.231, 0.231, 0.231, 0.231, 0.231, 0.231},
                        {0.064, 0.167, 0.103, -0.103, -0.167, -0.064},
                        {-0.156, 0.022, 0.133, 0.133, 0.022, -0.156},
                        {-0.088, 0.088, -0.088, 0.088, -0.088, 0.088}}};
constexpr Rows kEq12 = {{{0.211, -0.647, 0.733, 0.070, -2.243, -1.999},
                         {-0.665, -0.140, 0.733, 1.980, 1.062, 2.002},
                         {0.456, 0.506, 0.733, 1.908, 1.184, -1.999},
                         {0.456, -0.505, 0.733, -1.909, 1.184, 2.002},
                         {-0.665, 0.142, 0.733, -1.976, 1.062, -1.999},
                         {0.211, 0.647, 0.733, -0.068, -2.243, 2.002}}};
constexpr Rows kEq13 = {{{0.016, -0.449, 0.434, 0.433, -0.450, 0.016},
                         {-0.510, -0.241, 0.269, -0.269, 0.241, 0.510},
                         {0.228, 0.227, 0.227, 0.227, 0.228, 0.227},
                         {0.048, 0.151, 0.103, -0.103, -0.151, -0.048},
                         {-0.147, 0.032, 0.115, 0.115, 0.032, -0.147},
                         {-0.083, 0.083, -0.083, 0.083, -0.083, 0.083}}};
constexpr Rows kEq16 = {{{0.211, -0.647, 0.733, -2.052, -2.929, -1.999},
                         {-0.665, -0.140, 0.733, 1.522, 3.253, 2.002},
                         {0.456, 0.506, 0.733, 3.575, -0.305, -1.999},
                         {0.456, -0.505, 0.733, -3.568, -0.305, 2.002},
                         {-0.665, 0.142, 0.733, -1.505, 3.253, -1.999},
                         {0.211, 0.647, 0.733, 2.064, -2.929, 2.002}}};
constexpr Rows kEq17 = {{{-0.467, -0.343, 0.812, 0.811, -0.345, -0.467},
                         {-0.667, -0.739, -0.071, 0.071, 0.739, 0.667},
                         {0.229, 0.226, 0.225, 0.226, 0.228, 0.229},
                         {0.048, 0.151, 0.103, -0.103, -0.151, -0.048},
                         {-0.147, 0.032, 0.115, 0.115, 0.032, -0.147},
                         {-0.083, 0.083, -0.083, 0.083, -0.083, 0.083}}};

constexpr std::array<bool, 6> kRowLegible = {1, 1, 1, 1, 1, 1};
constexpr std::array<bool, 6> kRowGarbled = {0, 0, 0, 0, 0, 0};

}  // namespace

RingParameters<double> configuration(int which) {
  constexpr double mm = units::kMm, deg = units::kDeg;
  constexpr double alpha1[6] = {0, 120, 120, 240, 240, 360};
  constexpr double beta1[6] = {60, 60, 180, 180, 300, 300};
  constexpr double alpha2[6] = {10, 110, 130, 230, 250, 350};
  constexpr double beta2[6] = {50, 70, 170, 190, 290, 310};
  RingParameters<double> p;
  p.motion_radius = 612.5 * mm;
  p.fixed_radius = 715.0 * mm;
  p.plate_separation = 697 * mm;
  p.joint_separation = (which == 1 ? 697 : 500) * mm;
  p.delta0 = 0;
  p.cm_above_plate = 100 * mm;
  p.focal_above_cm = 578 * mm;
  for (int i = 0; i < kLegs; ++i) {
    p.alpha[i] = (which == 1 ? alpha1[i] : alpha2[i]) * deg;
    p.beta[i] = (which == 1 ? beta1[i] : beta2[i]) * deg;
  }
  return p;
}

Design design(int which) {
  Design d;
  d.name = "DECam configuration " + std::to_string(which);
  d.source = "Gutierrez & Stefanik (2008), Tables 1 and 2 and Section 5";
  d.rings = configuration(which);
  d.geometry = ring_geometry(*d.rings);
  d.payload.mass = kCameraMass;
  LegCompliance<double> leg{};
  leg.modulus = kLegModulus;
  leg.area = units::kPi * kLegDiameter * kLegDiameter / 4;
  d.legs.emplace();
  d.legs->fill(leg);
  return d;
}

std::vector<Variant> table3_variants() {
  constexpr double mm = units::kMm;
  const RingParameters<double> base = configuration(1);
  std::vector<Variant> v(6, {"", base});
  v[0].label = "5.1: B = 0 mm";
  v[0].parameters.cm_above_plate = 0;
  v[1].label = "5.2: B = 150 mm";
  v[1].parameters.cm_above_plate = 150 * mm;
  v[2].label = "5.3: B = 200 mm";
  v[2].parameters.cm_above_plate = 200 * mm;
  v[3].label = "5.4: A = A' = 460 mm";
  v[3].parameters.plate_separation = v[3].parameters.joint_separation = 460 * mm;
  v[4].label = "5.5: A = A' = 350 mm";
  v[4].parameters.plate_separation = v[4].parameters.joint_separation = 350 * mm;
  v[5].label = "5.6: R = r = 612.5 mm";
  v[5].parameters.fixed_radius = base.motion_radius;
  return v;
}

std::vector<Variant> table4_variants() {
  constexpr double mm = units::kMm;
  const RingParameters<double> base = configuration(2);
  std::vector<Variant> v(6, {"", base});
  v[0].label = "6.1: as Table 2";
  v[1].label = "6.2: B = 0 mm";
  v[1].parameters.cm_above_plate = 0;
  v[2].label = "6.3: B = 150 mm";
  v[2].parameters.cm_above_plate = 150 * mm;
  v[3].label = "6.4: B = 200 mm";
  v[3].parameters.cm_above_plate = 200 * mm;
  v[4].label = "6.5: A = 460 mm, A' = 300 mm";
  v[4].parameters.plate_separation = 460 * mm;
  v[4].parameters.joint_separation = 300 * mm;
  v[5].label = "6.6: R = r = 612.5 mm";
  v[5].parameters.fixed_radius = base.motion_radius;
  return v;
}

const std::vector<Matrix>& matrices() {
  static const std::vector<Matrix> kMatrices = {
      {"Eq. 8", 1, ReferencePoint::kMotionPlate, false, kEq8, kAllLegible},
      {"Eq. 9", 1, ReferencePoint::kMotionPlate, true, kEq9, kEq9Legible},
      {"Eq. 12", 2, ReferencePoint::kMotionPlate, false, kEq12, kAllLegible},
      {"Eq. 13", 2, ReferencePoint::kMotionPlate, true, kEq13, kAllLegible},
      {"Eq. 16", 2, ReferencePoint::kFocalPlane, false, kEq16, kAllLegible},
      {"Eq. 17", 2, ReferencePoint::kFocalPlane, true, kEq17, kAllLegible},
  };
  return kMatrices;
}

const std::vector<Vector>& vectors() {
  using enum VectorKind;
  constexpr auto mp = ReferencePoint::kMotionPlate, fp = ReferencePoint::kFocalPlane;
  static const std::vector<Vector> kVectors = {
      {"Eq. 10", 1, mp, kSigma, {0.90, 0.90, 0.57, 0.29, 0.29, 0.22}, kRowLegible},
      {"Eq. 11", 1, mp, kH, {1.80, 2.10, 1.39, 0.67, 0.62, 0.53}, kRowLegible},
      {"Eq. 14", 2, mp, kSigma, {0.88, 0.88, 0.56, 0.27, 0.27, 0.20}, kRowLegible},
      {"Eq. 15", 2, mp, kH, {1.80, 2.04, 1.36, 0.60, 0.59, 0.50}, kRowLegible},
      {"Eq. 18", 2, fp, kSigma, {1.41, 1.41, 0.56, 0.27, 0.27, 0.20}, kRowLegible},
      {"Eq. 19", 2, fp, kH, {3.24, 2.96, 1.36, 0.60, 0.59, 0.50}, kRowLegible},
      {"Table 5", 1, mp, kSigma, {0.90, 0.90, 0.57, 0.29, 0.29, 0.22}, kRowLegible},
      {"Table 5", 2, mp, kSigma, {0.88, 0.88, 0.56, 0.27, 0.27, 0.20}, kRowLegible},
      {"Table 5", 2, fp, kSigma, {1.41, 1.41, 0.56, 0.27, 0.27, 0.20}, kRowLegible},
      {"Table 5", 1, mp, kH, {1.80, 2.10, 1.39, 0.67, 0.62, 0.53}, kRowLegible},
      // Table 5's h rows for configuration 2 are garbled in our copy of the note.
      {"Table 5", 2, mp, kH, {0, 0, 0, 0, 0, 0}, kRowGarbled},
      {"Table 5", 2, fp, kH, {0, 0, 0, 0, 0, 0}, kRowGarbled},
  };
  return kVectors;
}

}  // namespace hexapod::note

namespace hexapod::note {

const std::vector<Exception>& finite_motion_exceptions() {
  static const std::vector<Exception> kExceptions = {
      {"Eq. 12", 1, 3}, {"Eq. 12", 2, 4}, {"Eq. 12", 3, 4},                    //
      {"Eq. 16", 0, 3}, {"Eq. 16", 0, 4}, {"Eq. 16", 1, 3}, {"Eq. 16", 1, 4},  //
      {"Eq. 16", 2, 3}, {"Eq. 16", 2, 4}, {"Eq. 16", 3, 3}, {"Eq. 16", 3, 4},  //
      {"Eq. 16", 4, 3}, {"Eq. 16", 4, 4}, {"Eq. 16", 5, 3}, {"Eq. 16", 5, 4},  //
      {"Eq. 17", 2, 2},
  };
  return kExceptions;
}

}  // namespace hexapod::note
