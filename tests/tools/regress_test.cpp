// Regression comparison, JUnit output and shard merging on hand-made results documents.
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/world/error.hpp"
#include "tools/regress.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

nlohmann::json scenario(const std::string& name, int seed, std::map<std::string, double> metrics,
                        const std::string& status = "ok") {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : metrics) m[k] = v;
  return {{"name", name}, {"seed", seed}, {"status", status}, {"error", status == "ok" ? "" : "boom"},
          {"metrics", m}, {"policy", "idm"}, {"ticks", 10}, {"ego_distance_m", 1.0}, {"frames_hash", "x"},
          {"counters", nlohmann::json::object()}, {"events", nlohmann::json::array()}};
}

nlohmann::json doc(std::vector<nlohmann::json> scenarios) {
  return {{"suite", "s"}, {"policy", "idm"}, {"scenarios", scenarios}};
}

TEST(Regress, WorseBeyondToleranceIsARegressionAndNamesIt) {
  const auto base = doc({scenario("a", 1, {{"L2@full", 1.0}, {"CR@full", 0.0}})});
  const auto cur = doc({scenario("a", 1, {{"L2@full", 1.2}, {"CR@full", 0.0}})});
  const Comparison c = compare_results(base, cur, ToleranceTable{});  // abs 0.05, rel 5%
  ASSERT_EQ(c.regressions.size(), 1u);
  EXPECT_EQ(c.regressions[0].metric, "L2@full");
  EXPECT_EQ(c.regressions[0].scenario, "a seed=1");
  EXPECT_EQ(c.exit_code(), 1);
  EXPECT_NE(format_comparison(c).find("L2@full"), std::string::npos);
}

TEST(Regress, WithinToleranceExitsZeroAndBetterIsAnImprovement) {
  const auto base = doc({scenario("a", 1, {{"L2@full", 1.0}, {"progress@full", 50.0}})});
  const auto within = doc({scenario("a", 1, {{"L2@full", 1.04}, {"progress@full", 49.0}})});
  EXPECT_EQ(compare_results(base, within, ToleranceTable{}).exit_code(), 0);
  const auto better = doc({scenario("a", 1, {{"L2@full", 0.5}, {"progress@full", 80.0}})});
  const Comparison c = compare_results(base, better, ToleranceTable{});
  EXPECT_EQ(c.exit_code(), 0);
  EXPECT_EQ(c.improvements.size(), 2u);  // progress is higher-is-better
  const auto less_progress = doc({scenario("a", 1, {{"L2@full", 1.0}, {"progress@full", 20.0}})});
  EXPECT_EQ(compare_results(base, less_progress, ToleranceTable{}).regressions.at(0).metric, "progress@full");
}

TEST(Regress, NewMissingAndFailedScenarios) {
  const auto base = doc({scenario("a", 1, {}), scenario("b", 1, {})});
  const auto cur = doc({scenario("a", 1, {}, "failed"), scenario("c", 1, {})});
  const Comparison c = compare_results(base, cur, ToleranceTable{});
  EXPECT_EQ(c.failed_scenarios.size(), 1u);
  EXPECT_EQ(c.new_scenarios, std::vector<std::string>{"c seed=1"});
  EXPECT_EQ(c.missing_scenarios, std::vector<std::string>{"b seed=1"});
  EXPECT_EQ(c.exit_code(), 2);
  const std::string xml = junit_xml(cur, c, "smoke");
  EXPECT_NE(xml.find("<error message=\"boom\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("tests=\"2\""), std::string::npos);
}

TEST(Regress, ToleranceFileRulesAndErrors) {
  const std::string dir = bevsim::test::test_tmp_dir("regress_test").string();
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/tol.yaml") << "default: {abs: 0.5}\nmetrics:\n  \"CR@*\": {abs: 0}\n";
  const ToleranceTable t = load_tolerances(dir + "/tol.yaml");
  EXPECT_DOUBLE_EQ(t.for_metric("CR@2s").abs, 0.0);
  EXPECT_DOUBLE_EQ(t.for_metric("L2@2s").abs, 0.5);
  const auto base = doc({scenario("a", 1, {{"CR@2s", 0.0}, {"L2@2s", 1.0}})});
  const auto cur = doc({scenario("a", 1, {{"CR@2s", 1.0}, {"L2@2s", 1.4}})});
  const Comparison c = compare_results(base, cur, t);
  ASSERT_EQ(c.regressions.size(), 1u);
  EXPECT_EQ(c.regressions[0].metric, "CR@2s");
  std::ofstream(dir + "/bad.yaml") << "default: {abs: -1}\n";
  try {
    load_tolerances(dir + "/bad.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:1: default.abs: must be >= 0"), std::string::npos) << e.what();
  }
}

TEST(Merge, ShardsJoinInSuiteOrderAndDuplicatesAreRefused) {
  const auto s1 = doc({scenario("b", 1, {{"L2@full", 2.0}})});
  const auto s2 = doc({scenario("a", 2, {{"L2@full", 1.0}}), scenario("a", 1, {})});
  const auto merged = merge_results({{"s1.json", s1}, {"s2.json", s2}});
  ASSERT_EQ(merged["scenarios"].size(), 3u);
  EXPECT_EQ(merged["scenarios"][0]["name"], "a");
  EXPECT_EQ(merged["scenarios"][0]["seed"], 1);
  EXPECT_EQ(merged["scenarios"][2]["name"], "b");
  EXPECT_THROW(merge_results({{"s1.json", s1}, {"again.json", s1}}), Error);
}

TEST(Shard, SlicesAreDisjointAndCoverTheSuite) {
  std::vector<SuiteItem> items(7);
  for (int i = 0; i < 7; ++i) items[i].seed = i;
  std::vector<int> seen;
  for (int k = 1; k <= 3; ++k)
    for (const SuiteItem& it : shard_items(items, std::to_string(k) + "/3")) seen.push_back(it.seed);
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_THROW(shard_items(items, "4/3"), Error);
  EXPECT_THROW(shard_items(items, "x"), Error);
}

TEST(Workers, ACrashingItemFailsAndTheOthersStillReport) {
  std::vector<SuiteItem> items(3);
  for (int i = 0; i < 3; ++i) {
    items[i].scenario.name = "s" + std::to_string(i);
    items[i].seed = i;
  }
  WorkerOptions options;
  options.jobs = 2;
  options.progress = false;
  options.timeout_s = 5.0;
  const auto results = run_items(
      items,
      [](const SuiteItem& item) {
        if (item.seed == 1) std::abort();  // a crash inside the worker
        ScenarioResult r;
        r.name = item.scenario.name;
        r.seed = item.seed;
        return r;
      },
      options);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].status, "ok");
  EXPECT_EQ(results[1].status, "failed");
  EXPECT_NE(results[1].error.find("crashed"), std::string::npos) << results[1].error;
  EXPECT_EQ(results[2].status, "ok");
}

TEST(Workers, AHangingItemTimesOut) {
  std::vector<SuiteItem> items(1);
  items[0].scenario.name = "hang";
  WorkerOptions options;
  options.progress = false;
  options.timeout_s = 0.5;
  const auto results = run_items(
      items, [](const SuiteItem&) -> ScenarioResult { for (;;) pause(); }, options);
  EXPECT_EQ(results[0].status, "failed");
  EXPECT_NE(results[0].error.find("timeout"), std::string::npos);
}

}  // namespace
}  // namespace bevsim::tools
