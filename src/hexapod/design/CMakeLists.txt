# design: the design vector, the constraint families and terms (one entry per family,
# term_families.hpp), the design NLP and the optimize flow. The terms are templates on the scalar,
# differentiated with ceres::Jet (header-only) in one translation unit, design_terms_jet.cpp.
hexapod_layer(
  design
  SOURCES design_nlp.cpp
          design_terms.cpp
          design_terms_jet.cpp
          optimization.cpp
          problem_spec.cpp
          term_data.cpp
          term_family.cpp
          term_labels.cpp
          term_setup.cpp
  PUBLIC hexapod::analysis hexapod::solvers
  PRIVATE Ceres::ceres)
