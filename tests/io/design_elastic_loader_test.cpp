// Tests of the design loader's payload, legs and readings sections: values in SI,
// per-leg lists, the stiffness alternatives, the reading offsets and gains, and every bad input
// reported at its file, line, column and key.
#include <gtest/gtest.h>

#include <string>

#include "hexapod/core/units.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/input_error.hpp"

namespace hexapod::io::design_elastic_loader_test {
namespace {

const std::string kGeometry =
    "name: test design\n"
    "geometry:\n"
    "  type: rings\n"
    "  motion_ring_radius: 612.5 mm\n"
    "  fixed_ring_radius: 715.0 mm\n"
    "  plate_separation: 697 mm\n"
    "  joint_plane_separation: 500 mm\n"
    "  motion_ring_angles: [10 deg, 110 deg, 130 deg, 230 deg, 250 deg, 350 deg]\n"
    "  fixed_ring_angles: [50 deg, 70 deg, 170 deg, 190 deg, 290 deg, 310 deg]\n"
    "  cm_above_motion_plate: 100 mm\n"
    "  focal_plane_above_cm: 578 mm\n";  // 11 lines

Design load(const std::string& extra) { return load_design_text(kGeometry + extra, "t.yaml"); }

std::string error_of(const std::string& extra) {
  try {
    load(extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DesignElasticLoader, PayloadAndLegsInSi) {
  const Design d = load(
      "payload:\n  mass: 3000 kg\n  inertia: {xx: 900 kg m^2, yy: 900 kg m^2, zz: 540 kg m^2}\n"
      "legs:\n  modulus: 200 GPa\n  diameter: 1 in\n  joint_stiffness: 500 N/um\n");
  ASSERT_TRUE(d.payload.mass.has_value());
  EXPECT_EQ(*d.payload.mass, 3000.0);
  ASSERT_TRUE(d.payload.inertia_cm.has_value());
  EXPECT_EQ((*d.payload.inertia_cm)(2, 2), 540.0);
  EXPECT_EQ((*d.payload.inertia_cm)(0, 1), 0.0);
  ASSERT_TRUE(d.legs.has_value());
  for (const LegCompliance<double>& leg : *d.legs) {
    EXPECT_EQ(leg.modulus, 200e9);
    EXPECT_NEAR(leg.area, units::kPi * 0.0254 * 0.0254 / 4, 1e-18);
    EXPECT_EQ(leg.axial_stiffness, 0.0);
    EXPECT_NEAR(leg.joint_compliance, 1 / 500e6, 1e-24);
    EXPECT_EQ(leg.actuator_compliance, 0.0);
  }
}

TEST(DesignElasticLoader, PerLegListsAndAxialStiffness) {
  const Design d = load(
      "legs:\n  axial_stiffness: [100 N/um, 110 N/um, 120 N/um, 130 N/um, 140 N/um, 150 N/um]\n"
      "  actuator_stiffness: 300 N/um\n");
  ASSERT_TRUE(d.legs.has_value());
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ((*d.legs)[i].axial_stiffness, (100 + 10 * i) * 1e6);
    EXPECT_NEAR((*d.legs)[i].actuator_compliance, 1 / 300e6, 1e-24);
  }
}

TEST(DesignElasticLoader, CylinderEstimateKeepsTheSize) {
  const Design d = load("payload:\n  mass: 100 kg\n  cylinder: {diameter: 1.2 m, length: 1.5 m}\n");
  ASSERT_TRUE(d.payload.cylinder.has_value());
  EXPECT_EQ((*d.payload.cylinder)[0], 0.6);
  EXPECT_EQ((*d.payload.cylinder)[1], 1.5);
  EXPECT_FALSE(d.payload.inertia_cm.has_value());
}

TEST(DesignElasticLoader, WithoutTheSectionsNothingIsSet) {
  const Design d = load("");
  EXPECT_FALSE(d.payload.mass.has_value());
  EXPECT_FALSE(d.legs.has_value());
}

TEST(DesignElasticLoaderErrors, MassWithoutUnit) {
  const std::string m = error_of("payload:\n  mass: 3000\n");
  EXPECT_NE(m.find("t.yaml:13:9: payload.mass: missing unit"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, NegativeMass) {
  const std::string m = error_of("payload:\n  mass: -3 kg\n");
  EXPECT_NE(m.find("payload.mass: must be positive"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, InertiaNeedsTheMass) {
  const std::string m = error_of("payload:\n  cylinder: {diameter: 1 m, length: 1 m}\n");
  EXPECT_NE(m.find("t.yaml:12:1: payload: missing required key 'mass'"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, InertiaAndCylinderTogether) {
  const std::string m = error_of(
      "payload:\n  mass: 1 kg\n  inertia: {xx: 1 kg m^2, yy: 1 kg m^2, zz: 1 kg m^2}\n"
      "  cylinder: {diameter: 1 m, length: 1 m}\n");
  EXPECT_NE(m.find("payload.cylinder: give either the inertia or a cylinder"), std::string::npos)
      << m;
}

TEST(DesignElasticLoaderErrors, InertiaNotPositiveDefinite) {
  const std::string m = error_of(
      "payload:\n  mass: 1 kg\n  inertia: {xx: 1 kg m^2, yy: 1 kg m^2, zz: 1 kg m^2, xy: 5 kg "
      "m^2}\n");
  EXPECT_NE(m.find("payload.inertia: is not positive definite"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, WrongUnitForStiffness) {
  const std::string m = error_of("legs:\n  axial_stiffness: 100 GPa\n");
  EXPECT_NE(m.find("t.yaml:13:20: legs.axial_stiffness: unit 'GPa' is a pressure, not a stiffness"),
            std::string::npos)
      << m;
}

TEST(DesignElasticLoaderErrors, BothStiffnessAndModulus) {
  const std::string m =
      error_of("legs:\n  modulus: 200 GPa\n  diameter: 1 in\n  axial_stiffness: 100 N/um\n");
  EXPECT_NE(m.find("legs.modulus: give either axial_stiffness or the modulus"), std::string::npos)
      << m;
}

TEST(DesignElasticLoaderErrors, ModulusWithoutSection) {
  const std::string m = error_of("legs:\n  modulus: 200 GPa\n");
  EXPECT_NE(m.find("legs: missing required key 'diameter' (or area)"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, FiveLegValues) {
  const std::string m =
      error_of("legs:\n  axial_stiffness: [1 N/um, 1 N/um, 1 N/um, 1 N/um, 1 N/um]\n");
  EXPECT_NE(m.find("legs.axial_stiffness: expected 6"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, UnknownLegKey) {
  const std::string m = error_of("legs:\n  modulus: 200 GPa\n  diamter: 1 in\n");
  EXPECT_NE(m.find("legs.diamter: unknown key, did you mean 'diameter'?"), std::string::npos) << m;
}

TEST(DesignElasticLoaderErrors, OverrideOfTheMass) {
  try {
    load_design_text(kGeometry + "payload:\n  mass: 3000 kg\n", "t.yaml",
                     {parse_override("payload.mass=3000")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set payload.mass=3000: missing unit"),
              std::string::npos)
        << e.what();
  }
}

TEST(DesignReadingsLoader, DefaultsAreLengthsAsRead) {
  const Design d = load("");
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(d.readings.offset[i], 0);
    EXPECT_EQ(d.readings.gain[i], 1);
  }
}

TEST(DesignReadingsLoader, OffsetsAndGainsOneOrSix) {
  const Design d =
      load("readings:\n  offset: [0.5 mm, -0.25 mm, 0 mm, 1 um, 2 mm, -3 mm]\n  gain: 1.0002\n");
  EXPECT_DOUBLE_EQ(d.readings.offset[0], 0.5e-3);
  EXPECT_DOUBLE_EQ(d.readings.offset[1], -0.25e-3);
  EXPECT_DOUBLE_EQ(d.readings.offset[3], 1e-6);
  EXPECT_DOUBLE_EQ(d.readings.offset[5], -3e-3);
  for (int i = 0; i < kLegs; ++i) EXPECT_DOUBLE_EQ(d.readings.gain[i], 1.0002);
}

TEST(DesignReadingsLoader, ReadingsInRevolutionsTakeGainsInALengthPerRevolution) {
  const Design d = load(
      "readings:\n  unit: rev\n  offset: 650 mm\n"
      "  gain: [75.69 mm/rev, 75.7 mm/rev, 0.07568 m/rev, 75690 um/rev, 75.69 mm/rev, 76 "
      "mm/rev]\n");
  EXPECT_EQ(d.readings.unit, ReadingUnit::kRevolution);
  EXPECT_DOUBLE_EQ(d.readings.offset[0], 0.65);
  EXPECT_DOUBLE_EQ(d.readings.gain[0], 75.69e-3);
  EXPECT_DOUBLE_EQ(d.readings.gain[2], 75.68e-3);
  EXPECT_DOUBLE_EQ(d.readings.gain[3], 75.69e-3);
}

TEST(DesignReadingsLoader, ReadingsInCountsTakeGainsInALengthPerCount) {
  const Design d = load("readings:\n  unit: count\n  gain: 50 nm/count\n");
  EXPECT_EQ(d.readings.unit, ReadingUnit::kCount);
  for (int i = 0; i < kLegs; ++i) EXPECT_DOUBLE_EQ(d.readings.gain[i], 50e-9);
}

TEST(DesignReadingsLoader, LengthReadingsKeepTheUnitTheyWereGivenIn) {
  EXPECT_EQ(load("").readings.length_unit_m, units::kMm) << "default mm";
  const Design um = load("readings:\n  unit: um\n  gain: 100 ppm\n");
  EXPECT_EQ(um.readings.unit, ReadingUnit::kLength);
  EXPECT_EQ(um.readings.length_unit_m, units::kUm);
  EXPECT_DOUBLE_EQ(um.readings.gain[0], 1e-4) << "a gain is a bare number, or a ratio";
  EXPECT_EQ(load("readings:\n  unit: mm\n").readings.unit, ReadingUnit::kLength);
}

TEST(DesignReadingsLoaderErrors, AGainOfTheWrongKindForTheUnitNamesTheUnit) {
  const std::string per_rev = error_of("readings:\n  gain: 75.69 mm/rev\n");
  EXPECT_NE(per_rev.find("t.yaml:13:9: readings.gain: unit 'mm/rev' is a length per revolution, "
                         "not a bare number"),
            std::string::npos)
      << per_rev;
  EXPECT_NE(per_rev.find("(readings.unit is mm: the readings are lengths)"), std::string::npos)
      << per_rev;
  const std::string bare = error_of("readings:\n  unit: rev\n  gain: 1.2\n");
  EXPECT_NE(bare.find("t.yaml:14:9: readings.gain: missing unit: expected a length per revolution"),
            std::string::npos)
      << bare;
  EXPECT_NE(bare.find("(readings.unit is rev: the readings are revolutions)"), std::string::npos)
      << bare;
  const std::string count = error_of(
      "readings:\n  unit: rev\n  gain: [1 mm/rev, 1 mm/rev, 50 nm/count, 1 mm/rev, "
      "1 mm/rev, 1 mm/rev]\n");
  EXPECT_NE(count.find("readings.gain[3]: unit 'nm/count' is a length per count, not a length per "
                       "revolution"),
            std::string::npos)
      << count;
  const std::string missing = error_of("readings:\n  unit: count\n  offset: 1 mm\n");
  EXPECT_NE(missing.find("t.yaml:12:1: readings: missing required key 'gain': readings in count "
                         "need their gain, a length per count such as '50 nm/count'"),
            std::string::npos)
      << missing;
  const std::string unit = error_of("readings:\n  unit: inch\n");
  EXPECT_NE(unit.find("t.yaml:13:9: readings.unit: unknown reading unit 'inch' (units: mm, m, um, "
                      "rev, count)"),
            std::string::npos)
      << unit;
  const std::string negative = error_of("readings:\n  unit: rev\n  gain: -2 mm/rev\n");
  EXPECT_NE(negative.find("readings.gain: must be positive"), std::string::npos) << negative;
}

TEST(DesignReadingsLoaderErrors, EachMistakeAtItsPlace) {
  const std::string unit = error_of("readings:\n  offset: 0.5\n");
  EXPECT_NE(unit.find("t.yaml:13:11: readings.offset: missing unit"), std::string::npos) << unit;
  const std::string gain = error_of("readings:\n  gain: -1\n");
  EXPECT_NE(gain.find("readings.gain: must be positive"), std::string::npos) << gain;
  const std::string count = error_of("readings:\n  offset: [1 mm, 2 mm]\n");
  EXPECT_NE(count.find("readings.offset"), std::string::npos) << count;
  const std::string key = error_of("readings:\n  ofset: 1 mm\n");
  EXPECT_NE(key.find("did you mean 'offset'"), std::string::npos) << key;
}

}  // namespace
}  // namespace hexapod::io::design_elastic_loader_test
