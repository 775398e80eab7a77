// Internal to tools/report/: what the page writers share. The report's model (inputs, the
// paper's table) is tools/report/report.hpp; these are the text helpers, the per-scenario groups
// and the page writers that write_report() calls, one file per format.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/report/report.hpp"

namespace bevsim::tools::report_detail {

using nlohmann::json;

// A metric value as text, rounded like results.json.
std::string number_text(double v);
// A CSV field, quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& s);
// Markdown table cells: a `|` would end the cell.
std::string md_escape(const std::string& s);
// Scenario names become file names and HTML ids.
std::string safe_name(const std::string& s);
// The unit of a metric for axis labels ("share" for dimensionless ones).
std::string unit_label(const std::string& metric);
// The paper table's column title: "@0.5s" ... "@4s", then "Average".
std::string column_title(std::size_t c);
// <results folder>/trajectories/<name>-s<seed>.json
std::string trace_path(const std::string& results_path, const std::string& name, int seed);
// A list of [x, y] at j[field] (empty when absent); errors name `where` and the index.
std::vector<Vec2> read_path(const json& j, const std::string& field, const std::string& where);
// Provenance fields of run.json as text; "—" when absent.
std::string provenance_field(const json& run, const std::string& key);
// The model checkpoint hash, which goes by a few names across run.json writers.
std::string model_hash(const json& run);

struct ProvenanceRow {
  const char* title;
  std::function<std::string(const ReportInput&)> value;
};
std::vector<ProvenanceRow> provenance_rows();

// The per-scenario table's metric columns: the headline keys that any scenario has.
std::vector<std::string> scenario_columns(const std::vector<ReportInput>& inputs);
int collision_count(const ScenarioResult& r);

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

// A prediction file's part of the report: its methods' IoU, MSE and signal IoU versus horizon,
// its summary table, and the strips of its first kReportStrips scenes.
struct PredictionSection {
  PredictionInput input;
  std::vector<Plot> plots;
  struct Strip {
    std::string file, png, caption;
  };
  std::vector<Strip> strips;
};
inline constexpr std::size_t kReportStrips = 6;
// The summary table of a prediction section: rows method x measure, columns the horizons.
struct PredictionTable {
  std::vector<std::string> columns;  // "0.5s", ...
  struct Row {
    std::string measure, method;
    std::vector<std::string> cells;  // formatted, "—" when missing
  };
  std::vector<Row> rows;
};
PredictionTable prediction_table(const PredictionInput& in);
extern const char* const kPredictionNote;

// A curves file's part of the report: its plots against the step.
struct CurvesSection {
  CurvesInput input;
  std::vector<Plot> plots;  // metric = the plot's title
};
extern const char* const kCurvesNote;

// The driving record: per input, how far it got and how its decisions went through the planner,
// so that a policy that stalls (brakes for seconds on end, or covers little ground) shows at a
// glance. Rows are inputs; cells are formatted text ("—" when the input lacks the metric).
struct DrivingRecord {
  std::vector<std::string> columns;  // titles
  std::vector<std::vector<std::string>> rows;  // one per input: label, then one cell per column
  std::vector<bool> stalls;  // per input: brake_run_max >= kStallBrakeRunS
};
inline constexpr double kStallBrakeRunS = 3.0;  // s of consecutive braking that counts as a stall
DrivingRecord driving_record(const std::vector<ReportInput>& inputs);
extern const char* const kDrivingRecordNote;

std::string join_labels(const std::vector<ReportInput>& inputs);
std::string suites_text(const std::vector<ReportInput>& inputs);
extern const char* const kTableNote;

// The pages, one per format (tools/report/markdown.cpp, html.cpp, report.cpp).
std::string markdown(const std::vector<ReportInput>& inputs, const std::vector<PredictionSection>& predictions,
                     const std::vector<CurvesSection>& curves, const PaperTable& table,
                     const std::vector<Plot>& plots, const std::vector<ScenarioGroup>& groups,
                     const std::vector<std::string>& notes);
std::string html(const std::vector<ReportInput>& inputs, const std::vector<PredictionSection>& predictions,
                 const std::vector<CurvesSection>& curves, const PaperTable& table,
                 const std::vector<Plot>& plots, const std::vector<ScenarioGroup>& groups,
                 const std::vector<std::string>& notes);
json report_json(const std::vector<ReportInput>& inputs, const std::vector<PredictionSection>& predictions,
                 const std::vector<CurvesSection>& curves, const PaperTable& table,
                 const std::vector<std::string>& notes);

}  // namespace bevsim::tools::report_detail
