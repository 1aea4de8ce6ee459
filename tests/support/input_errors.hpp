// The message of the io::InputError a call throws, for the loader and reader tests; a call that
// throws none is a test failure (and gives "").
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "hexapod/io/input_error.hpp"

namespace hexapod::support {

template <typename F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

}  // namespace hexapod::support
