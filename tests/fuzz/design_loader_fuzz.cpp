// libFuzzer target: any text through the design loader (io/design_loader.hpp).
#include "fuzz_input.hpp"
#include "hexapod/io/design_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexapod::fuzz::accept_or_reject(data, size, [](const std::string& text) {
    hexapod::io::load_design_text(text, "fuzz.yaml");
  });
}
