// The maximum of a smooth function with one peak on an interval [lo, hi], by golden-section
// search: each step keeps the 0.618 of the interval that holds the peak, so 60 steps shrink it by
// 0.618^60 ~ 3e-13. Returns the midpoint of the last interval and f there. The caller brackets the
// peak (by sampling, as deflection_worst.hpp and load_worst.hpp do).
#pragma once

#include <cmath>

namespace hexapod {

struct IntervalPeak {
  double x;
  double value;
};

template <typename F>
IntervalPeak golden_section_max(const F& f, double lo, double hi, int steps = 60) {
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double p = hi - ratio * (hi - lo), q = lo + ratio * (hi - lo);
  double fp = f(p), fq = f(q);
  for (int k = 0; k < steps; ++k) {
    if (fp < fq) {
      lo = p, p = q, fp = fq;
      q = lo + ratio * (hi - lo), fq = f(q);
    } else {
      hi = q, q = p, fq = fp;
      p = hi - ratio * (hi - lo), fp = f(p);
    }
  }
  const double x = (lo + hi) / 2;
  return {x, f(x)};
}

}  // namespace hexapod
