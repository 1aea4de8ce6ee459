// libFuzzer target: any text through the problem loader (io/problem_loader.hpp), its design and
// requirements paths relative to problems/ as for the shipped problems (the seed corpus).
#include "fuzz_input.hpp"
#include "hexapod/io/problem_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hexapod::fuzz::accept_or_reject(data, size, [](const std::string& text) {
    hexapod::io::load_problem_text(text, "fuzz.yaml", HEXAPOD_SOURCE_DIR "/problems");
  });
}
