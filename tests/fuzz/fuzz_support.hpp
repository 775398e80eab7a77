// Shared by the libFuzzer targets of tests/fuzz/. The loaders under test take paths, so each
// input is written to a file in a scratch folder of this process in /dev/shm (memory, not disk).
//
// The contract under test is the project's (docs/STYLE.md, "Errors"): bad input gets a
// bevsim::Error that names the file or field. So a bevsim::Error is the expected answer, and any
// other exception (nlohmann, yaml-cpp, std::bad_alloc, ...) is a finding: it aborts, and libFuzzer
// keeps the input as a crash. To go on fuzzing past a known finding, set BEVSIM_FUZZ_ALLOW to a
// fragment of its message (several: separated by `|`).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <typeinfo>

#include "sim/world/error.hpp"

namespace bevsim::fuzz {

// /dev/shm/bevsim-fuzz-<pid> (or $TMPDIR/...), created on first use and removed at exit. Folders
// of dead fuzzers (crashed, killed) are removed on the way.
inline const std::filesystem::path& scratch_dir() {
  namespace fs = std::filesystem;
  // Never destroyed, so that the exit handler can still read it.
  static const fs::path* const dir = [] {
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm")
                                                            : fs::temp_directory_path(ec);
    for (fs::directory_iterator it(base, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.rfind("bevsim-fuzz-", 0) != 0) continue;
      const int pid = std::atoi(name.c_str() + 12);
      std::error_code rm;
      if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(it->path(), rm);
    }
    const fs::path* mine = new fs::path(base / ("bevsim-fuzz-" + std::to_string(::getpid())));
    fs::create_directories(*mine, ec);
    std::atexit([] {
      std::error_code rm;
      std::filesystem::remove_all(scratch_dir(), rm);
    });
    return mine;
  }();
  return *dir;
}

// Writes the input to scratch_dir()/name and returns its path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

inline bool allowed_finding(const std::string& message) {
  const char* allow = std::getenv("BEVSIM_FUZZ_ALLOW");
  if (!allow || !*allow) return false;
  const std::string list = allow;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t bar = std::min(list.find('|', start), list.size());
    const std::string fragment = list.substr(start, bar - start);
    if (!fragment.empty() && message.find(fragment) != std::string::npos) return true;
    start = bar + 1;
  }
  return false;
}

// A finding: prints it and aborts (libFuzzer saves the input), unless BEVSIM_FUZZ_ALLOW lets it by.
inline void finding(const std::string& what) {
  if (allowed_finding(what)) return;
  std::fprintf(stderr, "\nbevsim fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs `body`: returning or throwing bevsim::Error is fine; any other exception is a finding.
template <typename F>
void expect_clean_errors(const char* what, F&& body) {
  try {
    body();
  } catch (const bevsim::Error&) {
  } catch (const std::exception& e) {
    finding(std::string(what) + ": uncaught " + typeid(e).name() + " instead of bevsim::Error: " + e.what());
  }
}

}  // namespace bevsim::fuzz
