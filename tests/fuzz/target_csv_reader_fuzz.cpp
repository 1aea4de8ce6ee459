// libFuzzer target: any text through the laser-tracker target CSV reader (io/target_csv.hpp).
#include "fuzz_input.hpp"
#include "hexapod/io/target_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexapod::fuzz::accept_or_reject(
      data, size, [](const std::string& text) { hexapod::io::read_target_text(text, "fuzz.csv"); });
}
