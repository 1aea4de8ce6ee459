// docs/reproduction.md, "Whole actuator steps" (note Section 4): the note's example, dx = 10 um
// at the motion plate of configuration 1 changing the legs by 2.64 .. 2.64 um, i.e. 3, -7, 4, 4,
// -7, 3 steps of 1 um (configuration 2 does not give it; the reference point cannot matter)
// and the pose error the rounded move leaves (analysis/whole_steps.hpp) beside its first order;
// then many random moves rounded to whole steps, their rms pose error per axis against the first
// order sigma_a = sqrt(sum_j D_aj^2) S_L / sqrt(12) (analysis/step_rounding_statistics.hpp), in
// expected standard errors. Markdown, before the width fitting of io/reproduction.cpp.
#pragma once

#include <string>

namespace hexapod::io {

std::string whole_steps_markdown();

}  // namespace hexapod::io
