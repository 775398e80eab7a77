// Loading the report's inputs: results.json files, their run.json provenance and the
// per-scenario trajectory traces.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "sim/score/metrics.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/common.hpp"
#include "tools/report/parts.hpp"

namespace bevsim::tools {

using namespace report_detail;
namespace fs = std::filesystem;

std::map<std::string, double> summary_metrics(const json& doc, const std::string& where) {
  std::map<std::string, double> out;
  const json* metrics = nullptr;
  if (doc.contains("summary") && doc.at("summary").is_object() && doc.at("summary").contains("metrics"))
    metrics = &doc.at("summary").at("metrics");
  if (metrics) {
    if (!metrics->is_object()) throw Error(where + ": summary.metrics: expected an object of metric key -> value");
    for (const auto& [key, v] : metrics->items()) {
      const std::string field = where + ": summary.metrics." + key;
      if (v.is_number()) {
        out[key] = v.get<double>();
      } else if (v.is_object() && v.contains("value")) {
        if (v.contains("valid") && v.at("valid").is_boolean() && !v.at("valid").get<bool>()) continue;
        if (v.at("value").is_null()) continue;
        if (!v.at("value").is_number()) throw Error(field + ".value: expected a number or null");
        out[key] = v.at("value").get<double>();
      } else if (!v.is_null()) {
        throw Error(field + ": expected a number or an object with \"value\"");
      }
      if (out.count(key) && !std::isfinite(out[key])) throw Error(field + ": not finite");
    }
    return out;
  }
  // No summary: the mean over the scenarios that have each key, as sim/score/metrics.hpp summarize().
  std::map<std::string, std::pair<double, int>> sums;
  if (doc.contains("scenarios") && doc.at("scenarios").is_array())
    for (const json& s : doc.at("scenarios"))
      if (s.is_object() && s.contains("metrics") && s.at("metrics").is_object())
        for (const auto& [key, v] : s.at("metrics").items())
          if (v.is_number() && std::isfinite(v.get<double>())) {
            sums[key].first += v.get<double>();
            sums[key].second += 1;
          }
  for (const auto& [key, sum] : sums) out[key] = sum.first / sum.second;
  return out;
}

ReportInput load_report_input(const std::string& results_path) {
  const json doc = parse_json_file(results_path, "results file");
  ReportInput in;
  in.results_path = results_path;
  if (!doc.is_object()) throw Error(results_path + ": not a bevsim results document (expected a JSON object)");
  if (doc.contains("format")) {
    const json& f = doc.at("format");
    if (!f.is_string() || f.get<std::string>().rfind("bevsim-", 0) != 0)
      throw Error(results_path + ": format: expected \"bevsim-results-1\", got " + f.dump());
  }
  if (!doc.contains("scenarios") || !doc.at("scenarios").is_array())
    throw Error(results_path + ": scenarios: missing or not a list; not a bevsim results file");
  for (const char* key : {"policy", "suite"})
    if (doc.contains(key) && !doc.at(key).is_string())
      throw Error(results_path + ": " + key + ": expected a string");
  in.policy = doc.value("policy", "");
  in.suite = doc.value("suite", "");
  const json& scenarios = doc.at("scenarios");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    try {
      if (!scenarios[i].is_object()) throw Error("expected an object");
      in.scenarios.push_back(scenario_result_from_json(scenarios[i]));
    } catch (const Error& e) {
      throw Error(results_path + ": scenarios[" + std::to_string(i) + "]: " + e.what());
    }
  }
  if (in.policy.empty()) in.policy = in.scenarios.empty() || in.scenarios[0].policy.empty() ? "unknown" : in.scenarios[0].policy;
  in.summary = summary_metrics(doc, results_path);
  const std::string run_path = (fs::path(results_path).parent_path() / "run.json").string();
  std::error_code ec;
  if (fs::exists(run_path, ec)) {
    in.provenance = parse_json_file(run_path, "run.json");
    if (!in.provenance.is_object()) throw Error(run_path + ": expected a JSON object");
  }
  in.label = in.policy;
  return in;
}

std::vector<std::string> unique_labels(const std::vector<ReportInput>& inputs) {
  std::vector<std::string> labels;
  for (const ReportInput& in : inputs) {
    int same = 0;
    for (const ReportInput& other : inputs) same += other.policy == in.policy;
    std::string folder = fs::path(in.results_path).parent_path().filename().string();
    labels.push_back(same > 1 && !folder.empty() ? in.policy + " (" + folder + ")" : in.policy);
  }
  // Still ambiguous (same policy, same folder name): number them.
  for (std::size_t i = 0; i < labels.size(); ++i) {
    int n = 1;
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      if (labels[j] == labels[i]) labels[j] += " #" + std::to_string(++n);
    if (n > 1) labels[i] += " #1";
  }
  return labels;
}

std::optional<TrajectoryTrace> load_trajectory(const std::string& results_path, const std::string& name, int seed) {
  const std::string path = trace_path(results_path, name, seed);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const json j = parse_json_file(path, "trajectory file");
  if (!j.is_object()) throw Error(path + ": expected a JSON object");
  TrajectoryTrace t;
  try {
    t.name = j.value("name", name);
    t.seed = j.value("seed", seed);
    t.policy = j.value("policy", "");
    t.scenario_file = j.value("scenario_file", "");
    if (j.contains("events")) {
      if (!j.at("events").is_array()) throw Error("events: expected a list");
      for (const json& e : j.at("events"))
        t.events.push_back({e.value("type", ""), e.value("t", 0.0), e.value("actor", ""), e.value("detail", ""),
                            e.value("x", 0.0), e.value("y", 0.0)});
    }
  } catch (const json::exception& e) {
    throw Error(path + ": " + e.what());
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  t.ego_path = read_path(j, "ego_path", path);
  t.reference_path = read_path(j, "reference_path", path);
  return t;
}

}  // namespace bevsim::tools
