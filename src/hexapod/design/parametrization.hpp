// The design vector: the variables an optimizer may free and the geometry they give, templated on
// the scalar so that ceres::Jet carries exact derivatives through every metric
// (docs/optimization.md, "The problem as a nonlinear program"). The ring forms give the ring
// parameters (core/ring_geometry.hpp, note Eqs. 1-2); the joint forms, any design's joint
// coordinates (design/joint_parametrization.hpp).
//
// clang-format off
//   free (19 values)       r, R, A, A', alpha_1..6, beta_1..6, delta0, B, C: every ring value
//   symmetric (10 values)  r, R, A, A', h_m, h_f, o, delta0, B, C with three-fold symmetry:
//                          motion pairs centred at c_k = 120 k deg, fixed pairs at o + 120 k deg,
//                          alpha = (c0 + h_m, c1 - h_m, c1 + h_m, c2 - h_m, c2 + h_m, c0 - h_m)
//                          beta  = (d0 - h_f, d0 + h_f, d1 - h_f, d1 + h_f, d2 - h_f, d2 + h_f)
//                          (the note's configurations: h_m = h_f = 0 (1) or 10 deg (2), o = 60 deg)
// clang-format on
// Values are SI (m, rad); names are the design file's keys where one exists.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/core/ring_geometry.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/design/joint_parametrization.hpp"

namespace hexapod {

enum class Parametrization { kSymmetric, kFree, kJoints, kSymmetricJoints };

inline bool joint_form(Parametrization p) {
  return p == Parametrization::kJoints || p == Parametrization::kSymmetricJoints;
}

struct DesignVariable {
  std::string name;  // "plate_separation", "motion_ring_angles[3]", "base_joints[2].z"
  bool angle;        // rad (else m)
};

// The variables of a parametrisation, in the order of its value vector.
inline const std::vector<DesignVariable>& design_variables(Parametrization p) {
  static const std::vector<DesignVariable> symmetric = {
      {"motion_ring_radius", false},    {"fixed_ring_radius", false},
      {"plate_separation", false},      {"joint_plane_separation", false},
      {"motion_pair_half_angle", true}, {"fixed_pair_half_angle", true},
      {"fixed_pair_offset", true},      {"ring_rotation", true},
      {"cm_above_motion_plate", false}, {"focal_plane_above_cm", false}};
  static const std::vector<DesignVariable> free = [] {
    std::vector<DesignVariable> v = {{"motion_ring_radius", false},
                                     {"fixed_ring_radius", false},
                                     {"plate_separation", false},
                                     {"joint_plane_separation", false}};
    for (int i = 1; i <= kLegs; ++i)
      v.push_back({"motion_ring_angles[" + std::to_string(i) + "]", true});
    for (int i = 1; i <= kLegs; ++i)
      v.push_back({"fixed_ring_angles[" + std::to_string(i) + "]", true});
    v.push_back({"ring_rotation", true});
    v.push_back({"cm_above_motion_plate", false});
    v.push_back({"focal_plane_above_cm", false});
    return v;
  }();
  static const auto joints = [](bool symmetric_joints) {
    std::vector<DesignVariable> v;
    for (std::string& name : joint_variable_names(symmetric_joints))
      v.push_back({std::move(name), false});
    return v;
  };
  static const std::vector<DesignVariable> free_joints = joints(false);
  static const std::vector<DesignVariable> symmetric_joints = joints(true);
  switch (p) {
    case Parametrization::kSymmetric:
      return symmetric;
    case Parametrization::kFree:
      return free;
    case Parametrization::kJoints:
      return free_joints;
    case Parametrization::kSymmetricJoints:
      return symmetric_joints;
  }
  throw std::invalid_argument("design_variables: unknown parametrization");
}

// The ring parameters of a value vector (design_variables order).
template <typename T>
RingParameters<T> rings_from_values(Parametrization p, const std::vector<T>& values) {
  if (values.size() != design_variables(p).size())
    throw std::invalid_argument("rings_from_values: wrong number of values");
  RingParameters<T> rings;
  rings.motion_radius = values[0];
  rings.fixed_radius = values[1];
  rings.plate_separation = values[2];
  rings.joint_separation = values[3];
  if (p == Parametrization::kFree) {
    for (int i = 0; i < kLegs; ++i) {
      rings.alpha[i] = values[4 + i];
      rings.beta[i] = values[10 + i];
    }
    rings.delta0 = values[16];
    rings.cm_above_plate = values[17];
    rings.focal_above_cm = values[18];
    return rings;
  }
  const T& h_m = values[4];
  const T& h_f = values[5];
  const T& offset = values[6];
  const T third = T(2 * units::kPi / 3);
  // Motion pairs at 0, 120, 240 deg; leg 1 takes the upper joint of pair 0 and leg 6 its lower
  // (written 360 deg - h_m, as the note's Table 1 writes 350 deg).
  rings.alpha = {h_m,
                 third - h_m,
                 third + h_m,
                 T(2) * third - h_m,
                 T(2) * third + h_m,
                 T(2 * units::kPi) - h_m};
  for (int k = 0; k < 3; ++k) {
    const T d = offset + third * T(k);
    rings.beta[2 * k] = d - h_f;
    rings.beta[2 * k + 1] = d + h_f;
  }
  rings.delta0 = values[7];
  rings.cm_above_plate = values[8];
  rings.focal_above_cm = values[9];
  return rings;
}

// The values of a design's rings (design_variables order). For the symmetric form the rings must
// have the three-fold pattern above (angles compared modulo 360 deg within kSymmetryTolerance);
// throws std::invalid_argument naming the first joint that breaks it.
inline constexpr double kSymmetryTolerance = 1e-9;  // rad: far below any machining, above rounding

inline std::vector<double> values_from_rings(Parametrization p, const RingParameters<double>& r) {
  std::vector<double> v = {r.motion_radius, r.fixed_radius, r.plate_separation, r.joint_separation};
  if (p == Parametrization::kFree) {
    v.insert(v.end(), r.alpha.begin(), r.alpha.end());
    v.insert(v.end(), r.beta.begin(), r.beta.end());
  } else {
    const double h_m = r.alpha[0];
    const double h_f = (r.beta[1] - r.beta[0]) / 2;
    const double offset = (r.beta[0] + r.beta[1]) / 2;
    v.insert(v.end(), {h_m, h_f, offset});
    v.insert(v.end(), {r.delta0, r.cm_above_plate, r.focal_above_cm});
    const RingParameters<double> back = rings_from_values(p, v);
    const auto same_angle = [](double a, double b) {
      const double turn = 2 * units::kPi;
      const double d = std::remainder(a - b, turn);
      return std::abs(d) <= kSymmetryTolerance;
    };
    for (int i = 0; i < kLegs; ++i) {
      if (!same_angle(back.alpha[i], r.alpha[i]))
        throw std::invalid_argument("motion_ring_angles[" + std::to_string(i + 1) +
                                    "] breaks the three-fold symmetric pattern");
      if (!same_angle(back.beta[i], r.beta[i]))
        throw std::invalid_argument("fixed_ring_angles[" + std::to_string(i + 1) +
                                    "] breaks the three-fold symmetric pattern");
    }
    return v;
  }
  v.insert(v.end(), {r.delta0, r.cm_above_plate, r.focal_above_cm});
  return v;
}

// What a value vector is laid over: the parametrization and, for the joint forms, the design's
// geometry (and pair turn) the values replace parts of.
struct DesignBasis {
  Parametrization parametrization = Parametrization::kSymmetric;
  JointBasis joints;
};

// The basis of a design; throws std::invalid_argument when the design does not fit the form (a
// ring form without rings, a symmetric form of an asymmetric design).
inline DesignBasis design_basis(Parametrization p, const Design& design) {
  if (!joint_form(p)) {
    if (!design.rings)
      throw std::invalid_argument(
          "the ring parametrizations need a ring design (geometry.type: rings)");
    return {p, {}};
  }
  return {p, joint_basis(design, p == Parametrization::kSymmetricJoints)};
}

// The values of a design (design_variables order), for a design that fits (design_basis).
inline std::vector<double> values_of_design(Parametrization p, const Design& design) {
  if (joint_form(p)) return joint_values(design, p == Parametrization::kSymmetricJoints);
  if (!design.rings)
    throw std::invalid_argument(
        "the ring parametrizations need a ring design (geometry.type: rings)");
  return values_from_rings(p, *design.rings);
}

// The geometry at the values.
template <typename T>
Geometry<T> design_geometry(const DesignBasis& basis, const std::vector<T>& values) {
  if (joint_form(basis.parametrization))
    return joint_geometry(basis.joints, basis.parametrization == Parametrization::kSymmetricJoints,
                          values);
  return ring_geometry(rings_from_values(basis.parametrization, values));
}

// The design at the values: the ring forms set its rings, the joint forms only its geometry.
inline Design design_at(const DesignBasis& basis, Design design,
                        const std::vector<double>& values) {
  if (joint_form(basis.parametrization)) {
    design.rings.reset();
  } else {
    design.rings = rings_from_values(basis.parametrization, values);
  }
  design.geometry = design_geometry(basis, values);
  return design;
}

}  // namespace hexapod
