// libFuzzer target: the YAML loaders. Each input is written as one file and read as a suite or
// scenario (sim/world/scenario.hpp: load_suite, load_scenario), a tolerance table
// (tools/regress.hpp: load_tolerances) and a GPT model config (agent/gpt.hpp: load_gpt_config).
// Next to the input lie links to the bundled scenario folders (intersection/, grid3/, highway/,
// redlight_queue/), so that an input can name real networks, routes and scenarios and reach the
// checks behind them.
#include <cstdint>
#include <filesystem>

#include "agent/gpt.hpp"
#include "sim/world/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/regress.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  for (const char* folder : {"intersection", "grid3", "highway", "redlight_queue", "suites"}) {
    std::error_code ec;
    fs::create_directory_symlink(fs::path(BEVSIM_SOURCE_DIR) / "scenarios" / folder,
                                 bevsim::fuzz::scratch_dir() / folder, ec);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bevsim::fuzz::expect_clean_errors;
  const std::string path = bevsim::fuzz::write_input("input.yaml", data, size);
  expect_clean_errors("load_suite", [&] { bevsim::load_suite(path); });
  expect_clean_errors("load_scenario", [&] { bevsim::load_scenario(path); });
  expect_clean_errors("load_tolerances", [&] { bevsim::tools::load_tolerances(path); });
  expect_clean_errors("load_gpt_config", [&] { bevsim::agent::load_gpt_config(path).validate(); });
  return 0;
}
