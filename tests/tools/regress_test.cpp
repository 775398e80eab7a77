// Regression comparison, JUnit output and shard merging on hand-made results documents.
#include <gtest/gtest.h>

#include "tests/support/error_of.hpp"
#include "tests/support/test_tmp.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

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
  return {
      {"format", "bevsim-results-1"}, {"suite", "s"}, {"policy", "idm"}, {"scenarios", scenarios}};
}

using bevsim::test::error_of;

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
  const auto base = doc({scenario("a", 1, {{"L2@full", 1.0}}), scenario("b", 1, {{"L2@full", 1.0}})});
  const auto cur = doc({scenario("a", 1, {}, "failed"), scenario("c", 1, {})});
  const Comparison c = compare_results(base, cur, ToleranceTable{});
  EXPECT_EQ(c.failed_scenarios.size(), 1u);
  EXPECT_EQ(c.new_scenarios, std::vector<std::string>{"c seed=1"});
  EXPECT_EQ(c.missing_scenarios, std::vector<std::string>{"b seed=1"});
  EXPECT_EQ(c.exit_code(), 2);
  const std::string xml = junit_xml(cur, c, "smoke");
  EXPECT_NE(xml.find("<error message=\"boom\""), std::string::npos) << xml;
  // a, c and the missing b; b and c are failures.
  EXPECT_NE(xml.find("tests=\"3\" failures=\"2\" errors=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("in the baseline, missing from the run"), std::string::npos) << xml;
}

// The gate's rules (tools/regress.hpp): each way a baseline can fail to gate is an error, each
// gap between baseline and run a finding.
TEST(RegressGate, ABaselineThatCannotGateIsAnError) {
  const auto cur = doc({scenario("a", 1, {{"L2@full", 1.0}})});
  auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json base = cur;
    edit(base);
    return error_of([&] { compare_results(base, cur, ToleranceTable{}); });
  };
  EXPECT_NE(with([](nlohmann::json& b) {
              b["scenarios"] = nlohmann::json::array();
            }).find("baseline: scenarios: the baseline has none"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& b) { b.erase("format"); }).find("baseline: format: missing"),
            std::string::npos);
  EXPECT_NE(
      with([](nlohmann::json& b) { b["format"] = "bevsim-results-0"; }).find("baseline: format:"),
      std::string::npos);
  EXPECT_NE(with([](nlohmann::json& b) {
              b["policy"] = "cv";
              for (auto& scenario : b["scenarios"]) scenario["policy"] = "cv";
            }).find("baseline: policy: the baseline is of policy `cv`"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& b) { b["suite"] = "other"; }).find("baseline: suite:"),
            std::string::npos);
  const std::string text_metric =
      with([](nlohmann::json& b) { b["scenarios"][0]["metrics"]["L2@full"] = "1.0"; });
  EXPECT_NE(
      text_metric.find(
          "baseline: scenarios[0]: metrics.L2@full: expected a number, got a string (\"1.0\")"),
      std::string::npos)
      << text_metric;
  EXPECT_NE(with([](nlohmann::json& b) {
              b["scenarios"][0]["seed"] = "1";
            }).find("scenarios[0]: seed: expected an integer"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& b) {
              b["scenarios"][0]["status"] = "failed";
            }).find("status: the baseline holds a failed scenario"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& b) {
              b["scenarios"].push_back(b["scenarios"][0]);
            }).find("appears twice"),
            std::string::npos);
  EXPECT_EQ(with([](nlohmann::json&) {}), "(no error)");
  EXPECT_EQ(compare_results(cur, cur, ToleranceTable{}).exit_code(), 0);
}

TEST(RegressGate, GapsBetweenBaselineAndRunAreFindings) {
  const auto base = doc({scenario("a", 1, {{"L2@full", 1.0}, {"CR@full", 0.0}}),
                         scenario("b", 1, {{"L2@full", 1.0}})});
  // b is missing from the run.
  Comparison c = compare_results(
      base, doc({scenario("a", 1, {{"L2@full", 1.0}, {"CR@full", 0.0}})}), ToleranceTable{});
  EXPECT_EQ(c.missing_scenarios, std::vector<std::string>{"b seed=1"});
  EXPECT_EQ(c.exit_code(), 1);
  EXPECT_NE(format_comparison(c).find("MISSING scenarios"), std::string::npos);
  // a's CR@full is missing from the run's results.
  c = compare_results(
      base, doc({scenario("a", 1, {{"L2@full", 1.0}}), scenario("b", 1, {{"L2@full", 1.0}})}),
      ToleranceTable{});
  EXPECT_EQ(c.missing_metrics, std::vector<std::string>{"a seed=1: CR@full"});
  EXPECT_EQ(c.exit_code(), 1);
  // The run has a scenario and a metric that the baseline lacks: findings, unless allowed.
  const auto grown =
      doc({scenario("a", 1, {{"L2@full", 1.0}, {"CR@full", 0.0}, {"OR@full", 0.0}}),
           scenario("b", 1, {{"L2@full", 1.0}}), scenario("c", 1, {{"L2@full", 1.0}})});
  c = compare_results(base, grown, ToleranceTable{});
  EXPECT_EQ(c.new_scenarios, std::vector<std::string>{"c seed=1"});
  EXPECT_EQ(c.new_metrics, std::vector<std::string>{"a seed=1: OR@full"});
  EXPECT_EQ(c.exit_code(), 1);
  CompareOptions allow;
  allow.allow_new = true;
  c = compare_results(base, grown, ToleranceTable{}, allow);
  EXPECT_EQ(c.exit_code(), 0);
  EXPECT_NE(format_comparison(c).find("allowed by --allow-new"), std::string::npos);
  EXPECT_EQ(junit_xml(grown, c, "s").find("<failure"), std::string::npos);
  // A metric that is null (not valid) in the baseline is left out, not compared as 0.
  nlohmann::json null_metric = base;
  null_metric["scenarios"][0]["metrics"]["CR@full"] = nullptr;
  c = compare_results(
      null_metric,
      doc({scenario("a", 1, {{"L2@full", 1.0}}), scenario("b", 1, {{"L2@full", 1.0}})}),
      ToleranceTable{});
  EXPECT_EQ(c.exit_code(), 0);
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
  EXPECT_TRUE(c.unused_rules.empty());
  std::ofstream(dir + "/bad.yaml") << "default: {abs: -1}\n";
  EXPECT_NE(error_of([&] {
              load_tolerances(dir + "/bad.yaml");
            }).find("bad.yaml:1: default.abs: must be >= 0"),
            std::string::npos);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"metrics:\n  \"CR@*\": {better: [a]}\n",
       ":2: metrics.CR@*.better: expected a string, not a list"},
      {"metrics:\n  \"CR@*\": {abs: 0}\n  \"CR@*\": {abs: 1}\n", ":3: metrics.CR@*: duplicate key"},
      {"metrics:\n  \"CR@*\": {abs: .nan}\n",
       ":2: metrics.CR@*.abs: '.nan' is not a finite number"},
      {"metrics:\n  \"CR@*\": {tol: 1}\n", ":2: metrics.CR@*.tol: unknown field"},
      {"metrics: [a]\n", ":1: metrics: expected a mapping"},
      {"defaults: {abs: 1}\n", ":1: defaults: unknown field"},
      {"default: {better: sideways}\n", ":1: default.better: must be `higher` or `lower`"},
      {"default: {better: higher}\n", ":1: default.better: one direction for every metric"},
  };
  for (const auto& [text, expected] : bad) {
    std::ofstream(dir + "/case.yaml") << text;
    const std::string msg = error_of([&] { load_tolerances(dir + "/case.yaml"); });
    EXPECT_NE(msg.find(dir + "/case.yaml" + expected), std::string::npos) << text << " -> " << msg;
  }
  // A rule without `better:` keeps each metric's own direction, whatever its pattern: a fall in
  // progress stays a regression under `*@full`, a rise in CR too.
  std::ofstream(dir + "/wild.yaml") << "metrics:\n  \"*@full\": {abs: 0.01}\n";
  const ToleranceTable wild = load_tolerances(dir + "/wild.yaml");
  EXPECT_TRUE(wild.for_metric("progress@full").higher_is_better);
  EXPECT_FALSE(wild.for_metric("CR@full").higher_is_better);
  const Comparison fell = compare_results(doc({scenario("a", 1, {{"progress@full", 100.0}})}),
                                          doc({scenario("a", 1, {{"progress@full", 40.4}})}), wild);
  ASSERT_EQ(fell.regressions.size(), 1u);
  EXPECT_EQ(fell.regressions[0].metric, "progress@full");
  EXPECT_TRUE(fell.improvements.empty());
  // A rule's `better:` may restate a metric's direction, never turn it round.
  std::ofstream(dir + "/own.yaml") << "metrics:\n  \"progress@*\": {better: higher}\n";
  EXPECT_TRUE(load_tolerances(dir + "/own.yaml").for_metric("progress@full").higher_is_better);
  std::ofstream(dir + "/round.yaml") << "metrics:\n  \"progress@*\": {better: lower}\n";
  EXPECT_NE(error_of([&] { load_tolerances(dir + "/round.yaml"); })
                .find("metrics.progress@*.better: lower turns progress@full round (it gets better as it grows)"),
            std::string::npos);
  // A rule that matches no metric of the comparison is noted (a typo in a pattern).
  std::ofstream(dir + "/typo.yaml") << "metrics:\n  \"CR @*\": {abs: 0}\n";
  EXPECT_EQ(compare_results(base, cur, load_tolerances(dir + "/typo.yaml")).unused_rules,
            std::vector<std::string>{"CR @*"});
}

TEST(Merge, ShardsJoinInSuiteOrderAndDuplicatesAreRefused) {
  const auto s1 = doc({scenario("b", 1, {{"L2@full", 2.0}})});
  const auto s2 = doc({scenario("a", 2, {{"L2@full", 1.0}}), scenario("a", 1, {})});
  const auto merged = merge_results({{"s1.json", s1}, {"s2.json", s2}});
  ASSERT_EQ(merged["scenarios"].size(), 3u);
  EXPECT_EQ(merged["scenarios"][0]["name"], "a");
  EXPECT_EQ(merged["scenarios"][0]["seed"], 1);
  EXPECT_EQ(merged["scenarios"][2]["name"], "b");
  EXPECT_NE(error_of([&] {
              merge_results({{"s1.json", s1}, {"again.json", s1}});
            }).find("again.json: scenario b seed 1 is also in s1.json"),
            std::string::npos);
  auto text_metric = s2;
  text_metric["scenarios"][0]["metrics"]["L2@full"] = "fast";
  EXPECT_NE(error_of([&] {
              merge_results({{"s1.json", s1}, {"s2.json", text_metric}});
            }).find("s2.json: scenarios[0]: metrics.L2@full: expected a number, got a string"),
            std::string::npos);
  auto other_policy = s2;
  other_policy["policy"] = "cv";
  for (auto& scenario : other_policy["scenarios"]) scenario["policy"] = "cv";
  EXPECT_NE(error_of([&] {
              merge_results({{"s1.json", s1}, {"s2.json", other_policy}});
            }).find("s2.json: policy: `cv` differs from `idm` of s1.json"),
            std::string::npos);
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
        r.ticks = 1;  // an ok result has run at least one tick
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
