// Runs the built hexapod executable (HEXAPOD_EXE) with arguments and captures its exit status,
// standard output and standard error, for end-to-end tests of the command line.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hexapod::support {

struct CommandResult {
  int status;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `arguments` is passed to /bin/sh as written: quote where needed. `environment` ("NAME=value")
// is set for the command only.
inline CommandResult run_hexapod(const std::string& arguments,
                                 const std::string& environment = "") {
  static int counter = 0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::filesystem::path out = dir / ("hexapod-out-" + tag),
                              err = dir / ("hexapod-err-" + tag);
  const std::string command = environment + " " + std::string(HEXAPOD_EXE) + " " + arguments +
                              " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int raw = std::system(command.c_str());
  CommandResult result{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(out), read_file(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

}  // namespace hexapod::support
