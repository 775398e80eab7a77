// Loading the report's inputs: results.json files, their run.json provenance and the
// per-scenario trajectory traces.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "agent/prediction.hpp"
#include "sim/score/metrics.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/common.hpp"
#include "tools/report/parts.hpp"
#include "tools/training.hpp"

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
  const json doc = read_json_file(results_path, "results file");
  ReportInput in;
  in.results_path = results_path;
  // The same checks as every reader of results.json: format, types of every field (a metric that
  // is a string is an error, never dropped), no (name, seed) twice.
  ResultsDocument parsed = results_from_json(doc, results_path);
  check_result_metrics(parsed, results_path);
  in.policy = parsed.policy;
  in.suite = parsed.suite;
  in.settings = parsed.settings;
  in.scenarios = std::move(parsed.scenarios);
  if (in.policy.empty()) in.policy = in.scenarios.empty() || in.scenarios[0].policy.empty() ? "unknown" : in.scenarios[0].policy;
  in.summary = summary_metrics(doc, results_path);
  const std::string run_path = (fs::path(results_path).parent_path() / "run.json").string();
  std::error_code ec;
  if (fs::exists(run_path, ec)) {
    in.provenance = read_json_file(run_path, "run.json");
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
  // A name that is not a plain file name (eval-open's "scenario:ego", or a hostile "../x") has no
  // trace: never read outside the results folder.
  if (!file_name_problem(name).empty()) return std::nullopt;
  const std::string path = trace_path(results_path, name, seed);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const json j = read_json_file(path, "trajectory file");
  if (!j.is_object()) throw Error(path + ": expected a JSON object");
  TrajectoryTrace t;
  auto text = [&](const char* key, const std::string& fallback) {
    if (!j.contains(key)) return fallback;
    if (!j.at(key).is_string())
      throw Error(path + ": " + key + ": expected a string, got " + j.at(key).dump());
    return j.at(key).get<std::string>();
  };
  t.name = text("name", name);
  t.policy = text("policy", "");
  t.scenario_file = text("scenario_file", "");
  t.seed = seed;
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_integer())
      throw Error(path + ": seed: expected an integer, got " + j.at("seed").dump());
    t.seed = j.at("seed").get<int>();
  }
  try {
    if (j.contains("events")) t.events = events_from_json(j.at("events"));
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  t.ego_path = read_path(j, "ego_path", path);
  t.reference_path = read_path(j, "reference_path", path);
  return t;
}

bool is_prediction_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const json doc = json::parse(read_file(path));
    return doc.is_object() && doc.value("format", json()) == "bevsim-prediction-1";
  } catch (const std::exception&) {
    return false;
  }
}

PredictionInput load_prediction_input(const std::string& path) {
  const json doc = read_json_file(path, "prediction file");
  auto bad = [&](const std::string& field, const std::string& why) -> void {
    throw Error(path + ": " + field + ": " + why);
  };
  if (!doc.is_object() || doc.value("format", json()) != "bevsim-prediction-1")
    bad("format", "not a prediction.json of `bevsim predict` (format bevsim-prediction-1)");
  PredictionInput in;
  in.path = path;
  auto text = [&](const char* key) {
    if (!doc.contains(key) || !doc.at(key).is_string()) bad(key, "expected a string");
    return doc.at(key).get<std::string>();
  };
  in.label = text("suite") + " (" + text("model") + ", " + text("actions") + " actions)";
  if (!doc.contains("horizon_s") || !doc.at("horizon_s").is_number()) bad("horizon_s", "expected a number of seconds");
  if (!doc.contains("horizons_s") || !doc.at("horizons_s").is_array() || doc.at("horizons_s").empty())
    bad("horizons_s", "expected a non-empty list");
  std::set<std::string> horizon_labels;
  for (const json& h : doc.at("horizons_s")) {
    if (!h.is_number() || !(h.get<double>() > 0.0)) bad("horizons_s", "expected positive numbers of seconds");
    in.horizons_s.push_back(h.get<double>());
    horizon_labels.insert(agent::prediction_horizon_label(h.get<double>()));
  }
  if (!doc.contains("methods") || !doc.at("methods").is_array() || doc.at("methods").empty())
    bad("methods", "expected a non-empty list");
  for (const json& m : doc.at("methods")) {
    if (!m.is_string() || m.get<std::string>().empty()) bad("methods", "expected names");
    if (std::find(in.methods.begin(), in.methods.end(), m.get<std::string>()) != in.methods.end())
      bad("methods", "`" + m.get<std::string>() + "` is listed twice");
    in.methods.push_back(m.get<std::string>());
  }
  // Every score: a known method, a known measure at a scored horizon, and a value in range
  // (IoU in [0, 1], MSE >= 0).
  auto check_scores = [&](const json& scores, const std::string& where, bool every_method) {
    if (!scores.is_object()) bad(where, "expected an object of method -> scores");
    for (const std::string& m : in.methods)
      if (every_method && !scores.contains(m)) bad(where + "." + m, "missing");
    for (const auto& [method, keys] : scores.items()) {
      if (method == "scenes" && !every_method) continue;  // the summary's scene count
      if (std::find(in.methods.begin(), in.methods.end(), method) == in.methods.end())
        bad(where + "." + method, "not one of the file's methods");
      if (!keys.is_object()) bad(where + "." + method, "expected an object");
      for (const auto& [key, value] : keys.items()) {
        const std::string field = where + "." + method + "." + key;
        const std::size_t at = key.find('@');
        const std::string measure = key.substr(0, at);
        if (at == std::string::npos || (measure != "IoU" && measure != "MSE" && measure != "SignalIoU") ||
            !horizon_labels.count(key.substr(at + 1)))
          bad(field, "not a score of this file (IoU, MSE or SignalIoU at one of horizons_s)");
        if (!value.is_number()) bad(field, "expected a number");
        const double v = value.get<double>();
        if (!(v >= 0.0) || (measure != "MSE" && v > 1.0))
          bad(field, "out of range (" + std::string(measure == "MSE" ? "MSE >= 0" : "IoU in [0, 1]") + ")");
      }
    }
  };
  if (!doc.contains("summary") || !doc.at("summary").is_object()) bad("summary", "expected an object");
  const json& summary = doc.at("summary");
  if (!summary.contains("scenes") || !summary.at("scenes").is_number_unsigned())
    bad("summary.scenes", "expected a count");
  check_scores(summary, "summary", false);
  for (const std::string& m : in.methods)
    if (summary.contains(m))
      for (const auto& [key, value] : summary.at(m).items()) in.summary[m][key] = value.get<double>();
  if (!doc.contains("scenes") || !doc.at("scenes").is_array()) bad("scenes", "expected a list");
  in.scenes = doc.at("scenes").size();
  if (in.scenes == 0) bad("scenes", "the file has none, so there is nothing to report");
  if (summary.at("scenes").get<std::size_t>() != in.scenes)
    bad("summary.scenes", "says " + summary.at("scenes").dump() + ", the file has " + std::to_string(in.scenes));
  for (std::size_t i = 0; i < in.scenes; ++i) {
    const json& scene = doc.at("scenes")[i];
    const std::string where = "scenes[" + std::to_string(i) + "]";
    if (!scene.is_object()) bad(where, "expected an object");
    if (!scene.contains("scenario") || !scene.at("scenario").is_string()) bad(where + ".scenario", "expected a string");
    if (!scene.contains("seed") || !scene.at("seed").is_number_unsigned()) bad(where + ".seed", "expected an integer >= 0");
    if (!scene.contains("metrics")) bad(where + ".metrics", "missing");
    check_scores(scene.at("metrics"), where + ".metrics", true);
    if (scene.contains("strip") && !scene.at("strip").is_null()) {
      if (!scene.at("strip").is_string()) bad(where + ".strip", "expected a file name");
      in.strips.push_back(scene.at("strip").get<std::string>());
    }
  }
  return in;
}

namespace {

// The first line of a file, without reading the rest (a curves file of a long run is large).
std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

bool is_curves_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  const std::string line = first_line(path);
  return line == kTrainCurvesHeader || line == kFinetuneCurvesHeader;
}

CurvesInput load_curves_input(const std::string& path) {
  std::istringstream in(read_regular_file(path, "curves file"));
  std::string line;
  std::getline(in, line);
  CurvesInput out;
  out.path = path;
  if (line == kTrainCurvesHeader) {
    out.kind = "train";
  } else if (line == kFinetuneCurvesHeader) {
    out.kind = "finetune";
  } else {
    throw Error(path + ":1: not a curves file of `bevsim train` or `bevsim finetune` (its first line is `" +
                line.substr(0, 80) + "`)");
  }
  const std::vector<std::string> columns = [&] {
    std::vector<std::string> c;
    std::stringstream ls(out.kind == "train" ? kTrainCurvesHeader : kFinetuneCurvesHeader);
    for (std::string f; std::getline(ls, f, ',');) c.push_back(f);
    return c;
  }();
  auto index_of = [&](const char* name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  // Per step, the values of one series (finetune evaluations are means over the suite's rows).
  std::map<std::string, std::map<double, std::pair<double, int>>> sums;
  auto add = [&](const std::string& series, double step, double v) {
    auto& cell = sums[series][step];
    cell.first += v;
    ++cell.second;
  };
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (fields.size() != columns.size())
      throw Error(where + std::to_string(fields.size()) + " fields, expected " + std::to_string(columns.size()) +
                  " (" + columns.front() + ", ..., " + columns.back() + ")");
    // An empty field is a value the run did not have (a failed rollout's CR); others must parse.
    auto value = [&](const char* name) -> std::optional<double> {
      const std::string& text = fields[index_of(name)];
      if (text.empty()) return std::nullopt;
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (*end != '\0' || !std::isfinite(v)) throw Error(where + name + ": `" + text + "` is not a finite number");
      return v;
    };
    const std::optional<double> step = value("step");
    if (!step || *step < 0) throw Error(where + "step: expected a step number >= 0");
    const std::string kind = fields[1];
    if (out.kind == "train") {
      if (kind != "train" && kind != "val") throw Error(where + "split: `" + kind + "` is neither train nor val");
      for (const char* measure : {"decision_mse", "prediction_mse"})
        if (const auto v = value(measure)) add(std::string(measure) + "/" + kind, *step, *v);
    } else {
      if (kind != "rollout" && kind != "eval") throw Error(where + "kind: `" + kind + "` is neither rollout nor eval");
      for (const char* measure : {"cr", "orda", "progress_m", "decision_mse", "prediction_mse"})
        if (const auto v = value(measure)) add(std::string(measure) + "/" + kind, *step, *v);
    }
  }
  auto series = [&](const std::string& key, const std::string& label) {
    CurvesInput::Series s;
    s.label = label;
    for (const auto& [step, cell] : sums[key]) s.points.emplace_back(step, cell.first / cell.second);
    return s;
  };
  if (out.kind == "train") {
    out.plots.push_back({"decision MSE ((10 m)^2)", "MSE", std::nullopt,
                         {series("decision_mse/train", "train"), series("decision_mse/val", "val")}});
    out.plots.push_back({"prediction MSE", "MSE", std::nullopt,
                         {series("prediction_mse/train", "train"), series("prediction_mse/val", "val")}});
  } else {
    out.plots.push_back({"closed loop, suite mean at each evaluation", "share", 1.0,
                         {series("cr/eval", "CR"), series("orda/eval", "ORda")}});
    out.plots.push_back({"progress along the route, suite mean at each evaluation", "m", std::nullopt,
                         {series("progress_m/eval", "progress")}});
    out.plots.push_back({"rollout losses (DAgger decision MSE, prediction MSE x 100)", "MSE", std::nullopt,
                         {series("decision_mse/rollout", "decision"), series("prediction_mse/rollout", "prediction")}});
    for (CurvesInput::Series& s : out.plots.back().series)
      if (s.label == "prediction")
        for (auto& p : s.points) p.second *= 100.0;
  }
  return out;
}

}  // namespace bevsim::tools
