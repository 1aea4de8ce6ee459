// libFuzzer target: any text through the laser-tracker target survey loader
// (io/target_survey.hpp).
#include "fuzz_input.hpp"
#include "hexapod/io/target_survey.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexapod::fuzz::accept_or_reject(data, size, [](const std::string& text) {
    hexapod::io::read_survey_text(text, "fuzz.yaml");
  });
}
