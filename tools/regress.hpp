// Comparing a run's results with a baseline under per-metric tolerances (`bevsim regress`).
// Pure functions over results.json documents, so they are tested without running SUMO.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/world/results.hpp"

namespace bevsim::tools {

// How far a metric may move before it counts: |current − baseline| > max(abs, rel·|baseline|).
struct Tolerance {
  double abs = 1e-6;
  double rel = 0.0;
  bool higher_is_better = false;
  bool direction_given = false;  // `better:` was written; else each metric's own direction
};

// Per-metric tolerances. Patterns are metric keys with `*` wildcards (`CR@*`, `L2@full`); the
// first matching rule wins, else `default_tolerance`. Every metric has its own direction
// (`progress`, `min_ttc`, `planner_ok_share` and `mean_speed_ratio` get better as they grow); a
// rule's `better:` may restate it, and load_tolerances refuses one that turns it round.
struct ToleranceTable {
  Tolerance default_tolerance{0.05, 0.05, false, false};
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

// The gate's rules (also in README.md and `bevsim regress --help`):
//   error, exit 2 (the comparison cannot be trusted): the baseline is unreadable, not a results
//     document, has no `format` or another one, another `policy` or `suite` than the run, no
//     scenarios, a malformed entry (a metric that is not a number, an unknown field, metrics
//     that contradict each other, ...), a failed scenario or one without metrics; or a
//     scenario of the run failed.
//   finding, exit 1: a metric worse than its tolerance; a failed behaviour check of the run (a
//     scenario's `checks:`, whatever the baseline says); a baseline scenario missing from the run;
//     a baseline metric missing from the run's results; a scenario or metric of the run that the
//     baseline lacks (new), unless `allow_new`.
//   exit 0 otherwise (improvements are listed).
struct CompareOptions {
  bool allow_new = false;                  // new scenarios and metrics are listed, not findings
  std::string baseline_name = "baseline";  // how messages name the baseline (its path)
};

struct MetricChange {
  std::string scenario;  // "<name> seed=<seed>"
  std::string metric;
  double baseline = 0.0, current = 0.0;
};

struct Comparison {
  std::vector<MetricChange> regressions, improvements;
  std::vector<std::string> new_scenarios, missing_scenarios, failed_scenarios;
  std::vector<std::string> missing_metrics;  // "<scenario>: <metric>" present in the baseline only
  std::vector<std::string> new_metrics;      // "<scenario>: <metric>" present in the run only
  std::vector<std::string> unused_rules;     // tolerance patterns that matched no compared metric
  // "<scenario>: <metric> = <value> (bounds)" for each failed check of the run.
  std::vector<std::string> failed_checks;
  bool allow_new = false;
  // 2 a scenario failed, 1 a finding (see CompareOptions), 0 otherwise.
  int exit_code() const;
};

// Refuses (bevsim::Error naming `options.baseline_name` and the field) a baseline that cannot
// gate a run of `policy` on `suite`: the error cases above. Called before the suite runs, and
// again by compare_results.
void check_baseline(const ResultsDocument& baseline, const std::string& policy,
                    const std::string& suite, const std::string& baseline_name);

// Compares the run's results with the baseline. Throws bevsim::Error for the error cases.
Comparison compare_results(const nlohmann::json& baseline, const nlohmann::json& current,
                           const ToleranceTable& tolerances, const CompareOptions& options = {});

// "<metric> = <value> (min a, max b)" of a check, for tables and messages.
std::string describe_check(const CheckResult& c);
// "<name> seed=<seed>: <describe_check>" for each failed check of `results`, in order.
std::vector<std::string> failed_checks(const std::vector<ScenarioResult>& results);

// The printed table of a comparison.
std::string format_comparison(const Comparison& c);

// JUnit XML: one testcase per scenario and seed of the run or the baseline; a finding
// (regression, missing scenario or metric, new one unless allowed) is a <failure>, a failed
// scenario an <error>.
std::string junit_xml(const nlohmann::json& current, const Comparison& c, const std::string& suite_name);

// Joins results documents (shards) into one: scenarios sorted by (name, seed), duplicates
// refused, summary recomputed. Throws bevsim::Error naming the file of a bad input.
nlohmann::json merge_results(const std::vector<std::pair<std::string, nlohmann::json>>& documents);

}  // namespace bevsim::tools
