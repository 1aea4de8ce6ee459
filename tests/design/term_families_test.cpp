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

ProblemSpec everything() {
  ProblemSpec spec;
  for (const MetricInfo& info : metric_infos()) spec.objective.terms.push_back({info.metric, 1});
  for (const TermFamily<double>& family : term_families<double>())
    if (family.constraint) spec.constraints.push_back(*family.constraint);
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
      EXPECT_STREQ(family.name, metric_info(*family.metric).name);
      EXPECT_EQ(metric_group(*family.metric), family.group);
    } else {
      ++constraints;
      EXPECT_TRUE(family_names.insert(family.name).second) << family.name;
      EXPECT_EQ(family_group(*family.constraint), family.group);
      EXPECT_STREQ(constraint_family_name(*family.constraint), family.name);
    }
  }
  EXPECT_EQ(metrics, static_cast<int>(metric_infos().size()));
  EXPECT_EQ(constraints, static_cast<int>(ConstraintFamily::kFirstMode) + 1);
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

TEST(TermFamilies, EveryPieceHasALabelAndEveryConstraintPieceAnInterval) {
  const Fixture f;
  const TermSetup s = term_setup(everything(), f.design, f.requirements);
  TermPieces<double> pieces;
  ASSERT_TRUE(evaluate_terms<double>(
      s, values_from_rings(Parametrization::kSymmetric, *f.design.rings), &pieces));
  for (const TermFamily<double>& family : term_families<double>()) {
    const std::vector<double>& values = pieces[family.group];
    EXPECT_FALSE(values.empty()) << family.name;
    std::set<std::string> labels;
    for (int q = 0; q < static_cast<int>(values.size()); ++q) {
      EXPECT_TRUE(labels.insert(family.label(s, q)).second) << family.name << " piece " << q;
      if (!family.bounds) continue;
      const PieceBounds b = family.bounds(s, q);
      EXPECT_LT(b.lower, b.upper) << family.name << " piece " << q;
    }
  }
}

}  // namespace
}  // namespace hexapod::term_families_test
