#include "hexapod/cli/run_record.hpp"

namespace hexapod::cli {
namespace {

std::vector<std::string>& recorded_command_line() {
  static std::vector<std::string> words;
  return words;
}

}  // namespace

void record_command_line(int argc, const char* const* argv) {
  recorded_command_line().assign(argv, argv + argc);
}

io::RunProvenance this_run(std::vector<io::InputRecord> inputs,
                           std::vector<std::string> overrides) {
  io::RunProvenance provenance = io::run_provenance(recorded_command_line());
  provenance.inputs = std::move(inputs);
  provenance.overrides = std::move(overrides);
  return provenance;
}

}  // namespace hexapod::cli
