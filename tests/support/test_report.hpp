// A helper for the core tests: report a measured number (a worst error) both as a GoogleTest
// property (in --gtest_output=xml) and as a line in the test output.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

namespace hexapod::support {

inline void report_measurement(const std::string& name, double value, const std::string& unit) {
  std::ostringstream text;
  text.precision(3);
  text << std::scientific << value;
  ::testing::Test::RecordProperty(name, text.str() + " " + unit);
  std::cout << "[ measured ] " << name << " = " << text.str() << " " << unit << std::endl;
}

}  // namespace hexapod::support
