// The last evaluation of an Nlp and the point it was made at, for back ends whose solver asks for
// f, grad f, g and the Jacobian in separate calls at the same x (Ipopt) or for f and g separately
// (NLopt): an evaluation is made again only at a new x, or when derivatives are asked for and the
// cached one has none. Each evaluation it makes adds one to *evaluations.
#pragma once

#include <algorithm>
#include <vector>

#include "hexapod/solvers/nlp.hpp"

namespace hexapod {

class EvaluationCache {
 public:
  EvaluationCache(const Nlp& nlp, int* evaluations) : nlp_(nlp), evaluations_(evaluations) {}

  // The Nlp at x (nlp.variables() values), with derivatives when asked; null where the Nlp is
  // undefined.
  const NlpEvaluation* at(const double* x, bool derivatives) {
    const int n = nlp_.variables();
    const bool same_x = cached_ && std::equal(x, x + n, x_.begin());
    if (!same_x || (derivatives && !derivatives_)) {
      x_.assign(x, x + n);
      cached_ = true;
      derivatives_ = derivatives;
      ++*evaluations_;
      defined_ = nlp_.evaluate(x, derivatives, &evaluation_);
    }
    return defined_ ? &evaluation_ : nullptr;
  }

 private:
  const Nlp& nlp_;
  bool cached_ = false;  // x_ and the fields below hold an evaluation
  std::vector<double> x_;
  bool derivatives_ = false;
  bool defined_ = false;
  NlpEvaluation evaluation_;
  int* evaluations_;
};

}  // namespace hexapod
