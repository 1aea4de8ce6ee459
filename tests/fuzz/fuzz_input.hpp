// What the libFuzzer targets share: an input the loaders reject must be rejected the
// documented way, by io::InputError or DesignError (exit status 2 in the CLI); anything else
// escaping (another exception, a crash, a sanitizer report) is a defect the fuzzer reports.
// The text loaders the targets call apply the bounded reader's text checks (io::input_text:
// the size cap, binary data, line ends) first, as they do to a file's text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/io/input_error.hpp"

namespace hexapod::fuzz {

template <typename Load>
int accept_or_reject(const std::uint8_t* data, std::size_t size, Load load) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    load(text);
  } catch (const io::InputError&) {
  } catch (const DesignError&) {
  }
  return 0;
}

}  // namespace hexapod::fuzz
