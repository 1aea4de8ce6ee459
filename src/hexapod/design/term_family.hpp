// One entry per group of pieces (a metric's or a constraint family's): everything the optimizer
// and the problem loader need to know about it. The entries are in term_families.hpp; a new
// constraint family is one entry there, its evaluation function (term_pieces.hpp) and its
// enumerators (TermGroup, ConstraintFamily).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"
#include "hexapod/design/problem_spec.hpp"
#include "hexapod/design/term_data.hpp"
#include "hexapod/design/term_setup.hpp"

namespace hexapod {

template <typename T>
class PoseTerms;

// The poses at which a group has pieces.
enum class TermPoses { kEvery, kNominal, kAwayFromNominal };

inline bool has_pieces_at(TermPoses poses, bool nominal_pose) {
  return poses == TermPoses::kEvery || (poses == TermPoses::kNominal) == nominal_pose;
}

// A constraint piece's bounds (after the scaling the piece has, design_terms.hpp).
struct PieceBounds {
  double lower, upper;
};

template <typename T>
struct TermFamily {
  TermGroup group;
  const char* name;  // the metric's or the constraint family's name in files, as in labels
  std::optional<Metric> metric = std::nullopt;                // the metric whose worst piece it is,
  std::optional<ConstraintFamily> constraint = std::nullopt;  // or the constraint family it is
  std::vector<TermDatum> needs;  // from the design and the requirements, in order
  TermPoses poses;
  // Copies what the group needs into the setup (called once its needs are given).
  void (*fill)(const Design&, const Requirements&, TermSetup*);
  // The bounds of piece q of a constraint family (null for a metric: the problem bounds those).
  PieceBounds (*bounds)(const TermSetup&, int q);
  // What piece q is about, as in "allowed_step[theta_x, corner 3]": "theta_x, corner 3".
  std::string (*label)(const TermSetup&, int q);
  // Appends the group's pieces at one pose; false where the model is undefined there.
  bool (*evaluate)(PoseTerms<T>&, std::vector<T>*);
  // The part (an axis 0..5 or a mode 0..5) piece q is about, for a group whose metric or family
  // can be taken for one part ("h_per_S_L.theta_x", "resolution.z"); null otherwise.
  int (*part_of)(const TermSetup&, int q) = nullptr;
};

// Every entry, in TermGroup order. The evaluation differs with the scalar, nothing else does:
// instantiated for double in design_terms.cpp, for Jets in design_terms_jet.cpp.
template <typename T>
const std::array<TermFamily<T>, kTermGroups>& term_families();

const TermFamily<double>& term_family(TermGroup g);
const TermFamily<double>& term_family(Metric m);
const TermFamily<double>& term_family(ConstraintFamily f);

// The group a metric is the worst piece of; a constraint family's group.
TermGroup metric_group(Metric m);
TermGroup family_group(ConstraintFamily f);

// The indices of a group's `count` pieces that belong to `part` (all of them for kWhole).
std::vector<int> part_pieces(const TermFamily<double>& family, const TermSetup& s, int count,
                             int part);

// Who needs the data, in messages: "the metric allowed_step", "the load constraint".
std::string term_user(const TermFamily<double>& family);
// The first of the family's needs that the design and the requirements do not give.
std::optional<TermDatum> first_missing(const TermFamily<double>& family, const Design& design,
                                       const Requirements& requirements);

}  // namespace hexapod
