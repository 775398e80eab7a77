// `bevsim report`: loading results files, the paper's table, CSVs, and the Markdown / HTML pages.
#include "tools/report.hpp"

#include "tools/common.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>
#include <tuple>

#include "sim/error.hpp"
#include "sim/io.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/sumo_world.hpp"

namespace bevsim::tools {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

json parse_json_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": " + what + " not found");
  const std::string text = read_file(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(path + ": " + what + " is not valid JSON: " + e.what());
  }
}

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


// Markdown table cells: a `|` would end the cell.
std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

// Scenario names become file names and HTML ids.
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
  if (c == kPaperHorizonsS.size()) return "Average";
  char buf[16];
  std::snprintf(buf, sizeof buf, "@%gs", kPaperHorizonsS[c]);
  return buf;
}

std::string trace_path(const std::string& results_path, const std::string& name, int seed) {
  return (fs::path(results_path).parent_path() / "trajectories" / (name + "-s" + std::to_string(seed) + ".json"))
      .string();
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
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
      throw Error(where + ": " + field + "[" + std::to_string(i) + "]: not finite");
    out.push_back(v);
  }
  return out;
}

// Provenance fields as text; "—" when absent.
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

// The model checkpoint hash goes by a few names across run.json writers.
std::string model_hash(const json& run) {
  for (const char* key : {"model_hash", "checkpoint_hash", "model_checkpoint_hash"}) {
    const std::string v = provenance_field(run, key);
    if (v != "—") return v;
  }
  return "—";
}

struct ProvenanceRow {
  const char* title;
  std::function<std::string(const ReportInput&)> value;
};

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

// The per-scenario table's metric columns: the headline keys that any scenario has.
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

// One (scenario, seed) of the report, with every input's result and trace.
struct ScenarioGroup {
  std::string name;
  int seed = 0;
  std::vector<const ScenarioResult*> results;  // per input, null where the input lacks it
  std::vector<std::optional<TrajectoryTrace>> traces;  // per input
  std::string picture;   // relative path of its PNG, empty when there is none
  std::string png;       // PNG bytes
  std::string map_note;  // why the map is missing, if it is
  std::string anchor() const { return "scenario-" + safe_name(name) + "-s" + std::to_string(seed); }
};

struct Plot {
  std::string metric, file, png;
};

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

const char* kTableNote =
    "Suite means over scenarios; lower is better for every row, and the best value of each column "
    "within a metric is in bold. Average is the metric's `@avg` value where the results have one "
    "(open loop), else the mean of the five horizons. ADE/FDE/FDR/ADR are open-loop (`bevsim "
    "eval-open`), L2/CR/OR closed-loop (`bevsim run`); CR and OR are shares of scenes.";

// ---- Markdown ----------------------------------------------------------------------------------

std::string markdown(const std::vector<ReportInput>& inputs, const PaperTable& table, const std::vector<Plot>& plots,
                     const std::vector<ScenarioGroup>& groups, const std::vector<std::string>& notes) {
  std::ostringstream md;
  md << "# bevsim report: " << suites_text(inputs) << "\n\n";
  md << "Compared: " << join_labels(inputs) << " (" << inputs.size() << " results files).\n\n";
  md << "## Metrics in the paper's layout\n\n" << paper_table_markdown(table) << "\n" << kTableNote << "\n\n";
  if (!table.metrics_without_data.empty()) {
    md << "No input has ";
    for (std::size_t i = 0; i < table.metrics_without_data.size(); ++i)
      md << (i ? ", " : "") << table.metrics_without_data[i];
    md << "; those rows are left out.\n\n";
  }
  if (!plots.empty()) {
    md << "## Metrics versus horizon\n\n";
    for (const Plot& p : plots) md << "![" << p.metric << " versus horizon](" << p.file << ")\n";
    md << "\n";
  }
  const std::vector<std::string> columns = scenario_columns(inputs);
  md << "## Scenarios\n\n| Scenario | Seed | Policy | Status | distance (m) | collisions |";
  for (const std::string& c : columns) md << " " << c << " |";
  md << " Picture |\n|---|---:|---|---|---:|---:|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---:|";
  md << "---|\n";
  for (const ScenarioGroup& g : groups)
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const ScenarioResult* r = g.results[i];
      if (!r) continue;
      md << "| " << md_escape(g.name) << " | " << g.seed << " | " << md_escape(inputs[i].label) << " | "
         << md_escape(r->status + (r->error.empty() ? "" : ": " + r->error)) << " | "
         << format_value(r->ego_distance_m) << " | " << collision_count(*r) << " |";
      for (const std::string& c : columns) {
        const auto it = r->metrics.find(c);
        md << " " << (it == r->metrics.end() ? "—" : format_value(it->second)) << " |";
      }
      md << " " << (g.picture.empty() ? "—" : "[picture](" + g.picture + ")") << " |\n";
    }
  md << "\n## Scenario pictures\n\nEach picture shows the road map, the reference (expert) path dashed in black, "
        "every policy's executed path in its colour (a dot where it ends), and collisions as red crosses.\n\n";
  for (const ScenarioGroup& g : groups) {
    if (g.picture.empty()) continue;
    md << "### " << g.name << ", seed " << g.seed << "\n\n![" << g.name << " seed " << g.seed << "](" << g.picture
       << ")\n\n";
    if (!g.map_note.empty()) md << "*" << g.map_note << "*\n\n";
  }
  md << "## Provenance\n\n| |";
  for (const ReportInput& in : inputs) md << " " << md_escape(in.label) << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < inputs.size(); ++i) md << "---|";
  md << "\n";
  for (const ProvenanceRow& row : provenance_rows()) {
    md << "| " << row.title << " |";
    for (const ReportInput& in : inputs) md << " " << md_escape(row.value(in)) << " |";
    md << "\n";
  }
  if (!notes.empty()) {
    md << "\n## Notes\n\n";
    for (const std::string& n : notes) md << "- " << n << "\n";
  }
  return md.str();
}

// ---- HTML --------------------------------------------------------------------------------------

const char* kCss = R"(body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:24px auto;max-width:1200px;color:#222;padding:0 16px}
h1{font-size:1.6em;margin-bottom:.2em}h2{margin-top:1.6em;border-bottom:1px solid #ddd;padding-bottom:.2em}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}
th,td{border:1px solid #ccc;padding:4px 9px}th{background:#f0f2f5;text-align:left}
td.num{text-align:right;font-variant-numeric:tabular-nums}td.best{background:#e7f5e7}
tr.group-start td{border-top:2px solid #888}
.note{color:#555;font-size:.9em;max-width:900px}.status-failed{color:#b00020;font-weight:600}
figure{display:inline-block;margin:8px 12px 16px 0;vertical-align:top}figcaption{font-size:.9em;color:#444}
img{max-width:100%;border:1px solid #ddd}.plots figure{width:calc(50% - 16px);margin-right:8px}.swatch{display:inline-block;width:12px;height:12px;margin-right:4px;vertical-align:middle}
)";

// Markdown's `code` spans as HTML <code>, for text shared by both pages.
std::string code_spans(const std::string& escaped) {
  std::string out;
  bool open = false;
  for (char c : escaped) {
    if (c != '`') {
      out += c;
      continue;
    }
    out += open ? "</code>" : "<code>";
    open = !open;
  }
  return open ? out + "</code>" : out;
}

std::string img_tag(const std::string& png, const std::string& alt) {
  return "<img alt=\"" + markup_escape(alt) + "\" src=\"data:image/png;base64," + base64(png) + "\">";
}

std::string html(const std::vector<ReportInput>& inputs, const PaperTable& table, const std::vector<Plot>& plots,
                 const std::vector<ScenarioGroup>& groups, const std::vector<std::string>& notes) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>bevsim report: "
    << markup_escape(suites_text(inputs)) << "</title>\n<style>\n" << kCss << "</style>\n</head>\n<body>\n";
  h << "<h1>bevsim report: " << markup_escape(suites_text(inputs)) << "</h1>\n<p>Compared: ";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const cv::Scalar c = policy_colour(i);
    char rgb[16];
    std::snprintf(rgb, sizeof rgb, "#%02x%02x%02x", static_cast<int>(c[2]), static_cast<int>(c[1]),
                  static_cast<int>(c[0]));
    h << (i ? ", " : "") << "<span class=\"swatch\" style=\"background:" << rgb << "\"></span>"
      << markup_escape(inputs[i].label);
  }
  h << " (" << inputs.size() << " results files).</p>\n";

  h << "<h2 id=\"paper\">Metrics in the paper's layout</h2>\n<table id=\"paper-table\">\n<thead><tr><th>Metric</th>"
       "<th>Policy</th>";
  for (std::size_t c = 0; c < kPaperColumns; ++c) h << "<th>" << column_title(c) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const PaperRow& row = table.rows[i];
    const bool first = i == 0 || table.rows[i - 1].metric != row.metric;
    h << "<tr" << (first ? " class=\"group-start\"" : "") << ">";
    if (first) {
      std::size_t span = 0;
      while (i + span < table.rows.size() && table.rows[i + span].metric == row.metric) ++span;
      h << "<th rowspan=\"" << span << "\">" << row.metric << " (" << unit_label(row.metric) << ")</th>";
    }
    h << "<td>" << markup_escape(row.label) << "</td>";
    for (const PaperCell& cell : row.cells) {
      if (!cell.value) h << "<td class=\"num\">—</td>";
      else if (cell.best) h << "<td class=\"num best\"><b>" << format_value(*cell.value) << "</b></td>";
      else h << "<td class=\"num\">" << format_value(*cell.value) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n<p class=\"note\">" << code_spans(markup_escape(kTableNote)) << "</p>\n";
  if (!table.metrics_without_data.empty()) {
    h << "<p class=\"note\">No input has ";
    for (std::size_t i = 0; i < table.metrics_without_data.size(); ++i)
      h << (i ? ", " : "") << table.metrics_without_data[i];
    h << "; those rows are left out.</p>\n";
  }

  if (!plots.empty()) {
    h << "<h2 id=\"plots\">Metrics versus horizon</h2>\n<div class=\"plots\">\n";
    for (const Plot& p : plots)
      h << "<figure>" << img_tag(p.png, p.metric + " versus horizon") << "<figcaption>" << markup_escape(p.metric)
        << " versus horizon</figcaption></figure>\n";
    h << "</div>\n";
  }

  const std::vector<std::string> columns = scenario_columns(inputs);
  h << "<h2 id=\"scenarios\">Scenarios</h2>\n<table id=\"scenario-table\">\n<thead><tr><th>Scenario</th><th>Seed</th>"
       "<th>Policy</th><th>Status</th><th>distance (m)</th><th>collisions</th>";
  for (const std::string& c : columns) h << "<th>" << markup_escape(c) << "</th>";
  h << "<th>Picture</th></tr></thead>\n<tbody>\n";
  for (const ScenarioGroup& g : groups) {
    bool first = true;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const ScenarioResult* r = g.results[i];
      if (!r) continue;
      h << "<tr" << (first ? " class=\"group-start\"" : "") << "><td>" << markup_escape(g.name) << "</td><td class=\"num\">"
        << g.seed << "</td><td>" << markup_escape(inputs[i].label) << "</td><td"
        << (r->status == "ok" ? "" : " class=\"status-failed\"") << ">"
        << markup_escape(r->status + (r->error.empty() ? "" : ": " + r->error)) << "</td><td class=\"num\">"
        << format_value(r->ego_distance_m) << "</td><td class=\"num\">" << collision_count(*r) << "</td>";
      for (const std::string& c : columns) {
        const auto it = r->metrics.find(c);
        h << "<td class=\"num\">" << (it == r->metrics.end() ? "—" : format_value(it->second)) << "</td>";
      }
      h << "<td>" << (g.picture.empty() ? "—" : "<a href=\"#" + g.anchor() + "\">picture</a>") << "</td></tr>\n";
      first = false;
    }
  }
  h << "</tbody>\n</table>\n";

  h << "<h2 id=\"pictures\">Scenario pictures</h2>\n<p class=\"note\">The road map, the reference (expert) path "
       "dashed in black, every policy's executed path in its colour (a dot where it ends), and collisions as red "
       "crosses. North is up.</p>\n";
  for (const ScenarioGroup& g : groups) {
    if (g.picture.empty()) continue;
    h << "<figure id=\"" << g.anchor() << "\">" << img_tag(g.png, g.name + " seed " + std::to_string(g.seed))
      << "<figcaption>" << markup_escape(g.name) << ", seed " << g.seed
      << (g.map_note.empty() ? "" : " — " + markup_escape(g.map_note)) << "</figcaption></figure>\n";
  }

  h << "<h2 id=\"provenance\">Provenance</h2>\n<table id=\"provenance-table\">\n<thead><tr><th></th>";
  for (const ReportInput& in : inputs) h << "<th>" << markup_escape(in.label) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (const ProvenanceRow& row : provenance_rows()) {
    h << "<tr><th>" << row.title << "</th>";
    for (const ReportInput& in : inputs) h << "<td>" << markup_escape(row.value(in)) << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n";
  if (!notes.empty()) {
    h << "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
    for (const std::string& n : notes) h << "<li>" << markup_escape(n) << "</li>\n";
    h << "</ul>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

json report_json(const std::vector<ReportInput>& inputs, const PaperTable& table, const std::vector<std::string>& notes) {
  json j;
  j["format"] = "bevsim-report-1";
  j["inputs"] = json::array();
  for (const ReportInput& in : inputs)
    j["inputs"].push_back({{"label", in.label}, {"results", in.results_path}, {"policy", in.policy},
                           {"suite", in.suite}, {"provenance", in.provenance}, {"summary", in.summary}});
  j["paper_table"] = json::array();
  for (const PaperRow& row : table.rows) {
    json cells = json::object();
    for (std::size_t c = 0; c < kPaperColumns; ++c)
      cells[column_title(c)] = row.cells[c].value ? json{{"value", round_metric(*row.cells[c].value)},
                                                         {"best", row.cells[c].best}}
                                                  : json(nullptr);
    j["paper_table"].push_back({{"metric", row.metric}, {"policy", row.label}, {"cells", cells}});
  }
  j["notes"] = notes;
  return j;
}

}  // namespace

// ---- loading -----------------------------------------------------------------------------------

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
  // No summary: the mean over the scenarios that have each key, as sim/metrics.hpp summarize().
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

// ---- tables ------------------------------------------------------------------------------------

std::string format_value(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  if (std::string(buf) == "-0.000") return "0.000";
  return buf;
}

PaperTable paper_table(const std::vector<ReportInput>& inputs) {
  PaperTable table;
  for (const char* metric : kPaperMetrics) {
    std::vector<PaperRow> rows;
    bool any = false;
    for (const ReportInput& in : inputs) {
      PaperRow row;
      row.metric = metric;
      row.label = in.label;
      double sum = 0.0;
      bool all = true;
      for (std::size_t c = 0; c < kPaperHorizonsS.size(); ++c) {
        const auto it = in.summary.find(metric_key(metric, kPaperHorizonsS[c]));
        if (it == in.summary.end()) {
          all = false;
          continue;
        }
        row.cells[c].value = it->second;
        sum += it->second;
        any = true;
      }
      const std::string avg_key = std::string(metric) + "@avg";  // metric_average_key() is open-loop only
      if (const auto it = in.summary.find(avg_key); it != in.summary.end()) {
        row.cells.back().value = it->second;
        any = true;
      } else if (all) {
        row.cells.back().value = sum / kPaperHorizonsS.size();
      }
      rows.push_back(row);
    }
    if (!any) {
      table.metrics_without_data.push_back(metric);
      continue;
    }
    // Best = lowest shown value, so that two values printed alike are both bold.
    for (std::size_t c = 0; c < kPaperColumns; ++c) {
      std::optional<std::string> best;
      double best_value = 0.0;
      for (const PaperRow& row : rows)
        if (row.cells[c].value) {
          const double shown = std::stod(format_value(*row.cells[c].value));
          if (!best || shown < best_value) {
            best_value = shown;
            best = format_value(shown);
          }
        }
      for (PaperRow& row : rows)
        row.cells[c].best = row.cells[c].value && best && format_value(*row.cells[c].value) == *best;
    }
    table.rows.insert(table.rows.end(), rows.begin(), rows.end());
  }
  return table;
}

std::string paper_table_markdown(const PaperTable& table) {
  std::ostringstream md;
  md << "| Metric | Policy |";
  for (std::size_t c = 0; c < kPaperColumns; ++c) md << " " << column_title(c) << " |";
  md << "\n|---|---|";
  for (std::size_t c = 0; c < kPaperColumns; ++c) md << "---:|";
  md << "\n";
  for (const PaperRow& row : table.rows) {
    md << "| " << row.metric << " (" << unit_label(row.metric) << ") | " << md_escape(row.label) << " |";
    for (const PaperCell& cell : row.cells) {
      if (!cell.value) md << " — |";
      else if (cell.best) md << " **" << format_value(*cell.value) << "** |";
      else md << " " << format_value(*cell.value) << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string summary_csv(const std::vector<ReportInput>& inputs) {
  std::string out = "policy,metric,value\n";
  for (const ReportInput& in : inputs)
    for (const auto& [key, v] : in.summary) out += csv_field(in.label) + "," + csv_field(key) + "," + number_text(v) + "\n";
  return out;
}

std::string scenarios_csv(const std::vector<ReportInput>& inputs) {
  std::set<std::string> keys;
  for (const ReportInput& in : inputs)
    for (const ScenarioResult& r : in.scenarios)
      for (const auto& [key, v] : r.metrics) keys.insert(key);
  std::string out = "policy,scenario,seed,status";
  for (const std::string& k : keys) out += "," + csv_field(k);
  out += "\n";
  for (const ReportInput& in : inputs)
    for (const ScenarioResult& r : in.scenarios) {
      out += csv_field(in.label) + "," + csv_field(r.name) + "," + std::to_string(r.seed) + "," + csv_field(r.status);
      for (const std::string& k : keys) {
        const auto it = r.metrics.find(k);
        out += "," + (it == r.metrics.end() ? std::string() : number_text(it->second));
      }
      out += "\n";
    }
  return out;
}

// ---- the whole report --------------------------------------------------------------------------

ReportSummary write_report(const std::vector<std::string>& results_paths, const ReportOptions& options) {
  if (results_paths.empty()) throw Error("report: no results files given");
  if (options.out_dir.empty()) throw Error("--out: the output folder is empty");
  if (!options.labels.empty() && options.labels.size() != results_paths.size())
    throw Error("--label: " + std::to_string(options.labels.size()) + " labels for " +
                std::to_string(results_paths.size()) + " results files");

  // 1. Every input, before anything is written.
  std::vector<ReportInput> inputs;
  for (const std::string& path : results_paths) inputs.push_back(load_report_input(path));
  const std::vector<std::string> labels = options.labels.empty() ? unique_labels(inputs) : options.labels;
  for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].label = labels[i];

  ReportSummary summary;
  std::vector<std::string> notes;

  // 2. Scenario groups, ordered by (name, seed), with each input's result and trace.
  std::map<std::pair<std::string, int>, ScenarioGroup> by_key;
  for (std::size_t i = 0; i < inputs.size(); ++i)
    for (const ScenarioResult& r : inputs[i].scenarios) {
      ScenarioGroup& g = by_key[{r.name, r.seed}];
      g.name = r.name;
      g.seed = r.seed;
      g.results.resize(inputs.size(), nullptr);
      g.traces.resize(inputs.size());
      if (g.results[i]) throw Error(inputs[i].results_path + ": scenario " + r.name + " seed " +
                                    std::to_string(r.seed) + " appears twice");
      g.results[i] = &r;
      g.traces[i] = load_trajectory(inputs[i].results_path, r.name, r.seed);
      if (!g.traces[i] && r.status == "ok")
        notes.push_back(inputs[i].label + ": no trajectory file for " + r.name + " seed " + std::to_string(r.seed) +
                        " (" + trace_path(inputs[i].results_path, r.name, r.seed) + ")");
    }
  std::vector<ScenarioGroup> groups;
  for (auto& [key, g] : by_key) groups.push_back(std::move(g));

  // 3. Scenario pictures. Each distinct scenario file is opened in SUMO once for its road map
  // (the map does not depend on the seed); one SumoWorld at a time, as libsumo requires.
  std::map<std::string, std::optional<RoadMap>> maps;
  std::map<std::string, std::string> map_notes;
  for (ScenarioGroup& g : groups) {
    std::vector<PictureTrace> traces;
    std::string scenario_file;
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (g.traces[i]) {
        traces.push_back({inputs[i].label, policy_colour(i), &*g.traces[i]});
        if (scenario_file.empty()) scenario_file = g.traces[i]->scenario_file;
      }
    if (traces.empty()) continue;
    const RoadMap* map = nullptr;
    if (!options.draw_maps) {
      g.map_note = "map not drawn (--no-map)";
    } else if (scenario_file.empty()) {
      g.map_note = "map unavailable: the trajectory names no scenario file";
    } else {
      if (!maps.count(scenario_file)) {
        std::error_code ec;
        if (!fs::exists(scenario_file, ec)) {
          maps[scenario_file] = std::nullopt;
          map_notes[scenario_file] = "map unavailable: scenario file not found: " + scenario_file;
        } else {
          try {
            const Scenario scenario = load_scenario(scenario_file);
            SumoWorld world(scenario, g.seed);
            maps[scenario_file] = world.road_map();
          } catch (const Error& e) {
            maps[scenario_file] = std::nullopt;
            map_notes[scenario_file] = std::string("map unavailable: ") + e.what();
          }
        }
        if (!maps[scenario_file]) notes.push_back(g.name + ": " + map_notes[scenario_file]);
      }
      if (maps[scenario_file]) map = &*maps[scenario_file];
      else g.map_note = map_notes[scenario_file];
    }
    const ScenarioPicture picture = scenario_picture(g.name + ", seed " + std::to_string(g.seed), traces, map,
                                                     g.map_note, options.picture_px);
    g.picture = "plots/" + g.anchor() + ".png";
    g.png = encode_png(picture.image, g.picture);
  }

  // 4. Metric-versus-horizon plots, for every horizon metric some input has.
  std::vector<Plot> plots;
  for (const char* metric : {"ADE", "FDE", "FDR", "ADR", "L2", "CR", "OR", "ORda"}) {
    std::vector<HorizonSeries> series;
    bool any = false;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      HorizonSeries s{inputs[i].label, policy_colour(i), {}};
      for (std::size_t c = 0; c < kPaperHorizonsS.size(); ++c) {
        const auto it = inputs[i].summary.find(metric_key(metric, kPaperHorizonsS[c]));
        if (it == inputs[i].summary.end()) continue;
        s.values[c] = it->second;
        any = true;
      }
      series.push_back(s);
    }
    if (!any) continue;
    const std::string title = std::string(metric) + " (" + unit_label(metric) + ") versus horizon";
    const std::string file = std::string("plots/horizon-") + metric + ".png";
    const std::optional<double> y_max =
        metric_info(metric).aggregate == MetricAggregate::share ? std::optional<double>(1.0) : std::nullopt;
    plots.push_back({metric, file, encode_png(horizon_plot(title, series, y_max), file)});
  }
  if (plots.empty()) notes.push_back("no input has per-horizon metrics, so there are no metric plots");

  // 5. The files.
  const PaperTable table = paper_table(inputs);
  const fs::path out(options.out_dir);
  auto write = [&](const std::string& rel, const std::string& contents) {
    write_file_atomic((out / rel).string(), contents);
    summary.files.push_back(rel);
  };
  for (const Plot& p : plots) write(p.file, p.png);
  for (const ScenarioGroup& g : groups)
    if (!g.picture.empty()) write(g.picture, g.png);
  write("summary.csv", summary_csv(inputs));
  write("scenarios.csv", scenarios_csv(inputs));
  write("report.json", dump_json(report_json(inputs, table, notes)));
  write("report.md", markdown(inputs, table, plots, groups, notes));
  write("index.html", html(inputs, table, plots, groups, notes));
  summary.notes = notes;
  return summary;
}

}  // namespace bevsim::tools
