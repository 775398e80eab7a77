// Test support: the message of the bevsim::Error a call throws, for tests that check what an
// error says.
#pragma once

#include <string>

#include "sim/world/error.hpp"

namespace bevsim::test {

// Runs `f` and returns the message of the bevsim::Error it throws, or "(no error)" when it
// throws none (so that a test's find() of the expected text fails).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace bevsim::test
