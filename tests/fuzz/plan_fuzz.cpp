// libFuzzer target: `bevsim plan --in request.json --out traj.json` end to end: the CLI, the
// request reader of tools/cmd_plan.cpp, planner::validate, planner::plan and the sampling.
// cmd_plan.cpp keeps its reader to itself (an anonymous namespace), so this target builds the
// real command: tools/main.cpp with its main() renamed, and cmd_plan.cpp as the only command. It
// calls run_main(), which returns the exit code (main() ends the process with it).
//
// Checks, besides the sanitizers: the exit code is 0 or 2, and an error names the input file
// (docs/STYLE.md: errors name the file and field).
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_support.hpp"

namespace bevsim::tools {
int run_main(int argc, char** argv);
}

namespace {

// Runs the CLI with stderr into a memory file and returns the exit code and what it printed.
int run_cli(const std::string& in, const std::string& out, std::string& message) {
  std::string a0 = "bevsim", a1 = "plan", a2 = "--in", a3 = in, a4 = "--out", a5 = out;
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), a5.data(), nullptr};
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int capture = ::memfd_create("plan-stderr", 0);
  ::dup2(capture, 2);
  const int rc = bevsim::tools::run_main(6, argv);
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  message.assign(static_cast<std::size_t>(::lseek(capture, 0, SEEK_END)), '\0');
  if (!message.empty() && ::pread(capture, message.data(), message.size(), 0) < 0) message.clear();
  ::close(capture);
  return rc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in = bevsim::fuzz::write_input("request.json", data, size);
  const std::string out = (bevsim::fuzz::scratch_dir() / "traj.json").string();
  std::string message;
  const int rc = run_cli(in, out, message);
  if (rc != 0 && rc != 2) bevsim::fuzz::finding("exit code " + std::to_string(rc) + ": " + message);
  if (rc == 2 && message.find(in) == std::string::npos)
    bevsim::fuzz::finding("an error that does not name the input file: " + message);
  return 0;
}
