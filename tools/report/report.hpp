// Metric reports (`bevsim report`): several results.json files (one per policy, e.g. gpt, idm,
// cv, expert) compared side by side in the paper's table layout, with per-scenario rows, plots
// and provenance, written as DIR/report.md, a self-contained DIR/index.html (inline CSS, images
// as data: URIs), DIR/report.json and CSVs.
//
// prediction.json files of `bevsim predict` may be given too: each adds a section (summary table,
// IoU/MSE/signal IoU versus horizon for model, copy_last and cv, and its first strips).
// Inputs, per results file RESULTS in folder D (as `bevsim run` / `bevsim eval-open` write them):
//   RESULTS                  {"format", "suite", "policy", "scenarios": [...], "summary": {"metrics"}}
//   D/run.json               provenance (optional): bevsim_version, git_commit, model_hash, ...
//   D/trajectories/<name>-s<seed>.json  executed and reference ego paths (optional)
// The loading and table functions are pure over these documents, so tests use hand-made fixtures.
#pragma once

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/world/results.hpp"
#include "sim/world/world.hpp"

namespace bevsim::tools {

// One results file and what sits next to it.
struct ReportInput {
  std::string label;         // how the report names this run: the policy, made unique
  std::string results_path;  // as given
  std::string policy;        // results.json "policy"
  std::string suite;         // results.json "suite"
  nlohmann::json provenance;  // run.json next to the results file, or null when absent
  nlohmann::json settings;    // results.json "settings", or null in files from before them
  // Suite-level value of every metric key ("L2@1s", "ADE@avg", ...): summary.metrics when the
  // document has it, else the mean over the scenarios that have the key.
  std::map<std::string, double> summary;
  std::vector<ScenarioResult> scenarios;  // in file order, without paths
};

// Reads RESULTS and, when present, run.json beside it. Throws bevsim::Error naming the file
// (and the field) when it is missing, not JSON, or not a results document.
ReportInput load_report_input(const std::string& results_path);

// The suite-level metrics of a results document: `summary.metrics` entries may be a plain number
// or an object {"value": number|null, "valid"?, "count"?} (null / valid:false are left out).
// Without `summary.metrics`, means over the scenarios' metrics. `where` names the file in errors.
std::map<std::string, double> summary_metrics(const nlohmann::json& doc, const std::string& where);

// Labels for the inputs: the policy names, with the results file's folder name appended where two
// inputs share a policy ("gpt (r-gpt-a)"), and "#n" if still ambiguous.
std::vector<std::string> unique_labels(const std::vector<ReportInput>& inputs);

// An ego trace of one scenario run: trajectories/<name>-s<seed>.json.
struct TrajectoryTrace {
  std::string name;
  int seed = 0;
  std::string policy;
  std::string scenario_file;     // the scenario YAML (absolute when bevsim run wrote it)
  std::vector<Vec2> ego_path;    // executed ego centre per tick, world frame, m
  std::vector<Vec2> reference_path;  // the reference (expert) pass, world frame, m
  std::vector<RunEvent> events;
};

// The trace of scenario `name`/`seed` next to `results_path`, or nullopt when no file exists.
// Throws bevsim::Error naming the file when it exists but is not a valid trace.
std::optional<TrajectoryTrace> load_trajectory(const std::string& results_path, const std::string& name,
                                               int seed);

// A prediction.json written by `bevsim predict` (format bevsim-prediction-1).
struct PredictionInput {
  std::string path;
  std::string label;                 // "<suite> (<model>, <actions> actions)"
  std::vector<double> horizons_s;    // the scored horizons
  std::vector<std::string> methods;  // "model", "copy_last", "cv"
  // method -> key ("IoU@2s", "MSE@6s", "SignalIoU@1s") -> mean over the scenes
  std::map<std::string, std::map<std::string, double>> summary;
  std::vector<std::string> strips;   // the scenes' strip PNGs, relative to the file's folder
  std::size_t scenes = 0;
};

// Whether `path` holds a JSON document whose `format` is bevsim-prediction-1 (false for anything
// else, including a file that is not JSON: load_report_input says what is wrong with it).
bool is_prediction_file(const std::string& path);
// Reads a prediction.json, checking every field it uses. Throws bevsim::Error naming the file and
// the field.
PredictionInput load_prediction_input(const std::string& path);

// The curves of a training run: NAME.train.csv of `bevsim train` or NAME.finetune.csv of
// `bevsim finetune`, told apart by their first line. Each gives a few plots against the step.
struct CurvesInput {
  std::string path;
  std::string kind;  // "train" or "finetune"
  struct Series {
    std::string label;
    std::vector<std::pair<double, double>> points;  // (step, value), by step
  };
  struct CurvePlot {
    std::string title, y_label;
    std::optional<double> y_max;  // 1 for shares
    std::vector<Series> series;
  };
  // train: decision MSE and prediction MSE, train and val. finetune: the suite means of the
  // closed-loop evaluations (CR and ORda; progress), and the rollouts' decision and prediction MSE.
  std::vector<CurvePlot> plots;
};

// Whether the first line of `path` is a train or finetune curves header.
bool is_curves_file(const std::string& path);
// Reads a curves file. Throws bevsim::Error "<path>:<line>: <field>: why" for a row that is not
// one of its kind (a field count, a step or a value that is not a number).
CurvesInput load_curves_input(const std::string& path);

// ---- the paper's table -----------------------------------------------------------------------

// Row metrics in the paper's order (open loop, then closed loop) and the column horizons (s).
inline const std::array<const char*, 7> kPaperMetrics = {"ADE", "FDE", "FDR", "ADR", "L2", "CR", "OR"};
inline constexpr std::array<double, 5> kPaperHorizonsS = {0.5, 1.0, 2.0, 3.0, 4.0};
// The columns: one per horizon, then Average (the metric's @avg, or the mean of the horizons),
// then @full (the whole scenario; closed-loop metrics only), so that what happens after 4 s (a
// collision at 9 s) shows in the table too.
inline constexpr std::size_t kPaperAverageColumn = kPaperHorizonsS.size();
inline constexpr std::size_t kPaperFullColumn = kPaperHorizonsS.size() + 1;
inline constexpr std::size_t kPaperColumns = kPaperHorizonsS.size() + 2;

struct PaperCell {
  std::optional<double> value;  // empty: the input has no such metric
  bool best = false;            // the lowest shown value of its column within its metric
};

struct PaperRow {
  std::string metric;  // "ADE", ...
  std::string label;   // the input's label
  std::array<PaperCell, kPaperColumns> cells;  // @0.5s, @1s, @2s, @3s, @4s, Average, @full
};

struct PaperTable {
  std::vector<PaperRow> rows;  // grouped by metric (paper order), one row per input in input order
  std::vector<std::string> metrics_without_data;  // paper metrics that no input has: not in rows
};

// Average = "<metric>@avg" when the summary has it, else the mean of the five horizon values when
// all five exist. All paper metrics are lower-is-better; ties of the shown (rounded) value are
// all bold.
PaperTable paper_table(const std::vector<ReportInput>& inputs);

// How table values are printed: 3 decimals ("0.412").
std::string format_value(double v);

// The table in Markdown, best cells in **bold**, missing cells "—".
std::string paper_table_markdown(const PaperTable& table);

// DIR/summary.csv: `policy,metric,value`, one row per input and summary key (sorted).
std::string summary_csv(const std::vector<ReportInput>& inputs);
// DIR/scenarios.csv: `policy,scenario,seed,status,<every metric key, sorted>`; missing = empty.
std::string scenarios_csv(const std::vector<ReportInput>& inputs);

// ---- pictures (tools/report/pictures.cpp) -----------------------------------------------

// A north-up top-down view: world (x east, y north, m) to image pixels (u right, v down).
struct TopDownView {
  double min_x = 0.0;     // m, world x at u = 0
  double max_y = 0.0;     // m, world y at v = 0
  double px_per_m = 1.0;  // pixels per metre
  int width = 1, height = 1;  // pixels
  cv::Point2d pixel_from_world(const Vec2& p) const {
    return {(p.x() - min_x) * px_per_m, (max_y - p.y()) * px_per_m};
  }
};

// The view that fits the bounding box of `points` plus `margin_m` on every side, its longer side
// `longest_side_px` pixels. A degenerate box is grown to at least 20 m, and the shorter side to at
// least 0.45 of the longer one (centred), so that a straight run still shows its surroundings.
TopDownView fit_top_down_view(const std::vector<Vec2>& points, int longest_side_px, double margin_m);

// One policy's trace in a scenario picture.
struct PictureTrace {
  std::string label;
  cv::Scalar colour;  // BGR
  const TrajectoryTrace* trace = nullptr;
};

struct ScenarioPicture {
  cv::Mat image;      // BGR 8-bit: the map area (view.height rows) then a legend strip
  TopDownView view;   // maps world points into the map area
};

// The scenario picture: the road map (lanes, junctions, crosswalks; `map` may be null, then
// `map_note` says why it is missing), the reference path (black, dashed), each policy's executed
// path in its colour, and collisions as red crosses in circles. The reference is the first
// trace's (every policy runs against the same expert pass).
ScenarioPicture scenario_picture(const std::string& title, const std::vector<PictureTrace>& traces,
                                 const RoadMap* map, const std::string& map_note, int longest_side_px = 900);

// One series of a metric-versus-horizon plot; `values[i]` belongs to the plot's horizons[i].
struct HorizonSeries {
  std::string label;
  cv::Scalar colour;  // BGR
  std::vector<std::optional<double>> values;
};

// A line plot of a metric against the horizon (s), one line per series, with axes and legend.
// The x axis ticks are `horizons_s`; the y axis starts at 0 and ends at `y_max` (1 for shares)
// or a round number above the data.
cv::Mat horizon_plot(const std::string& title, const std::vector<double>& horizons_s,
                     const std::vector<HorizonSeries>& series, std::optional<double> y_max = std::nullopt);

// One line of a plot against a numeric x (a training step), points in x order.
struct CurveSeries {
  std::string label;
  cv::Scalar colour;  // BGR
  std::vector<std::pair<double, double>> points;
};
// A line plot of series against x from 0 to the largest x, with round ticks on both axes; the y
// axis starts at 0 and ends at `y_max` or a round number above the data. Points are marked when a
// series has 60 or fewer.
cv::Mat curve_plot(const std::string& title, const std::string& x_label, const std::vector<CurveSeries>& series,
                   std::optional<double> y_max = std::nullopt);

// The BGR colour of the i-th input (a fixed palette without red, which marks collisions).
cv::Scalar policy_colour(std::size_t i);

// PNG bytes of a BGR image; throws bevsim::Error naming `what` when encoding fails.
std::string encode_png(const cv::Mat& image, const std::string& what);
std::string base64(const std::string& bytes);

// ---- the whole report ------------------------------------------------------------------------

struct ReportOptions {
  std::string out_dir;              // where the report goes (created)
  std::vector<std::string> labels;  // optional, one per results file, replacing unique_labels
  bool draw_maps = true;            // open each scenario in SUMO to draw its road map
  int picture_px = 900;             // longest side of scenario pictures, pixels
};

struct ReportSummary {
  std::vector<std::string> files;  // written, relative to out_dir
  std::vector<std::string> notes;  // things the reader should know (a missing map, trace, ...)
};

// Loads every results file (and prediction.json and curves files among them) and writes DIR/report.md, DIR/index.html, DIR/report.json,
// DIR/summary.csv, DIR/scenarios.csv and DIR/plots/*.png. Throws bevsim::Error naming the file
// of a bad input, before anything is written.
ReportSummary write_report(const std::vector<std::string>& results_paths, const ReportOptions& options);

}  // namespace bevsim::tools
