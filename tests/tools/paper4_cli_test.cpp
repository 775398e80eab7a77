// The paper's four prediction scenarios end to end: the expert passes every check of
// scenarios/suites/paper4.yaml, and `regress` reports a failing check as a finding; and
// `bevsim predict` with the shipped model: every method scored at every horizon, deterministic,
// a strip per scene laid out rows x columns, a video on request.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <string>

#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
namespace fs = std::filesystem;
using bevsim::read_file;
using bevsim::test::run_bevsim;
using ::testing::HasSubstr;

const std::string kRoot = BEVSIM_SOURCE_DIR;
const std::string kModel = kRoot + "/agent/models/bevgpt-small.pt";

std::string tmp(const std::string& name) { return bevsim::test::test_path("paper4", name); }

TEST(Paper4, ExpertPassesEveryCheckAndRegressReportsAFailingOne) {
  const std::string out = tmp("expert");
  ASSERT_EQ(run_bevsim("run " + kRoot + "/scenarios/suites/paper4.yaml --policy expert -j 2 --out " + out, out + ".log"), 0)
      << read_file(out + ".log");
  const auto doc = nlohmann::json::parse(read_file(out + "/results.json"));
  ASSERT_EQ(doc["scenarios"].size(), 4u);
  std::set<std::string> checked;
  for (const auto& s : doc["scenarios"]) {
    SCOPED_TRACE(s["name"].get<std::string>());
    ASSERT_TRUE(s.contains("checks"));
    for (const auto& c : s["checks"]) {
      EXPECT_TRUE(c["passed"].get<bool>()) << c.dump();
      ASSERT_TRUE(c["value"].is_number()) << c.dump();
      EXPECT_EQ(s["metrics"][c["metric"].get<std::string>()], c["value"]);
      checked.insert(c["metric"].get<std::string>());
    }
  }
  for (const char* key : {"red_light@full", "junction_crossed_s@full", "mean_speed_ratio@full", "start_delay_s@full"})
    EXPECT_TRUE(checked.count(key)) << key;

  // The red-to-green scenario (alone, so under its own seed) with a start delay bound that the
  // expert (0.4 s) cannot meet.
  const std::string dir = kRoot + "/scenarios/paper4/red_to_green-1-003";
  std::string yaml = read_file(dir + "/red_to_green-1-003.yaml");
  yaml = std::regex_replace(yaml, std::regex("(red_to_green-1-003\\.net\\.xml|vehicles\\.trips\\.xml|"
                                             "pedestrians\\.trips\\.xml|signals\\.add\\.xml)"),
                            dir + "/$1");
  yaml = std::regex_replace(yaml, std::regex("start_delay_s: \\{max: 3\\}"), "start_delay_s: {max: 0.1}");
  const std::string strict = tmp("strict.yaml");
  std::ofstream(strict) << yaml;
  const std::string base = tmp("strict-baseline.json");
  // Writing the baseline is no excuse: the failed check is reported, exit 1.
  ASSERT_EQ(run_bevsim("regress " + strict + " --policy expert --baseline " + base + " --update-baseline --out " +
                           tmp("strict-a"),
                       base + ".log"),
            1)
      << read_file(base + ".log");
  EXPECT_THAT(read_file(base + ".log"), HasSubstr("FAILED check: red_to_green-1-003 seed=1003: start_delay_s@full"));
  const std::string log = tmp("strict.log");
  EXPECT_EQ(run_bevsim("regress " + strict + " --policy expert --baseline " + base + " --out " + tmp("strict-b"), log), 1)
      << read_file(log);
  EXPECT_THAT(read_file(log), HasSubstr("FAILED checks"));
  EXPECT_THAT(read_file(log), HasSubstr("red_to_green-1-003 seed=1003: start_delay_s@full = 0.4 (max 0.1)"));
}

TEST(Predict, ScoresEveryMethodAtEveryHorizonAndIsDeterministic) {
  const std::string scenario = kRoot + "/scenarios/redlight_queue/redlight_queue.yaml";
  const std::string a = tmp("a"), b = tmp("b");
  const std::string args = " --model " + kModel + " --horizon-s 2 --every 100";
  ASSERT_EQ(run_bevsim("predict " + scenario + args + " --video --out " + a, a + ".log"), 0) << read_file(a + ".log");
  ASSERT_EQ(run_bevsim("predict " + scenario + args + " --out " + b, b + ".log"), 0) << read_file(b + ".log");
  EXPECT_EQ(read_file(a + "/prediction.json"), read_file(b + "/prediction.json"));

  const auto doc = nlohmann::json::parse(read_file(a + "/prediction.json"));
  EXPECT_EQ(doc["format"], "bevsim-prediction-1");
  EXPECT_EQ(doc["actions"], "logged");
  EXPECT_EQ(doc["horizons_s"], nlohmann::json::parse("[0.5, 1.0, 2.0]"));
  // 200 frames, K = 8: t0 = 7 and 107 (107 + 20 < 200), 187 is too late.
  ASSERT_EQ(doc["scenes"].size(), 2u);
  EXPECT_EQ(doc["scenes"][1]["t0_tick"], 107);
  for (const auto& scene : doc["scenes"]) {
    for (const char* method : {"model", "copy_last", "cv"}) {
      const auto& m = scene["metrics"][method];
      ASSERT_EQ(m.size(), 9u) << method;  // MSE, IoU, SignalIoU at 0.5, 1 and 2 s
      for (const auto& [key, value] : m.items()) {
        EXPECT_GE(value.get<double>(), 0.0) << method << " " << key;
        EXPECT_LE(value.get<double>(), 1.0) << method << " " << key;
      }
      EXPECT_FALSE(m.contains("IoU@3s"));
    }
    // Moving actors: constant velocity beats holding the frame still at 0.5 s.
    EXPECT_GT(scene["metrics"]["cv"]["IoU@0.5s"].get<double>(), scene["metrics"]["copy_last"]["IoU@0.5s"].get<double>());
    // Rows gt, pr, cv; columns at 1 s and 2 s; 224 px panels drawn at 2x.
    const cv::Mat strip = cv::imread(a + "/" + scene["strip"].get<std::string>());
    ASSERT_FALSE(strip.empty());
    EXPECT_EQ(strip.rows, 3 * 448);
    EXPECT_EQ(strip.cols, 2 * 448);
  }
  EXPECT_NEAR(doc["summary"]["cv"]["IoU@1s"].get<double>(),
              (doc["scenes"][0]["metrics"]["cv"]["IoU@1s"].get<double>() +
               doc["scenes"][1]["metrics"]["cv"]["IoU@1s"].get<double>()) / 2,
              1e-12);
  EXPECT_GT(fs::file_size(a + "/videos/redlight_queue-s1-t7.mp4"), 1000u);

  // The model's own actions drive another ego path, so other truth and scores.
  const std::string m = tmp("model-actions");
  ASSERT_EQ(run_bevsim("predict " + scenario + args + " --actions model --out " + m, m + ".log"), 0) << read_file(m + ".log");
  const auto own = nlohmann::json::parse(read_file(m + "/prediction.json"));
  EXPECT_EQ(own["actions"], "model");
  EXPECT_NE(own["scenes"][0]["metrics"], doc["scenes"][0]["metrics"]);
}

// --seed N for every scenario makes a suite's several seeds of a scenario one run, as in `run`:
// the same scene is not predicted twice.
TEST(Predict, OneSeedForAllPredictsEachScenarioOnce) {
  const std::string suite = tmp("two-seeds.yaml"), out = tmp("one-seed");
  std::ofstream(suite) << "name: two_seeds\nscenarios: [" << kRoot
                       << "/scenarios/redlight_queue/redlight_queue.yaml]\nseeds: [1, 2]\n";
  ASSERT_EQ(run_bevsim("predict " + suite + " --model " + kModel + " --duration 3 --horizon-s 1 --seed 5 --out " + out,
                       out + ".log"),
            0)
      << read_file(out + ".log");
  const auto doc = nlohmann::json::parse(read_file(out + "/prediction.json"));
  ASSERT_EQ(doc["scenes"].size(), 1u) << "30 frames, K = 8: one t0 (7) of one run";
  EXPECT_EQ(doc["scenes"][0]["seed"], 5);
}

}  // namespace
