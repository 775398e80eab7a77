// End to end through the CLI: `bevsim run` on the smoke suite, its outputs, its errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
using bevsim::test::run_bevsim;
namespace fs = std::filesystem;

const std::string kRoot = BEVSIM_SOURCE_DIR;

std::string tmp(const std::string& name) { return bevsim::test::test_path("cli_run", name); }

TEST(CliRun, SmokeSuiteWithExpertIsDeterministicAndScoresZero) {
  const std::string a = tmp("a"), b = tmp("b");
  ASSERT_EQ(run_bevsim("run " + kRoot + "/scenarios/suites/smoke.yaml --policy expert --out " + a, a + ".log"), 0)
      << bevsim::read_file(a + ".log");
  ASSERT_EQ(run_bevsim("run " + kRoot + "/scenarios/suites/smoke.yaml --policy expert --out " + b, b + ".log"), 0);
  const std::string ra = bevsim::read_file(a + "/results.json"), rb = bevsim::read_file(b + "/results.json");
  EXPECT_EQ(ra, rb) << "results.json must be byte-identical across runs";
  const auto doc = nlohmann::json::parse(ra);
  ASSERT_EQ(doc["scenarios"].size(), 4u);
  for (const auto& s : doc["scenarios"]) {
    EXPECT_EQ(s["status"], "ok") << s.dump();
    EXPECT_EQ(s["policy"], "expert");
    EXPECT_GT(s["ticks"].get<int>(), 100);
    EXPECT_GT(s["ego_distance_m"].get<double>(), 50.0);
    for (const char* key : {"name", "seed", "error"}) EXPECT_TRUE(s.contains(key)) << key;
  }
  const auto run_json = nlohmann::json::parse(bevsim::read_file(a + "/run.json"));
  EXPECT_TRUE(run_json.contains("wall_s"));
  EXPECT_TRUE(run_json.contains("git_commit"));
  // One summary line per scenario.
  const std::string log = bevsim::read_file(a + ".log");
  EXPECT_NE(log.find("[4/4]"), std::string::npos) << log;
}

TEST(CliRun, BadInputExitsTwoWithAMessage) {
  const std::string bad = tmp("bad.yaml");
  std::ofstream(bad) << "name: x\nnetwork: missing.net.xml\nego:\n  id: v\n";
  EXPECT_EQ(run_bevsim("run " + bad + " --out " + tmp("bad_out"), bad + ".log"), 2);
  const std::string log = bevsim::read_file(bad + ".log");
  EXPECT_NE(log.find("bad.yaml:2: network: file not found"), std::string::npos) << log;
  EXPECT_EQ(run_bevsim("run " + kRoot + "/scenarios/suites/smoke.yaml --policy nonsense --out " + tmp("x"), bad + ".2.log"), 2);
  EXPECT_NE(bevsim::read_file(bad + ".2.log").find("unknown policy"), std::string::npos);
  EXPECT_EQ(run_bevsim("frobnicate", bad + ".3.log"), 2);
  EXPECT_EQ(run_bevsim("--help", bad + ".4.log"), 0);
  EXPECT_NE(bevsim::read_file(bad + ".4.log").find("run"), std::string::npos);
}

}  // namespace
