// Errors that reach the user: bad input (a file, a field, the CLI, a checkpoint) or a failure
// of an external system (SUMO). Programmer errors are assertions, not these.
#pragma once

#include <stdexcept>
#include <string>

namespace bevsim {

// An error with a message that names what went wrong and where (file, field, call). The CLI
// prints `bevsim: error: <what()>` and exits non-zero.
// Control bytes of the message (a NUL in a scenario name read from a results file, an escape
// sequence) are shown escaped, \0 or \xNN: a NUL would cut what() short, and the rest could
// garble the terminal. Newlines and tabs stay.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(printable(message)) {}

 private:
  static std::string printable(const std::string& message) {
    std::string out;
    out.reserve(message.size());
    for (const char ch : message) {
      const auto byte = static_cast<unsigned char>(ch);
      if (byte >= 0x20 && byte != 0x7f) {
        out += ch;
      } else if (ch == '\n' || ch == '\t') {
        out += ch;
      } else if (byte == 0) {
        out += "\\0";
      } else {
        static const char hex[] = "0123456789abcdef";
        out += "\\x";
        out += hex[byte >> 4];
        out += hex[byte & 15];
      }
    }
    return out;
  }
};

}  // namespace bevsim
