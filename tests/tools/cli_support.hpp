// Helpers for tests that drive the `bevsim` binary.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/test_tmp.hpp"

namespace bevsim::test {

// Runs `bevsim <args>` with stdout and stderr into `log`; returns the exit code (-1 on a signal).
inline int run_bevsim(const std::string& args, const std::string& log) {
  const std::string cmd = std::string(BEVSIM_BINARY) + " " + args + " >" + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A path in this test's scratch folder (tests/support/test_tmp.hpp), with its parent created.
inline std::string test_path(const std::string& group, const std::string& name) {
  const std::filesystem::path p = test_tmp_dir(group) / name;
  std::filesystem::create_directories(p.parent_path());
  return p.string();
}

}  // namespace bevsim::test
