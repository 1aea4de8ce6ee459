// The error for bad user input (a design file, a --set option): its message is complete and
// user-facing, naming the place ("FILE:LINE:COLUMN: key.path: ..." or "--set TEXT: ..."), so the
// CLI prints it as it is and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hexapod::io {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace hexapod::io
