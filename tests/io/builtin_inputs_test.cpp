// Tests of io/builtin_inputs.hpp: the built-in default design and requirement set are the shipped
// files byte for byte, named by their paths, and both load.
#include "hexapod/io/builtin_inputs.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/requirements_loader.hpp"

namespace hexapod::io::builtin_inputs_test {
namespace {

const std::string kSourceDir = HEXAPOD_SOURCE_DIR;

std::string file_bytes(const std::string& relative) {
  std::ifstream in(kSourceDir + "/" + relative, std::ios::binary);
  EXPECT_TRUE(in.good()) << relative;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(BuiltinInputs, NamesAreTheShippedPaths) {
  EXPECT_EQ(std::string(kDefaultDesignName), "configs/decam-configuration-2.yaml");
  EXPECT_EQ(std::string(kDefaultRequirementsName), "configs/requirements/decam-rfi.yaml");
}

TEST(BuiltinInputs, DefaultDesignIsTheShippedFileByteForByte) {
  const std::string shipped = file_bytes(kDefaultDesignName);
  ASSERT_FALSE(shipped.empty());
  EXPECT_EQ(std::string(kDefaultDesignText), shipped);
}

TEST(BuiltinInputs, DefaultRequirementsAreTheShippedFileByteForByte) {
  const std::string shipped = file_bytes(kDefaultRequirementsName);
  ASSERT_FALSE(shipped.empty());
  EXPECT_EQ(std::string(kDefaultRequirementsText), shipped);
}

TEST(BuiltinInputs, BothLoad) {
  Design design;
  ASSERT_NO_THROW(design = load_design_text(kDefaultDesignText, kDefaultDesignName));
  EXPECT_EQ(design.name, "DECam configuration 2");
  Requirements requirements;
  ASSERT_NO_THROW(requirements =
                      load_requirements_text(kDefaultRequirementsText, kDefaultRequirementsName));
  EXPECT_FALSE(requirements.name.empty());
  EXPECT_TRUE(requirements.tolerances.has_value());
  EXPECT_TRUE(requirements.range_of_motion.has_value());
}

}  // namespace
}  // namespace hexapod::io::builtin_inputs_test
