#include "tools/regress.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "sim/score/metrics.hpp"
#include "sim/world/error.hpp"
#include "sim/world/results.hpp"
#include "sim/world/yaml_file.hpp"
#include "tools/common.hpp"

namespace bevsim::tools {
namespace {

bool wildcard_match(const std::string& pattern, const std::string& text) {
  // Iterative '*' matching (no other metacharacters).
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string scenario_key(const std::string& name, int seed) {
  return name + " seed=" + std::to_string(seed);
}
std::string scenario_key(const ScenarioResult& r) { return scenario_key(r.name, r.seed); }

std::map<std::string, const ScenarioResult*> by_key(const ResultsDocument& doc) {
  std::map<std::string, const ScenarioResult*> out;
  for (const ScenarioResult& r : doc.scenarios) out[scenario_key(r)] = &r;
  return out;
}

Tolerance read_tolerance(const YamlReader& r, const std::string& field, Tolerance t) {
  r.require_map(field);
  r.only_keys({"abs", "rel", "better"}, field + ".");
  if (!r.has("abs") && !r.has("rel") && !r.has("better"))
    r.fail(field, "give `abs:`, `rel:` or `better:` (an empty rule would silently keep the default)");
  for (const char* key : {"abs", "rel"}) {
    if (!r.has(key)) continue;
    const double v = r.get<double>(key, field + "." + key, 0.0);
    if (v < 0.0) r.fail(r.at(key), field + "." + key, "must be >= 0, not " + r.at(key).Scalar());
    (std::string(key) == "abs" ? t.abs : t.rel) = v;
  }
  if (r.has("better")) {
    const std::string b = r.get<std::string>("better", field + ".better", "");
    if (b != "higher" && b != "lower")
      r.fail(r.at("better"), field + ".better", "must be `higher` or `lower`, not `" + b + "`");
    t.higher_is_better = b == "higher";
    t.direction_given = true;
  }
  return t;
}

// Progress, time to collision, the planner's ok share and the speed ratio get better as they
// grow; every other metric as it shrinks.
bool higher_is_better_by_default(const std::string& key) {
  return key.rfind("progress", 0) == 0 || key.rfind("min_ttc", 0) == 0 || key.rfind("planner_ok_share", 0) == 0 ||
         key.rfind("mean_speed_ratio", 0) == 0;
}

// Every key a result can hold: each metric at each horizon, @full and @avg.
std::vector<std::string> all_metric_keys() {
  std::vector<std::string> keys;
  for (const MetricInfo& m : all_metrics()) {
    if (m.kind != MetricKind::open_loop) keys.push_back(std::string(m.name) + "@full");
    if (m.kind == MetricKind::extra) continue;
    for (const double h : kHorizonsS) keys.push_back(metric_key(m.name, h));
    if (m.kind == MetricKind::open_loop) keys.push_back(std::string(m.name) + "@avg");
  }
  return keys;
}

}  // namespace

Tolerance ToleranceTable::for_metric(const std::string& key) const {
  Tolerance t = default_tolerance;
  for (const auto& [pattern, tol] : rules)
    if (wildcard_match(pattern, key)) {
      t = tol;
      break;
    }
  // A rule without `better:` keeps the metric's own direction: `*@full: {abs: 0.01}` must not
  // turn a fall in progress into an improvement.
  if (!t.direction_given) t.higher_is_better = higher_is_better_by_default(key);
  return t;
}

ToleranceTable load_tolerances(const std::string& path) {
  const YamlReader r(path, load_yaml_file(path));
  if (!r.node().IsMap()) r.fail("(file)", "expected a mapping with `default` and `metrics`");
  r.only_keys({"default", "metrics"});
  ToleranceTable table;
  if (r.has("default")) {
    const YamlReader d(path, r.at("default"));
    table.default_tolerance = read_tolerance(d, "default", table.default_tolerance);
    if (table.default_tolerance.direction_given)
      d.fail(d.at("better"), "default.better",
             "one direction for every metric would make more collisions an improvement; give `better:` in "
             "the rules of the metrics it is meant for");
  }
  if (r.has("metrics")) {
    const YAML::Node metrics = r.at("metrics");
    if (!metrics.IsMap())
      r.fail(metrics, "metrics", "expected a mapping of metric pattern -> {abs, rel, better}");
    for (const auto& m : metrics) {
      const std::string name = m.first.Scalar();
      if (name.empty()) r.fail(m.first, "metrics", "an empty metric pattern");
      const Tolerance t = read_tolerance(YamlReader(path, m.second), "metrics." + name, table.default_tolerance);
      // Every metric has its own direction; `better:` may restate it, never turn it round (which
      // would make a worse L2 or more collisions an improvement).
      if (t.direction_given)
        for (const std::string& key : all_metric_keys())
          if (wildcard_match(name, key) && higher_is_better_by_default(key) != t.higher_is_better) {
            const YamlReader rule(path, m.second);
            rule.fail(rule.at("better"), "metrics." + name + ".better",
                      std::string(t.higher_is_better ? "higher" : "lower") + " turns " + key + " round (it gets better as it " +
                          (higher_is_better_by_default(key) ? "grows" : "shrinks") +
                          "), so a worse value would pass as an improvement");
          }
      table.rules.emplace_back(name, t);
    }
  }
  return table;
}

std::string describe_check(const CheckResult& c) {
  char value[32] = "not valid in this run";
  if (c.value) std::snprintf(value, sizeof value, "%.4g", *c.value);
  std::string bounds;
  char text[64];
  if (c.min) {
    std::snprintf(text, sizeof text, "min %g", *c.min);
    bounds += text;
  }
  if (c.max) {
    std::snprintf(text, sizeof text, "%smax %g", bounds.empty() ? "" : ", ", *c.max);
    bounds += text;
  }
  return c.metric + " = " + value + " (" + bounds + ")";
}

std::vector<std::string> failed_checks(const std::vector<ScenarioResult>& results) {
  std::vector<std::string> out;
  for (const ScenarioResult& r : results)
    for (const CheckResult& check : r.checks)
      if (!check.passed) out.push_back(scenario_key(r) + ": " + describe_check(check));
  return out;
}

int Comparison::exit_code() const {
  if (!failed_scenarios.empty()) return 2;
  const bool findings = !regressions.empty() || !failed_checks.empty() || !missing_scenarios.empty() ||
                        !missing_metrics.empty() ||
                        (!allow_new && (!new_scenarios.empty() || !new_metrics.empty()));
  return findings ? 1 : 0;
}

void check_baseline(const ResultsDocument& baseline, const std::string& policy,
                    const std::string& suite, const std::string& baseline_name) {
  const std::string& where = baseline_name;
  if (baseline.format.empty())
    throw Error(where +
                ": format: missing; a baseline is a results.json written by `bevsim regress "
                "--update-baseline` or `bevsim run` (format \"" +
                std::string(kResultsFormat) + "\")");
  if (baseline.policy != policy)
    throw Error(where + ": policy: the baseline is of policy `" + baseline.policy +
                "`, this run of `" + policy + "`; compare a policy with its own baseline");
  if (!suite.empty() && baseline.suite != suite)
    throw Error(where + ": suite: the baseline is of suite `" + baseline.suite +
                "`, this run of `" + suite + "`");
  if (baseline.scenarios.empty())
    throw Error(where +
                ": scenarios: the baseline has none, so it cannot gate anything; write one with "
                "--update-baseline");
  for (std::size_t i = 0; i < baseline.scenarios.size(); ++i) {
    const ScenarioResult& s = baseline.scenarios[i];
    if (s.status != "ok")
      throw Error(where + ": scenarios[" + std::to_string(i) + "] (" + scenario_key(s) +
                  "): status: the baseline holds a failed scenario; re-make the baseline");
    // A run that ends ok is scored: an entry without metrics would gate nothing, and under
    // --allow-new every metric of the run would pass as new.
    if (s.metrics.empty())
      throw Error(where + ": scenarios[" + std::to_string(i) + "] (" + scenario_key(s) +
                  "): metrics: missing or empty, so the baseline gates nothing for it; re-make the baseline");
  }
}

Comparison compare_results(const nlohmann::json& baseline_json, const nlohmann::json& current_json,
                           const ToleranceTable& tolerances, const CompareOptions& options) {
  const ResultsDocument baseline = results_from_json(baseline_json, options.baseline_name);
  check_result_metrics(baseline, options.baseline_name);
  const ResultsDocument current = results_from_json(current_json, "results");
  check_result_metrics(current, "results");
  check_baseline(baseline, current.policy, current.suite, options.baseline_name);
  Comparison c;
  c.allow_new = options.allow_new;
  const auto base = by_key(baseline);
  const auto now = by_key(current);
  std::set<std::size_t> rules_used;
  for (const auto& [key, s] : now) {
    if (s->status != "ok") {
      c.failed_scenarios.push_back(key + ": " + s->error);
      continue;
    }
    const auto it = base.find(key);
    if (it == base.end()) {
      c.new_scenarios.push_back(key);
      continue;
    }
    const std::map<std::string, double>& bm = it->second->metrics;
    const std::map<std::string, double>& cm = s->metrics;
    for (const auto& [metric, b] : bm) {
      const auto found = cm.find(metric);
      if (found == cm.end()) {
        c.missing_metrics.push_back(key + ": " + metric);
        continue;
      }
      const double v = found->second;
      for (std::size_t i = 0; i < tolerances.rules.size(); ++i)
        if (wildcard_match(tolerances.rules[i].first, metric)) {
          rules_used.insert(i);
          break;
        }
      const Tolerance t = tolerances.for_metric(metric);
      const double allowed = std::max(t.abs, t.rel * std::abs(b));
      const double worse_by = t.higher_is_better ? b - v : v - b;
      if (worse_by > allowed) {
        c.regressions.push_back({key, metric, b, v});
      } else if (-worse_by > allowed) {
        c.improvements.push_back({key, metric, b, v});
      }
    }
    for (const auto& [metric, v] : cm)
      if (!bm.count(metric)) c.new_metrics.push_back(key + ": " + metric);
  }
  for (const auto& [key, s] : base)
    if (!now.count(key)) c.missing_scenarios.push_back(key);
  c.failed_checks = failed_checks(current.scenarios);
  for (std::size_t i = 0; i < tolerances.rules.size(); ++i)
    if (!rules_used.count(i)) c.unused_rules.push_back(tolerances.rules[i].first);
  return c;
}

std::string format_comparison(const Comparison& c) {
  std::ostringstream out;
  auto table = [&](const char* title, const std::vector<MetricChange>& rows) {
    if (rows.empty()) return;
    out << title << " (" << rows.size() << "):\n";
    out << "  scenario                         metric           baseline      current\n";
    for (const MetricChange& m : rows) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-32s %-14s %10.4f   %10.4f\n", m.scenario.c_str(), m.metric.c_str(),
                    m.baseline, m.current);
      out << line;
    }
  };
  table("REGRESSIONS", c.regressions);
  table("improvements", c.improvements);
  auto list = [&](const std::string& title, const std::vector<std::string>& items) {
    if (items.empty()) return;
    out << title << " (" << items.size() << "):\n";
    for (const auto& s : items) out << "  " << s << "\n";
  };
  const std::string new_note =
      c.allow_new ? " (allowed by --allow-new)" : " (a finding; --allow-new accepts them)";
  list("FAILED scenarios", c.failed_scenarios);
  list("FAILED checks (the scenarios' `checks:`)", c.failed_checks);
  list("MISSING scenarios (in the baseline, not in the run)", c.missing_scenarios);
  list("MISSING metrics (in the baseline, not in the run's results)", c.missing_metrics);
  list("new scenarios (not in the baseline, not compared)" + new_note, c.new_scenarios);
  list("new metrics (not in the baseline, not compared)" + new_note, c.new_metrics);
  list("note: tolerance rules that matched no metric", c.unused_rules);
  out << "regress: " << c.regressions.size() << " regression(s), " << c.failed_checks.size()
      << " failed check(s), " << c.improvements.size()
      << " improvement(s), " << c.missing_scenarios.size() << " missing scenario(s), "
      << c.missing_metrics.size() << " missing metric(s), " << c.new_scenarios.size()
      << " new scenario(s), " << c.new_metrics.size() << " new metric(s), "
      << c.failed_scenarios.size() << " failed\n";
  return out.str();
}

std::string junit_xml(const nlohmann::json& current, const Comparison& c, const std::string& suite_name) {
  const ResultsDocument doc = results_from_json(current, "results");
  // Every finding of a scenario goes into its testcase's <failure>.
  std::map<std::string, std::vector<std::string>> findings;
  for (const MetricChange& m : c.regressions) {
    std::ostringstream msg;
    msg << m.metric << ": " << m.baseline << " -> " << m.current;
    findings[m.scenario].push_back(msg.str());
  }
  auto per_scenario = [&](const std::vector<std::string>& items, const std::string& what) {
    for (const std::string& item : items) {
      const std::size_t colon = item.find(": ");
      findings[item.substr(0, colon)].push_back(item.substr(colon + 2) + ": " + what);
    }
  };
  per_scenario(c.missing_metrics, "missing from the results");
  per_scenario(c.failed_checks, "check failed");
  if (!c.allow_new) per_scenario(c.new_metrics, "not in the baseline");
  for (const std::string& key : c.missing_scenarios)
    findings[key].push_back("in the baseline, missing from the run");
  if (!c.allow_new)
    for (const std::string& key : c.new_scenarios) findings[key].push_back("not in the baseline");
  std::map<std::string, const ScenarioResult*> cases_of = by_key(doc);
  for (const std::string& key : c.missing_scenarios) cases_of.emplace(key, nullptr);
  int failures = 0, errors = 0;
  std::ostringstream cases;
  for (const auto& [key, s] : cases_of) {
    cases << "    <testcase classname=\"bevsim." << markup_escape(suite_name) << "\" name=\"" << markup_escape(key) << "\">\n";
    if (s && s->status != "ok") {
      ++errors;
      cases << "      <error message=\"" << markup_escape(s->error.empty() ? "failed" : s->error)
            << "\"/>\n";
    } else if (findings.count(key)) {
      ++failures;
      std::string msg;
      for (const std::string& f : findings[key]) msg += f + "; ";
      cases << "      <failure message=\"" << markup_escape(msg) << "\"/>\n";
    }
    cases << "    </testcase>\n";
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\""
      << markup_escape(suite_name) << "\" tests=\"" << cases_of.size() << "\" failures=\""
      << failures << "\" errors=\"" << errors << "\">\n"
      << cases.str() << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

nlohmann::json merge_results(const std::vector<std::pair<std::string, nlohmann::json>>& documents) {
  if (documents.empty()) throw Error("merge: no results files given");
  std::map<std::pair<std::string, int>, std::pair<ScenarioResult, std::string>> scenarios;
  const std::string& first = documents.front().first;
  std::string suite, policy;
  nlohmann::json settings;
  for (std::size_t d = 0; d < documents.size(); ++d) {
    const auto& [file, json] = documents[d];
    const ResultsDocument doc = results_from_json(json, file);
    check_result_metrics(doc, file);
    if (doc.policy.empty()) throw Error(file + ": policy: missing; merge keeps the policy of its inputs");
    if (d == 0) {
      suite = doc.suite;
      policy = doc.policy;
      settings = doc.settings;
    }
    if (doc.settings.is_null() != settings.is_null())
      throw Error(file + ": settings: " + (doc.settings.is_null() ? "missing, but " + first + " records them"
                                                                  : "recorded, but missing in " + first) +
                  "; shards must be closed-loop runs (`run`, `regress`) of one bevsim version, and "
                  "eval-open results record no settings");
    check_same_settings(doc.settings, file, settings, first);
    if (doc.suite != suite)
      throw Error(file + ": suite: `" + doc.suite + "` differs from `" + suite + "` of " + first);
    if (doc.policy != policy)
      throw Error(file + ": policy: `" + doc.policy + "` differs from `" + policy + "` of " +
                  first);
    for (const ScenarioResult& r : doc.scenarios) {
      const auto [it, added] =
          scenarios.emplace(std::make_pair(r.name, r.seed), std::make_pair(r, file));
      if (!added)
        throw Error(file + ": scenario " + r.name + " seed " + std::to_string(r.seed) +
                    " is also in " + it->second.second + "; shards must not overlap");
    }
  }
  std::vector<ScenarioResult> results;
  for (const auto& [key, entry] : scenarios) results.push_back(entry.first);
  return results_document(suite, policy, results, settings);
}

}  // namespace bevsim::tools
