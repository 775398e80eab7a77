#include "tools/regress.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "sim/world/error.hpp"
#include "sim/world/results.hpp"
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

std::string scenario_key(const nlohmann::json& s) {
  return s.at("name").get<std::string>() + " seed=" + std::to_string(s.at("seed").get<int>());
}

std::map<std::string, nlohmann::json> by_scenario(const nlohmann::json& doc, const char* what) {
  std::map<std::string, nlohmann::json> out;
  if (!doc.is_object() || !doc.contains("scenarios") || !doc["scenarios"].is_array())
    throw Error(std::string(what) + ": not a bevsim results document (no `scenarios` array)");
  for (const auto& s : doc["scenarios"]) {
    if (!s.contains("name") || !s.contains("seed")) throw Error(std::string(what) + ": a scenario lacks name or seed");
    out[scenario_key(s)] = s;
  }
  return out;
}

Tolerance read_tolerance(const std::string& file, const YAML::Node& node, const std::string& field, Tolerance t) {
  auto fail = [&](const YAML::Node& at, const std::string& f, const std::string& why) {
    throw Error(file + ":" + std::to_string(at.Mark().line + 1) + ": " + f + ": " + why);
  };
  if (!node.IsMap()) fail(node, field, "expected {abs, rel, better}");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "abs" || key == "rel") {
      double v = 0.0;
      try {
        v = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        fail(kv.second, field + "." + key, "expected a number");
      }
      if (!std::isfinite(v) || v < 0.0) fail(kv.second, field + "." + key, "must be >= 0");
      (key == "abs" ? t.abs : t.rel) = v;
    } else if (key == "better") {
      const std::string b = kv.second.as<std::string>();
      if (b != "higher" && b != "lower") fail(kv.second, field + ".better", "must be `higher` or `lower`");
      t.higher_is_better = b == "higher";
    } else {
      fail(kv.first, field + "." + key, "unknown field");
    }
  }
  return t;
}

// Progress and time to collision get better as they grow; every other metric as it shrinks.
bool higher_is_better_by_default(const std::string& key) {
  return key.rfind("progress", 0) == 0 || key.rfind("min_ttc", 0) == 0;
}

}  // namespace

Tolerance ToleranceTable::for_metric(const std::string& key) const {
  for (const auto& [pattern, tol] : rules)
    if (wildcard_match(pattern, key)) return tol;
  Tolerance t = default_tolerance;
  t.higher_is_better = higher_is_better_by_default(key);
  return t;
}

ToleranceTable load_tolerances(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot read file");
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": (syntax): " + e.msg);
  }
  ToleranceTable table;
  if (!root.IsMap()) throw Error(path + ":1: (file): expected a mapping with `default` and `metrics`");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "default") {
      table.default_tolerance = read_tolerance(path, kv.second, "default", table.default_tolerance);
    } else if (key == "metrics") {
      if (!kv.second.IsMap())
        throw Error(path + ":" + std::to_string(kv.second.Mark().line + 1) + ": metrics: expected a mapping");
      for (const auto& m : kv.second) {
        const std::string name = m.first.as<std::string>();
        Tolerance base = table.default_tolerance;
        base.higher_is_better = higher_is_better_by_default(name);
        table.rules.emplace_back(name, read_tolerance(path, m.second, "metrics." + name, base));
      }
    } else {
      throw Error(path + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + key + ": unknown field");
    }
  }
  return table;
}

int Comparison::exit_code() const {
  if (!failed_scenarios.empty()) return 2;
  return regressions.empty() ? 0 : 1;
}

Comparison compare_results(const nlohmann::json& baseline, const nlohmann::json& current,
                           const ToleranceTable& tolerances) {
  Comparison c;
  const auto base = by_scenario(baseline, "baseline");
  const auto now = by_scenario(current, "results");
  for (const auto& [key, s] : now) {
    if (s.value("status", "ok") != "ok") {
      c.failed_scenarios.push_back(key + ": " + s.value("error", ""));
      continue;
    }
    const auto it = base.find(key);
    if (it == base.end()) {
      c.new_scenarios.push_back(key);
      continue;
    }
    const nlohmann::json& bm = it->second.value("metrics", nlohmann::json::object());
    const nlohmann::json& cm = s.value("metrics", nlohmann::json::object());
    for (const auto& [metric, bv] : bm.items()) {
      if (!bv.is_number()) continue;
      if (!cm.contains(metric) || !cm[metric].is_number()) {
        c.missing_metrics.push_back(key + ": " + metric);
        continue;
      }
      const double b = bv.get<double>(), v = cm[metric].get<double>();
      const Tolerance t = tolerances.for_metric(metric);
      const double allowed = std::max(t.abs, t.rel * std::abs(b));
      const double worse_by = t.higher_is_better ? b - v : v - b;
      if (worse_by > allowed) {
        c.regressions.push_back({key, metric, b, v});
      } else if (-worse_by > allowed) {
        c.improvements.push_back({key, metric, b, v});
      }
    }
  }
  for (const auto& [key, s] : base)
    if (!now.count(key)) c.missing_scenarios.push_back(key);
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
  auto list = [&](const char* title, const std::vector<std::string>& items) {
    if (items.empty()) return;
    out << title << " (" << items.size() << "):\n";
    for (const auto& s : items) out << "  " << s << "\n";
  };
  list("FAILED scenarios", c.failed_scenarios);
  list("new scenarios (not in the baseline)", c.new_scenarios);
  list("missing scenarios (in the baseline only)", c.missing_scenarios);
  list("metrics missing from the results", c.missing_metrics);
  out << "regress: " << c.regressions.size() << " regression(s), " << c.improvements.size() << " improvement(s), "
      << c.new_scenarios.size() << " new, " << c.missing_scenarios.size() << " missing, "
      << c.failed_scenarios.size() << " failed\n";
  return out.str();
}


std::string junit_xml(const nlohmann::json& current, const Comparison& c, const std::string& suite_name) {
  std::map<std::string, std::vector<const MetricChange*>> regressions;
  for (const MetricChange& m : c.regressions) regressions[m.scenario].push_back(&m);
  const auto now = by_scenario(current, "results");
  int failures = 0, errors = 0;
  std::ostringstream cases;
  for (const auto& [key, s] : now) {
    cases << "    <testcase classname=\"bevsim." << markup_escape(suite_name) << "\" name=\"" << markup_escape(key) << "\">\n";
    if (s.value("status", "ok") != "ok") {
      ++errors;
      cases << "      <error message=\"" << markup_escape(s.value("error", "failed")) << "\"/>\n";
    } else if (regressions.count(key)) {
      ++failures;
      std::ostringstream msg;
      for (const MetricChange* m : regressions[key])
        msg << m->metric << ": " << m->baseline << " -> " << m->current << "; ";
      cases << "      <failure message=\"" << markup_escape(msg.str()) << "\"/>\n";
    }
    cases << "    </testcase>\n";
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n  <testsuite name=\"" << markup_escape(suite_name)
      << "\" tests=\"" << now.size() << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n"
      << cases.str() << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

nlohmann::json merge_results(const std::vector<std::pair<std::string, nlohmann::json>>& documents) {
  if (documents.empty()) throw Error("merge: no results files given");
  std::map<std::pair<std::string, int>, nlohmann::json> scenarios;
  std::string suite, policy;
  for (const auto& [file, doc] : documents) {
    by_scenario(doc, file.c_str());  // validates the shape
    const std::string s = doc.value("suite", ""), p = doc.value("policy", "");
    if (suite.empty()) suite = s;
    if (policy.empty()) policy = p;
    if (s != suite) throw Error(file + ": suite `" + s + "` differs from `" + suite + "` of the other files");
    if (p != policy) throw Error(file + ": policy `" + p + "` differs from `" + policy + "` of the other files");
    for (const auto& entry : doc["scenarios"]) {
      const auto key = std::make_pair(entry["name"].get<std::string>(), entry["seed"].get<int>());
      if (scenarios.count(key))
        throw Error(file + ": scenario " + key.first + " seed " + std::to_string(key.second) +
                    " appears in more than one file");
      scenarios[key] = entry;
    }
  }
  std::vector<ScenarioResult> results;
  for (const auto& [key, entry] : scenarios) results.push_back(scenario_result_from_json(entry));
  return results_document(suite, policy, results);
}

}  // namespace bevsim::tools
