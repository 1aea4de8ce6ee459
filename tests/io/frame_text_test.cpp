// Tests of io/frame_text.hpp: a frame reads from six quantities with units as R = Rx Ry Rz and t,
// writes in mm and deg that read back, and a bad one says which value is wrong.
#include "hexapod/io/frame_text.hpp"

#include <gtest/gtest.h>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::io::frame_text_test {
namespace {

// 15 significant digits of mm and deg, and the rotation rebuilt from them: ~1e-15 relative.
constexpr double kRoundTrip = 1e-12;  // m and rad

TEST(FrameText, ReadsSixQuantities) {
  const Pose<double> p = parse_frame("12 mm, -5 mm, 30mm, 0.2 deg, -0.1 deg, 1800 arcsec");
  EXPECT_NEAR(p.translation.x(), 12e-3, 1e-18);
  EXPECT_NEAR(p.translation.y(), -5e-3, 1e-18);
  EXPECT_NEAR(p.translation.z(), 30e-3, 1e-18);
  const Mat3<double> r = tip_tilt_twist(0.2 * units::kDeg, -0.1 * units::kDeg, 0.5 * units::kDeg);
  EXPECT_LT((p.rotation - r).norm(), 1e-15);
}

TEST(FrameText, WritesWhatItReads) {
  const Pose<double> p{tip_tilt_twist(0.3, -0.2, 2.5), Vec3<double>(2.0, -0.51234567, 1e-4)};
  const std::string text = frame_text(p);
  EXPECT_EQ(text.rfind("2000 mm, -512.34567 mm, 0.1 mm, ", 0), 0u) << text;
  const Pose<double> back = parse_frame(text);
  EXPECT_LT((back.translation - p.translation).norm(), kRoundTrip);
  EXPECT_LT((back.rotation - p.rotation).norm(), kRoundTrip);
  EXPECT_EQ(frame_text(Pose<double>()), "0 mm, 0 mm, 0 mm, 0 deg, 0 deg, 0 deg");
}

TEST(FrameText, SaysWhichValueIsWrong) {
  const auto error = [](const char* text) {
    try {
      parse_frame(text);
    } catch (const QuantityError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("1 mm, 2 mm, 3 mm").find("expected six comma-separated values"),
            std::string::npos);
  EXPECT_EQ(error("1 mm, 2 mm, 3 deg, 0 deg, 0 deg, 0 deg").rfind("z: unit 'deg' is an angle", 0),
            0u)
      << error("1 mm, 2 mm, 3 deg, 0 deg, 0 deg, 0 deg");
  EXPECT_EQ(error("1 mm, 2 mm, 3 mm, 0 deg, 0, 0 deg").rfind("ry: missing unit", 0), 0u);
}

}  // namespace
}  // namespace hexapod::io::frame_text_test
