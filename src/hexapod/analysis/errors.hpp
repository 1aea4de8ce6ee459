// Errors a user can cause with a design: a degenerate geometry, a singular Jacobian. The CLI turns
// them into a message and exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hexapod {

class DesignError : public std::runtime_error {
 public:
  explicit DesignError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace hexapod
