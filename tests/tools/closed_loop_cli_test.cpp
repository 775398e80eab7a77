// End to end on real SUMO traffic through the CLI: the policies' expected outcomes on the
// smoke suite, worker-count determinism, and `bevsim regress` against the committed baseline.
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
const std::string kSmoke = kRoot + "/scenarios/suites/smoke.yaml";

std::string tmp(const std::string& name) { return bevsim::test::test_path("closed_loop_cli", name); }

nlohmann::json results(const std::string& dir) {
  return nlohmann::json::parse(bevsim::read_file(dir + "/results.json"));
}

// Runs the smoke suite once per policy and worker count, shared by the tests below.
const std::string& smoke_run(const std::string& policy, int jobs) {
  static std::map<std::string, std::string> done;
  const std::string key = policy + "-j" + std::to_string(jobs);
  auto it = done.find(key);
  if (it != done.end()) return it->second;
  const std::string dir = tmp(key);
  const int rc = run_bevsim("run " + kSmoke + " --policy " + policy + " -j " + std::to_string(jobs) + " --out " + dir,
                        dir + ".log");
  EXPECT_EQ(rc, 0) << bevsim::read_file(dir + ".log");
  return done.emplace(key, dir).first->second;
}

TEST(ClosedLoop, ExpertReplayScoresZeroErrorNoCollisionNoOffroad) {
  const auto doc = results(smoke_run("expert", 2));
  ASSERT_EQ(doc["scenarios"].size(), 4u);
  for (const auto& s : doc["scenarios"]) {
    const auto& m = s["metrics"];
    for (const char* key : {"L2@0.5s", "L2@4s", "L2@full", "CR@full", "OR@full", "ORda@full"}) {
      ASSERT_TRUE(m.contains(key)) << s["name"] << " lacks " << key;
      EXPECT_EQ(m[key].get<double>(), 0.0) << s["name"] << " " << key;
    }
  }
  EXPECT_EQ(doc["summary"]["metrics"]["L2@full"].get<double>(), 0.0);
}

TEST(ClosedLoop, ConstantVelocityRunsIntoTheQueueAtTheRedLight) {
  const auto doc = results(smoke_run("cv", 2));
  bool found = false;
  for (const auto& s : doc["scenarios"]) {
    if (s["name"] != "redlight_queue") continue;
    found = true;
    EXPECT_EQ(s["metrics"]["CR@full"].get<double>(), 1.0);
    bool collision = false;
    for (const auto& e : s["events"])
      if (e["type"] == "collision") {
        collision = true;
        EXPECT_EQ(e["actor"].get<std::string>().rfind("queue", 0), 0u) << e.dump();
        EXPECT_EQ(e["detail"], "front");
      }
    EXPECT_TRUE(collision);
  }
  EXPECT_TRUE(found);
}

TEST(ClosedLoop, IdmCompletesTheSmokeSuiteWithoutCollisions) {
  const auto doc = results(smoke_run("idm", 2));
  for (const auto& s : doc["scenarios"]) {
    EXPECT_EQ(s["status"], "ok") << s.dump();
    EXPECT_EQ(s["metrics"]["CR@full"].get<double>(), 0.0) << s["name"];
    EXPECT_GT(s["metrics"]["progress@full"].get<double>(), 50.0) << s["name"];  // it drives, not parks
  }
  EXPECT_EQ(doc["summary"]["metrics"]["CR@full"].get<double>(), 0.0);
}

TEST(ClosedLoop, OneAndFourWorkersGiveIdenticalBytes) {
  const std::string j1 = smoke_run("idm", 1), j4 = smoke_run("idm", 4);
  EXPECT_EQ(bevsim::read_file(j1 + "/results.json"), bevsim::read_file(j4 + "/results.json"));
  EXPECT_EQ(bevsim::read_file(smoke_run("idm", 2) + "/results.json"), bevsim::read_file(j1 + "/results.json"));
}

TEST(Regress, SmokeSuiteWithIdmPassesAgainstTheCommittedBaseline) {
  const std::string out = tmp("regress-ok");
  const int rc = run_bevsim("regress " + kSmoke + " --policy idm -j 2 --baseline " + kRoot +
                            "/scenarios/suites/smoke.idm.baseline.json --tolerance " + kRoot +
                            "/scenarios/suites/smoke.tolerance.yaml --junit " + out + "/junit.xml --out " + out,
                        out + ".log");
  EXPECT_EQ(rc, 0) << bevsim::read_file(out + ".log");
  EXPECT_NE(bevsim::read_file(out + "/junit.xml").find("<testsuite name=\"smoke\" tests=\"4\" failures=\"0\""),
            std::string::npos);
}

// `track` on a replayed background retraces the expert on the library: the regression gate of
// the planner and control path (issue 12), against its own committed baseline.
TEST(Regress, SmokeSuiteWithTrackOnAReplayedBackgroundPassesAgainstTheCommittedBaseline) {
  const std::string out = tmp("regress-track");
  const int rc = run_bevsim("regress " + kSmoke + " --policy track --background replay -j 2 --baseline " + kRoot +
                                "/scenarios/suites/smoke.track.baseline.json --tolerance " + kRoot +
                                "/scenarios/suites/smoke.tolerance.yaml --out " + out,
                            out + ".log");
  EXPECT_EQ(rc, 0) << bevsim::read_file(out + ".log");
  const auto doc = results(out);
  for (const auto& s : doc["scenarios"]) {
    const auto& m = s["metrics"];
    EXPECT_LE(m["L2@4s"].get<double>(), 0.10) << s["name"];
    EXPECT_LE(m["L2@full"].get<double>(), 0.5) << s["name"];
    EXPECT_EQ(m["CR@full"].get<double>(), 0.0) << s["name"];
    EXPECT_EQ(m["OR@full"].get<double>(), 0.0) << s["name"];
    EXPECT_EQ(m["ORda@full"].get<double>(), 0.0) << s["name"];
  }
}

TEST(Regress, AWorsenedMetricExitsOneAndIsNamed) {
  // A baseline in which idm drove better than it does: its L2 now counts as a regression.
  auto base = nlohmann::json::parse(bevsim::read_file(kRoot + "/scenarios/suites/smoke.idm.baseline.json"));
  for (auto& s : base["scenarios"])
    if (s["name"] == "intersection") s["metrics"]["L2@full"] = 0.0;
  const std::string path = tmp("better-baseline.json");
  std::ofstream(path) << base.dump(2);
  const std::string out = tmp("regress-worse");
  EXPECT_EQ(run_bevsim("regress " + kSmoke + " --policy idm -j 2 --baseline " + path + " --out " + out, out + ".log"), 1);
  const std::string log = bevsim::read_file(out + ".log");
  EXPECT_NE(log.find("REGRESSIONS (1)"), std::string::npos) << log;
  EXPECT_NE(log.find("intersection seed=1"), std::string::npos) << log;
  EXPECT_NE(log.find("L2@full"), std::string::npos) << log;
}

TEST(Regress, AFailingScenarioExitsTwoAndTheOthersStillReport) {
  const std::string dir = tmp("suite-with-bad");
  fs::create_directories(dir);
  std::ofstream(dir + "/broken.yaml") << "name: broken\nnetwork: " << kRoot
                                      << "/scenarios/highway/highway.net.xml\nduration_s: 2\n"
                                         "ego:\n  from: A0B0\n  to: A0B0\n  type: no_such_type\n";
  std::ofstream(dir + "/suite.yaml") << "name: mixed\nscenarios:\n  - broken.yaml\n  - " << kRoot
                                     << "/scenarios/redlight_queue/redlight_queue.yaml\nduration_s: 3\n";
  const std::string out = tmp("regress-mixed");
  const int rc = run_bevsim("regress " + dir + "/suite.yaml --policy idm --update-baseline --baseline " +
                            tmp("never.json") + " --out " + out,
                        out + ".log");
  EXPECT_EQ(rc, 2) << bevsim::read_file(out + ".log");
  EXPECT_FALSE(fs::exists(tmp("never.json"))) << "a failed run must not become a baseline";
  const auto doc = results(out);
  ASSERT_EQ(doc["scenarios"].size(), 2u);
  EXPECT_EQ(doc["scenarios"][0]["name"], "broken");
  EXPECT_EQ(doc["scenarios"][0]["status"], "failed");
  EXPECT_NE(doc["scenarios"][0]["error"].get<std::string>().find("scenario broken"), std::string::npos);
  EXPECT_NE(doc["scenarios"][0]["error"].get<std::string>().find("adding the ego"), std::string::npos);
  EXPECT_EQ(doc["scenarios"][1]["status"], "ok");
}

TEST(Regress, ShardsMergeToTheWholeRun) {
  const std::string a = tmp("shard1"), b = tmp("shard2"), merged = tmp("merged.json");
  ASSERT_EQ(run_bevsim("run " + kSmoke + " --policy idm --shard 1/2 --out " + a, a + ".log"), 0);
  ASSERT_EQ(run_bevsim("run " + kSmoke + " --policy idm --shard 2/2 --out " + b, b + ".log"), 0);
  ASSERT_EQ(run_bevsim("merge " + a + "/results.json " + b + "/results.json --out " + merged, merged + ".log"), 0);
  EXPECT_EQ(bevsim::read_file(merged), bevsim::read_file(smoke_run("idm", 1) + "/results.json"));
}

}  // namespace
