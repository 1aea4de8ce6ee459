// libFuzzer target: any text through the requirements loader (io/requirements_loader.hpp).
#include "fuzz_input.hpp"
#include "hexapod/io/requirements_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexapod::fuzz::accept_or_reject(data, size, [](const std::string& text) {
    hexapod::io::load_requirements_text(text, "fuzz.yaml");
  });
}
