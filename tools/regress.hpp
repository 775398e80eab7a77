// Comparing a run's results with a baseline under per-metric tolerances (`bevsim regress`).
// Pure functions over results.json documents, so they are tested without running SUMO.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bevsim::tools {

// How far a metric may move before it counts: |current − baseline| > max(abs, rel·|baseline|).
struct Tolerance {
  double abs = 1e-6;
  double rel = 0.0;
  bool higher_is_better = false;
};

// Per-metric tolerances. Patterns are metric keys with `*` wildcards (`CR@*`, `L2@full`); the
// first matching rule wins, else `default_tolerance`. `progress` and `min_ttc` are
// higher-is-better unless a rule says otherwise.
struct ToleranceTable {
  Tolerance default_tolerance{0.05, 0.05, false};
  std::vector<std::pair<std::string, Tolerance>> rules;
  Tolerance for_metric(const std::string& key) const;
};

// Reads a tolerance YAML:
//   default: {abs: 0.05, rel: 0.05}
//   metrics:
//     "CR@*": {abs: 0}
//     "progress@full": {abs: 1.0, better: higher}
// Errors name `file:line: field: why`.
ToleranceTable load_tolerances(const std::string& path);

struct MetricChange {
  std::string scenario;  // "<name> seed=<seed>"
  std::string metric;
  double baseline = 0.0, current = 0.0;
};

struct Comparison {
  std::vector<MetricChange> regressions, improvements;
  std::vector<std::string> new_scenarios, missing_scenarios, failed_scenarios;
  std::vector<std::string> missing_metrics;  // "<scenario>: <metric>" present in the baseline only
  int exit_code() const;  // 2 failed, 1 regression, 0 otherwise
};

Comparison compare_results(const nlohmann::json& baseline, const nlohmann::json& current,
                           const ToleranceTable& tolerances);

// The printed table of a comparison.
std::string format_comparison(const Comparison& c);

// JUnit XML: one testcase per scenario and seed; a regression is a <failure>, a failed
// scenario an <error>.
std::string junit_xml(const nlohmann::json& current, const Comparison& c, const std::string& suite_name);

// Joins results documents (shards) into one: scenarios sorted by (name, seed), duplicates
// refused, summary recomputed. Throws bevsim::Error naming the file of a bad input.
nlohmann::json merge_results(const std::vector<std::pair<std::string, nlohmann::json>>& documents);

}  // namespace bevsim::tools
