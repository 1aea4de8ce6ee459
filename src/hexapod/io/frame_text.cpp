#include "hexapod/io/frame_text.hpp"

#include <vector>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::io {

Pose<double> parse_frame(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    parts.push_back(text.substr(at, comma - at));
    if (comma == text.size()) break;
    at = comma + 1;
  }
  if (parts.size() != 6)
    throw QuantityError(
        "expected six comma-separated values \"x, y, z, rx, ry, rz\" (three "
        "lengths and three angles, e.g. \"12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 "
        "deg, 0.5 deg\"), got " +
        std::to_string(parts.size()));
  static constexpr const char* kNames[] = {"x", "y", "z", "rx", "ry", "rz"};
  double v[6];
  for (int k = 0; k < 6; ++k) {
    try {
      v[k] = parse_quantity(parts[k], k < 3 ? Dimension::kLength : Dimension::kAngle);
    } catch (const QuantityError& e) {
      throw QuantityError(std::string(kNames[k]) + ": " + e.what());
    }
  }
  return {tip_tilt_twist(v[3], v[4], v[5]), Vec3<double>(v[0], v[1], v[2])};
}

std::string frame_text(const Pose<double>& pose) {
  constexpr int kDigits = 15;
  const Vec3<double> angles = tip_tilt_twist_angles(pose.rotation);
  std::string text;
  for (int k = 0; k < 3; ++k)
    text += significant(pose.translation[k] / units::kMm, kDigits) + " mm, ";
  for (int k = 0; k < 3; ++k)
    text += significant(angles[k] / units::kDeg, kDigits) + (k < 2 ? " deg, " : " deg");
  return text;
}

}  // namespace hexapod::io
