// The entries of src/hexapod/design/term_families.hpp: one per group, in TermGroup order, one per
// metric (under the metric's name) and per constraint family; bounds exactly for the families;
// term_setup names what is missing as the entry says; every piece of every group has a label, and
// every constraint piece bounds that are an interval.
#include "hexapod/design/term_families.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/design/design_terms.hpp"
#include "hexapod/design/term_family.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/requirements_loader.hpp"

namespace hexapod::term_families_test {
namespace {

const std::string kSource = HEXAPOD_SOURCE_DIR;

struct Fixture {
  Design design = io::load_design_file(kSource + "/configs/decam-configuration-2.yaml");
  Requirements requirements =
      io::load_requirements_file(kSource + "/configs/requirements/decam-rfi.yaml");
};

// Every metric and every constraint family but `left_out` (deflection and correction need the
// requirement set's one deflection block uncorrected and corrected).
ProblemSpec everything(ConstraintFamily left_out) {
  ProblemSpec spec;
  for (const MetricInfo& info : metric_infos()) spec.objective.terms.push_back({info.metric, 1});
  for (const TermFamily<double>& family : term_families<double>())
    if (family.constraint && *family.constraint != left_out)
      spec.constraints.push_back(*family.constraint);
  return spec;
}

TEST(TermFamilies, OneEntryPerGroupMetricAndConstraintFamily) {
  std::set<std::string> family_names;
  int metrics = 0, constraints = 0;
  for (int g = 0; g < kTermGroups; ++g) {
    const TermFamily<double>& family = term_families<double>()[g];
    EXPECT_EQ(static_cast<int>(family.group), g);
    EXPECT_NE(family.metric.has_value(), family.constraint.has_value()) << family.name;
    EXPECT_EQ(family.bounds != nullptr, family.constraint.has_value()) << family.name;
    EXPECT_NE(family.fill, nullptr);
    EXPECT_NE(family.label, nullptr);
    EXPECT_NE(family.evaluate, nullptr);
    if (family.metric) {
      ++metrics;
      const PartKind parts = metric_parts(family.metric->kind);
      EXPECT_EQ(family.part_of != nullptr, parts != PartKind::kNone) << family.name;
      if (parts == PartKind::kNone) {
        EXPECT_EQ(family.name, metric_info(*family.metric).name);
      } else {  // "h_per_S_L" of h_per_S_L.x, ...
        const Metric first{family.metric->kind, 0};
        EXPECT_EQ(std::string(family.name) + "." + part_suffix(parts, 0), metric_info(first).name);
      }
      EXPECT_EQ(metric_group(*family.metric), family.group);
    } else {
      EXPECT_EQ(family.part_of != nullptr, family_parts(*family.constraint) != PartKind::kNone)
          << family.name;
      ++constraints;
      EXPECT_TRUE(family_names.insert(family.name).second) << family.name;
      EXPECT_EQ(family_group(*family.constraint), family.group);
      EXPECT_STREQ(constraint_family_name(*family.constraint), family.name);
    }
  }
  std::set<int> kinds;  // the parameterised metrics have one entry per kind, not per part
  for (const MetricInfo& info : metric_infos()) kinds.insert(static_cast<int>(info.metric.kind));
  EXPECT_EQ(metrics, static_cast<int>(kinds.size()));
  EXPECT_EQ(constraints, static_cast<int>(ConstraintFamily::kFocusMove) + 1);
}

TEST(TermFamilies, TheSetupNamesTheFirstMissingDatumOfAnEntry) {
  Fixture f;
  f.requirements.stroke.reset();
  ProblemSpec spec;
  spec.objective.terms = {{Metric::kMaxForcePerWeight, 1}};
  spec.constraints = {ConstraintFamily::kStroke};
  try {
    term_setup(spec, f.design, f.requirements);
    FAIL() << "no DesignError";
  } catch (const DesignError& e) {
    EXPECT_STREQ(e.what(), "the stroke constraint needs stroke");
  }
  f.design.legs.reset();
  spec.constraints.clear();
  spec.objective.terms = {{Metric::kFirstMode, 1}};
  try {
    term_setup(spec, f.design, f.requirements);
    FAIL() << "no DesignError";
  } catch (const DesignError& e) {
    EXPECT_STREQ(e.what(), "the metric first_mode needs legs");
  }
}

void expect_labels_and_intervals(const ProblemSpec& spec, const Fixture& f,
                                 const std::string& what) {
  const TermSetup s = term_setup(spec, f.design, f.requirements);
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(
      s, values_from_rings(Parametrization::kSymmetric, *f.design.rings), &pieces));
  for (const TermFamily<double>& family : term_families<double>()) {
    if (!s.wanted[static_cast<int>(family.group)]) continue;
    const std::vector<double>& values = pieces[family.group];
    EXPECT_FALSE(values.empty()) << what << ": " << family.name;
    std::set<std::string> labels;
    for (int q = 0; q < static_cast<int>(values.size()); ++q) {
      EXPECT_TRUE(labels.insert(family.label(s, q)).second)
          << what << ": " << family.name << " piece " << q << " " << family.label(s, q);
      if (!family.bounds) continue;
      const PieceBounds b = family.bounds(s, q);
      EXPECT_LT(b.lower, b.upper) << what << ": " << family.name << " piece " << q;
    }
  }
}

TEST(TermFamilies, EveryPieceHasALabelAndEveryConstraintPieceAnInterval) {
  Fixture f;  // the DECam deflection is corrected
  ProblemSpec spec = everything(ConstraintFamily::kDeflection);
  expect_labels_and_intervals(spec, f, "lateral");
  spec.deflection.axes = DeflectionAxes::kTilt;
  expect_labels_and_intervals(spec, f, "tilt");
  spec.deflection.axes = DeflectionAxes::kWeighted;
  spec.deflection.weights = {0, 0, 0, 1, 0, 2};
  expect_labels_and_intervals(spec, f, "weighted rotations");
  f.requirements.deflection->corrected = false;
  f.requirements.deflection->limit = {100e-6, 100e-6, std::nullopt, 10e-6, 10e-6, std::nullopt};
  expect_labels_and_intervals(everything(ConstraintFamily::kCorrection), f, "uncorrected");
}

}  // namespace
}  // namespace hexapod::term_families_test
