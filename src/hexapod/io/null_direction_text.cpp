#include "hexapod/io/null_direction_text.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

namespace hexapod::io {
namespace {

// "a_z 0.80": printf's %.2f, the sign of a component kept.
std::string component_text(int parameter, double value) {
  std::ostringstream s;
  s.precision(2);
  s << leg_parameter_name(parameter) << ' ' << std::fixed << value;
  return s.str();
}

std::string combination_text(const NullDirection& d) {
  std::string names, components;
  for (std::size_t k = 0; k < d.components.size(); ++k) {
    const auto& [parameter, value] = d.components[k];
    names += (k == 0 ? "" : k + 1 == d.components.size() ? " and " : ", ");
    names += leg_parameter_name(parameter);
    components += (k == 0 ? "" : ", ") + component_text(parameter, value);
  }
  return names + " cannot be told apart with these poses (direction: " + components + ")";
}

}  // namespace

std::string describe_null_direction(const NullDirection& d) {
  const std::string who = "leg " + std::to_string(d.leg + 1) + ": ";
  switch (d.kind) {
    case NullDirectionKind::kGainUnseen:
      return who +
             "the gain barely changes the model at these poses: the readings are all near zero";
    case NullDirectionKind::kOffsetUnseen:
      return who + "the offset is barely seen by these poses (their weights are tiny)";
    case NullDirectionKind::kJointCoordinate:
      return who + "the joint coordinate " + leg_parameter_name(d.parameter) +
             " barely changes the leg length at any measured pose: the leg is nearly "
             "perpendicular to that axis at every pose";
    case NullDirectionKind::kOffsetAgainstGain:
      return who +
             "the offset and the gain cannot be told apart with these poses: the readings span "
             "too small a range";
    case NullDirectionKind::kOffsetAlongLeg:
      return who +
             "the offset and the position of its joints along the leg cannot be told apart with "
             "these poses (a larger range of motion separates them)";
    case NullDirectionKind::kJointsTogether:
      return who +
             "moving both of its joints by the same amount cannot be seen with these poses "
             "(larger rotations separate them)";
    case NullDirectionKind::kCombination:
      break;
  }
  return who + combination_text(d);
}

std::vector<std::string> undetermined_directions(const std::vector<NullDirection>& directions) {
  std::vector<std::pair<std::string, int>> described;
  for (const NullDirection& direction : directions) {
    const std::string d = describe_null_direction(direction);
    const auto same = std::find_if(described.begin(), described.end(),
                                   [&](const auto& e) { return e.first == d; });
    if (same == described.end())
      described.emplace_back(d, 1);
    else
      ++same->second;
  }
  std::vector<std::string> lines;
  for (const auto& [d, count] : described)
    lines.push_back(count == 1 ? d : d + " (" + std::to_string(count) + " directions)");
  return lines;
}

}  // namespace hexapod::io
