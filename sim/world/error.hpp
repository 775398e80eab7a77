// Errors that reach the user: bad input (a file, a field, the CLI, a checkpoint) or a failure
// of an external system (SUMO). Programmer errors are assertions, not these.
#pragma once

#include <stdexcept>
#include <string>

namespace bevsim {

// An error with a message that names what went wrong and where (file, field, call). The CLI
// prints `bevsim: error: <what()>` and exits non-zero.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace bevsim
