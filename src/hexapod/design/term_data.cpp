#include "hexapod/design/term_data.hpp"

#include <stdexcept>

namespace hexapod {

const char* term_datum_name(TermDatum d) {
  switch (d) {
    case TermDatum::kTolerances:
      return "tolerances";
    case TermDatum::kActuatorStep:
      return "actuator.step";
    case TermDatum::kLoadRating:
      return "actuator.load_rating";
    case TermDatum::kRangeOfMotion:
      return "range_of_motion";
    case TermDatum::kStroke:
      return "stroke";
    case TermDatum::kJointCone:
      return "joint_cone";
    case TermDatum::kClearance:
      return "clearance";
    case TermDatum::kConditioning:
      return "conditioning";
    case TermDatum::kFirstMode:
      return "first_mode";
    case TermDatum::kUncorrectedDeflection:
      return "deflection (without corrected: true; a corrected one is the correction constraint)";
    case TermDatum::kCorrectedDeflection:
      return "deflection with corrected: true (an uncorrected one is the deflection constraint)";
    case TermDatum::kFocusMove:
      return "focus_move";
    case TermDatum::kPayloadMass:
      return "payload.mass";
    case TermDatum::kPayloadInertia:
      return "payload.inertia (or payload.cylinder)";
    case TermDatum::kLegs:
      return "legs";
  }
  throw std::logic_error("term_datum_name: unknown datum");
}

bool in_design(TermDatum d) {
  return d == TermDatum::kPayloadMass || d == TermDatum::kPayloadInertia || d == TermDatum::kLegs;
}

bool is_given(TermDatum d, const Design& design, const Requirements& r) {
  switch (d) {
    case TermDatum::kTolerances:
      return r.tolerances.has_value();
    case TermDatum::kActuatorStep:
      return r.actuator && r.actuator->step;
    case TermDatum::kLoadRating:
      return r.actuator && r.actuator->load_rating;
    case TermDatum::kRangeOfMotion:
      return r.range_of_motion.has_value();
    case TermDatum::kStroke:
      return r.stroke.has_value();
    case TermDatum::kJointCone:
      return r.joint_cone.has_value();
    case TermDatum::kClearance:
      return r.clearance.has_value();
    case TermDatum::kConditioning:
      return r.conditioning.has_value();
    case TermDatum::kFirstMode:
      return r.first_mode.has_value();
    case TermDatum::kUncorrectedDeflection:
      return r.deflection && !r.deflection->corrected;
    case TermDatum::kCorrectedDeflection:
      return r.deflection && r.deflection->corrected;
    case TermDatum::kFocusMove:
      return r.focus_move.has_value();
    case TermDatum::kPayloadMass:
      return design.payload.mass.has_value();
    case TermDatum::kPayloadInertia:
      return design.payload.inertia_cm.has_value() || design.payload.cylinder.has_value();
    case TermDatum::kLegs:
      return design.legs.has_value();
  }
  throw std::logic_error("is_given: unknown datum");
}

}  // namespace hexapod
