// End to end through the CLI: `bevsim run` on the smoke suite, its outputs, its errors.
#include <gtest/gtest.h>

#include <algorithm>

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
  // Expert replay places the ego at the reference poses: zero error and no collision, off-road
  // or red light by construction, at every horizon; and it drives as far as the reference did.
  auto starts_with = [](const std::string& key, const char* prefix) {
    return key.rfind(prefix, 0) == 0;
  };
  for (const auto& s : doc["scenarios"]) {
    SCOPED_TRACE(s["name"].get<std::string>());
    EXPECT_EQ(s["status"], "ok") << s.dump();
    EXPECT_EQ(s["policy"], "expert");
    EXPECT_GT(s["ticks"].get<int>(), 100);
    EXPECT_GT(s["ego_distance_m"].get<double>(), 50.0);
    for (const char* key : {"name", "seed", "error"}) EXPECT_TRUE(s.contains(key)) << key;
    const auto& m = s["metrics"];
    int zero_error_keys = 0;
    for (const auto& [key, value] : m.items()) {
      ASSERT_TRUE(value.is_number()) << key;
      if (starts_with(key, "L2@") || starts_with(key, "CR@") || starts_with(key, "OR@") ||
          starts_with(key, "collisions@") || starts_with(key, "red_light@")) {
        EXPECT_EQ(value.get<double>(), 0.0) << key;
        ++zero_error_keys;
      }
    }
    for (const char* key :
         {"L2@0.5s", "L2@1s", "L2@2s", "L2@3s", "L2@4s", "L2@full", "CR@4s", "CR@full", "OR@4s",
          "OR@full", "collisions@full", "red_light@full", "progress@full"})
      EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_GE(zero_error_keys, 14);
    // Progress is measured along the lane centrelines and the distance along the car's centre,
    // which shifts sideways in a lane change and rides off the centreline through a turn: they
    // agree to 1% (intersection: 131.3 against 132.4 m).
    const double driven = s["ego_distance_m"].get<double>();
    EXPECT_NEAR(m["progress@full"].get<double>(), driven, std::max(1.0, 0.01 * driven))
        << "progress along the reference equals the distance driven";
    EXPECT_EQ(s["counters"].value("policy_failures", 0.0), 0.0);
    EXPECT_EQ(s["counters"].value("planner_fallbacks", 0.0), 0.0);
    for (const auto& e : s["events"]) EXPECT_NE(e["type"], "collision") << e.dump();
  }
  // The suite summary agrees: the mean of zeros.
  const auto& summary = doc["summary"];
  EXPECT_EQ(summary["scenarios"], 4);
  EXPECT_EQ(summary["failed"], 0);
  for (const char* key : {"L2@full", "L2@4s", "CR@full", "OR@full"})
    EXPECT_EQ(summary["metrics"][key], 0.0) << key;
  // One trajectory per scenario, the executed path on top of the reference.
  for (const auto& s : doc["scenarios"]) {
    const auto trace = nlohmann::json::parse(
        bevsim::read_file(a + "/trajectories/" + s["name"].get<std::string>() + "-s" +
                          std::to_string(s["seed"].get<int>()) + ".json"));
    EXPECT_EQ(trace["ego_path"], trace["reference_path"]) << s["name"];
    EXPECT_GT(trace["ego_path"].size(), 100u);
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

#ifdef BEVSIM_HAVE_GPT
// The shipped model loads and drives (issue 13, item 5): on grid3 for 15 s it makes every
// decision (none fails into braking) and gets well on its way, and run.json names the weights by
// their content hash.
TEST(CliRun, TheShippedModelDrivesAScenarioAndRunJsonNamesItsHash) {
  const std::string out = tmp("shipped");
  const std::string model = kRoot + "/agent/models/bevgpt-small.pt";
  ASSERT_EQ(run_bevsim("run " + kRoot + "/scenarios/grid3/grid3.yaml --policy gpt:" + model + " --duration 15 --out " + out,
                       out + ".log"),
            0)
      << bevsim::read_file(out + ".log");
  const auto doc = nlohmann::json::parse(bevsim::read_file(out + "/results.json"));
  const auto& s = doc["scenarios"][0];
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["ticks"], 150);
  EXPECT_EQ(s["metrics"]["policy_failure_share@full"], 0.0);
  EXPECT_GT(s["ego_distance_m"].get<double>(), 100.0);
  const auto run = nlohmann::json::parse(bevsim::read_file(out + "/run.json"));
  EXPECT_EQ(run["model_hash"], bevsim::file_hash(model));
}
#endif

}  // namespace
