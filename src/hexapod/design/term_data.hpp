// The data a metric or a constraint family needs: a block (or key) of the requirement set or a
// value of the design, named as the files write it.
#pragma once

#include "hexapod/analysis/requirements.hpp"
#include "hexapod/core/design.hpp"

namespace hexapod {

enum class TermDatum {
  // The requirement set.
  kTolerances,
  kActuatorStep,
  kLoadRating,
  kRangeOfMotion,
  kStroke,
  kJointCone,
  kClearance,
  kConditioning,
  kFirstMode,
  kUncorrectedDeflection,
  kCorrectedDeflection,
  kFocusMove,
  // The design.
  kPayloadMass,
  kPayloadInertia,
  kLegs,
};

// "actuator.step", "payload.inertia (or payload.cylinder)".
const char* term_datum_name(TermDatum d);
// A value of the design, not of the requirement set.
bool in_design(TermDatum d);
bool is_given(TermDatum d, const Design& design, const Requirements& requirements);

}  // namespace hexapod
