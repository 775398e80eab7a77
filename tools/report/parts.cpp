// The text helpers and provenance rows that the report's page writers share.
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
#include "agent/prediction.hpp"
#include "tools/report/parts.hpp"

namespace bevsim::tools::report_detail {
namespace fs = std::filesystem;

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", round_metric(v));
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string md_escape(const std::string& s) {
  // Markdown renders inline HTML, so a policy or suite name of `<script>...` from a results file
  // must not reach report.md as markup; a line break would end the table row or paragraph.
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out.empty() ? "_" : out;
}

std::string unit_label(const std::string& metric) {
  const std::string unit = metric_info(metric).unit;
  return unit == "1" ? "share" : unit;
}

std::string column_title(std::size_t c) {
  if (c == kPaperAverageColumn) return "Average";
  if (c == kPaperFullColumn) return "@full";
  char buf[16];
  std::snprintf(buf, sizeof buf, "@%gs", kPaperHorizonsS[c]);
  return buf;
}

std::string trace_path(const std::string& results_path, const std::string& name, int seed) {
  return (fs::path(results_path).parent_path() / trajectory_file(name, seed)).string();
}

std::vector<Vec2> read_path(const json& j, const std::string& field, const std::string& where) {
  std::vector<Vec2> out;
  if (!j.contains(field)) return out;
  const json& a = j.at(field);
  if (!a.is_array()) throw Error(where + ": " + field + ": expected a list of [x, y]");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& p = a[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw Error(where + ": " + field + "[" + std::to_string(i) + "]: expected [x, y] numbers");
    const Vec2 v(p[0].get<double>(), p[1].get<double>());
    // Log readers take positions within 1e10 m (sim/log/reader.cpp); no run goes farther.
    if (!(std::abs(v.x()) <= 1e10 && std::abs(v.y()) <= 1e10))
      throw Error(where + ": " + field + "[" + std::to_string(i) + "]: not a position within 1e10 m");
    out.push_back(v);
  }
  return out;
}

std::string provenance_field(const json& run, const std::string& key) {
  if (!run.is_object() || !run.contains(key) || run.at(key).is_null()) return "—";
  const json& v = run.at(key);
  if (v.is_string()) return v.get<std::string>().empty() ? "—" : v.get<std::string>();
  if (key == "wall_s" && v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f s", v.get<double>());
    return buf;
  }
  if (key == "seeds" && v.is_array()) {
    // One seed per suite item: the distinct ones say what was run.
    std::set<long> seeds;
    for (const json& e : v)
      if (e.is_number_integer()) seeds.insert(e.get<long>());
    std::string out;
    for (long seed : seeds) out += (out.empty() ? "" : ", ") + std::to_string(seed);
    return out.empty() ? "—" : out;
  }
  if (v.is_array()) {
    std::string out;
    for (const json& e : v) out += (out.empty() ? "" : ", ") + (e.is_string() ? e.get<std::string>() : e.dump());
    return out.empty() ? "—" : out;
  }
  return v.dump();
}

std::string model_hash(const json& run) {
  for (const char* key : {"model_hash", "checkpoint_hash", "model_checkpoint_hash"}) {
    const std::string v = provenance_field(run, key);
    if (v != "—") return v;
  }
  return "—";
}

std::vector<ProvenanceRow> provenance_rows() {
  return {
      {"results file", [](const ReportInput& in) { return in.results_path; }},
      {"suite", [](const ReportInput& in) { return in.suite.empty() ? "—" : in.suite; }},
      {"suite file", [](const ReportInput& in) { return provenance_field(in.provenance, "input"); }},
      {"policy spec", [](const ReportInput& in) { return provenance_field(in.provenance, "policy"); }},
      {"model checkpoint hash", [](const ReportInput& in) { return model_hash(in.provenance); }},
      {"seeds", [](const ReportInput& in) { return provenance_field(in.provenance, "seeds"); }},
      {"wall time", [](const ReportInput& in) { return provenance_field(in.provenance, "wall_s"); }},
      {"bevsim version", [](const ReportInput& in) { return provenance_field(in.provenance, "bevsim_version"); }},
      {"git commit", [](const ReportInput& in) { return provenance_field(in.provenance, "git_commit"); }},
      {"SUMO version", [](const ReportInput& in) { return provenance_field(in.provenance, "sumo_version"); }},
      {"host", [](const ReportInput& in) { return provenance_field(in.provenance, "host"); }},
      {"started at", [](const ReportInput& in) { return provenance_field(in.provenance, "started_at"); }},
  };
}

std::vector<std::string> scenario_columns(const std::vector<ReportInput>& inputs) {
  static const char* preferred[] = {"L2@full", "CR@full", "OR@full", "ORda@full", "progress@full",
                                    "max_jerk@full", "ADE@avg", "FDE@avg", "ADR@avg", "FDR@avg"};
  std::vector<std::string> out;
  for (const char* key : preferred) {
    bool any = false;
    for (const ReportInput& in : inputs)
      for (const ScenarioResult& r : in.scenarios) any = any || r.metrics.count(key);
    if (any) out.push_back(key);
  }
  return out;
}

int collision_count(const ScenarioResult& r) {
  int n = 0;
  for (const RunEvent& e : r.events) n += e.type == "collision";
  return n;
}

std::string join_labels(const std::vector<ReportInput>& inputs) {
  std::string out;
  for (const ReportInput& in : inputs) out += (out.empty() ? "" : ", ") + in.label;
  return out;
}

std::string suites_text(const std::vector<ReportInput>& inputs) {
  std::set<std::string> names;
  for (const ReportInput& in : inputs) names.insert(in.suite.empty() ? "?" : in.suite);
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

DrivingRecord driving_record(const std::vector<ReportInput>& inputs) {
  static const std::pair<const char*, const char*> keys[] = {
      {"progress@full", "progress (m)"},
      {"planner_ok_share@full", "planner ok"},
      {"planner_soft_share@full", "soft"},
      {"planner_stretched_share@full", "stretched"},
      {"planner_infeasible_share@full", "infeasible"},
      {"policy_failure_share@full", "policy failed"},
      {"brake_run_max@full", "longest braking (s)"},
      {"CR@full", "CR@full"},
      {"ORda@full", "ORda@full"},
  };
  DrivingRecord record;
  for (const auto& [key, title] : keys) record.columns.push_back(title);
  for (const ReportInput& in : inputs) {
    std::vector<std::string> row = {in.label};
    for (const auto& [key, title] : keys) {
      const auto it = in.summary.find(key);
      row.push_back(it == in.summary.end() ? "—" : format_value(it->second));
    }
    const auto brake = in.summary.find("brake_run_max@full");
    record.stalls.push_back(brake != in.summary.end() && brake->second >= kStallBrakeRunS);
    record.rows.push_back(std::move(row));
  }
  return record;
}

PredictionTable prediction_table(const PredictionInput& in) {
  PredictionTable t;
  for (const double h : in.horizons_s) t.columns.push_back(agent::prediction_horizon_label(h));
  for (const char* measure : {"IoU", "MSE", "SignalIoU"})
    for (const std::string& method : in.methods) {
      PredictionTable::Row row{measure, method, {}};
      const auto keys = in.summary.find(method);
      for (const std::string& c : t.columns) {
        const std::string key = std::string(measure) + "@" + c;
        if (keys == in.summary.end() || !keys->second.count(key)) {
          row.cells.push_back("—");
          continue;
        }
        char text[32];
        std::snprintf(text, sizeof text, measure == std::string("MSE") ? "%.4f" : "%.3f", keys->second.at(key));
        row.cells.push_back(text);
      }
      t.rows.push_back(row);
    }
  return t;
}

const char* const kCurvesNote =
    "Against the optimizer step for `bevsim train` (decision MSE in (10 m)^2 units, prediction MSE over the three "
    "BEV channels; train rows are means over --log-every steps, val rows a fixed validation subset) and against "
    "the step (one closed-loop rollout each) for `bevsim finetune` (closed-loop CR, ORda and progress are means over "
    "the suite's scenarios at each evaluation; the losses are each rollout's means).";

const char* const kPredictionNote =
    "Means over the predicted scenes. From the ground truth at t0 (K frames of history), the model predicts the "
    "dynamic channels (actors, signals) of each next BEV autoregressively, the map coming from the experience "
    "rasterizer; copy_last holds the t0 dynamics still and cv moves each actor of t0 at its own velocity. IoU: "
    "the actor channel above 0.25 (every actor class; higher is better); SignalIoU: the signal channel above 0.15; "
    "MSE: both dynamic channels (lower is better). Strips: rows gt, pr (the model), cv; columns at 1 s steps.";

const char* const kDrivingRecordNote =
    "Suite means over scenarios. The planner columns are shares of the policy's decisions by the "
    "planner's outcome (ok: met as asked; soft, stretched: fallbacks that still follow the "
    "waypoints; infeasible and policy failed: the ego brakes instead). Longest braking is the "
    "longest run of consecutive braking decisions; 3 s or more is marked as a stall. Log replay "
    "(expert) makes no decisions and has no planner record.";

const char* const kTableNote =
    "Suite means over scenarios; lower is better for every row, and the best value of each column "
    "within a metric is in bold. Average is the metric's `@avg` value where the results have one "
    "(open loop), else the mean of the five horizons; @full is the whole scenario (closed loop). "
    "ADE/FDE/FDR/ADR are open-loop (`bevsim "
    "eval-open`), L2/CR/OR closed-loop (`bevsim run`); CR and OR are shares of scenes.";

}  // namespace bevsim::tools::report_detail
