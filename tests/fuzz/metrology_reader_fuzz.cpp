// libFuzzer target: any text through the metrology CSV reader (io/metrology_csv.hpp).
#include "fuzz_input.hpp"
#include "hexapod/io/metrology_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexapod::fuzz::accept_or_reject(data, size, [](const std::string& text) {
    hexapod::io::read_metrology_text(text, "fuzz.csv");
  });
}
