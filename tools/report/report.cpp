// write_report(): loads every input, draws the pictures and writes report.md, index.html,
// report.json and the CSVs into the output folder.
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
#include "tools/workers.hpp"
#include "sim/sumo/sumo_world.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim::tools {

namespace report_detail {

json report_json(const std::vector<ReportInput>& inputs, const std::vector<PredictionSection>& predictions,
                 const std::vector<CurvesSection>& curves, const PaperTable& table,
                 const std::vector<std::string>& notes) {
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
  j["predictions"] = json::array();
  for (const PredictionSection& p : predictions)
    j["predictions"].push_back({{"file", p.input.path}, {"label", p.input.label}, {"scenes", p.input.scenes},
                                {"summary", p.input.summary}});
  j["curves"] = json::array();
  for (const CurvesSection& c : curves) {
    json plots = json::array();
    for (const Plot& p : c.plots) plots.push_back({{"title", p.metric}, {"file", p.file}});
    j["curves"].push_back({{"file", c.input.path}, {"kind", c.input.kind}, {"plots", plots}});
  }
  j["notes"] = notes;
  return j;
}

}  // namespace report_detail

using namespace report_detail;
namespace fs = std::filesystem;

namespace {

// The plots and strips of one prediction file (its strips are read from beside it).
PredictionSection prediction_section(PredictionInput in, std::size_t index, std::vector<std::string>& notes) {
  PredictionSection section;
  const std::string tag = "prediction" + std::to_string(index + 1);
  const cv::Scalar colours[3] = {policy_colour(0), policy_colour(1), policy_colour(2)};
  for (const char* measure : {"IoU", "MSE", "SignalIoU"}) {
    std::vector<HorizonSeries> series;
    for (std::size_t m = 0; m < in.methods.size(); ++m) {
      HorizonSeries s{in.methods[m], colours[m % 3], {}};
      const auto keys = in.summary.find(in.methods[m]);
      for (const double h : in.horizons_s) {
        const std::string key = std::string(measure) + "@" + agent::prediction_horizon_label(h);
        if (keys != in.summary.end() && keys->second.count(key))
          s.values.push_back(keys->second.at(key));
        else
          s.values.push_back(std::nullopt);
      }
      series.push_back(s);
    }
    const std::string file = "plots/" + tag + "-" + measure + ".png";
    const std::optional<double> y_max = std::string(measure) == "MSE" ? std::nullopt : std::optional<double>(1.0);
    section.plots.push_back({measure, file,
                             encode_png(horizon_plot(std::string(measure) + " versus horizon: " + in.label,
                                                     in.horizons_s, series, y_max),
                                        file)});
  }
  // A strip is a PNG inside the prediction file's folder: the report copies and embeds it, so a
  // name that leaves the folder (../../etc/passwd, /etc/hostname) or a file that is not a PNG
  // would put any file into the report.
  const std::string folder = fs::path(in.path).parent_path().string();
  for (std::size_t i = 0; i < in.strips.size() && i < kReportStrips; ++i) {
    std::string from;
    try {
      from = path_inside(folder.empty() ? "." : folder, in.strips[i]);
    } catch (const Error&) {
      throw Error(in.path + ": strip `" + in.strips[i] + "` is not inside the prediction file's folder");
    }
    std::error_code ec;
    if (!fs::is_regular_file(from, ec)) {
      notes.push_back(in.path + ": strip " + in.strips[i] + " not found");
      continue;
    }
    std::string png = read_file(from);
    if (png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
      throw Error(from + ": strip `" + in.strips[i] + "` of " + in.path + " is not a PNG file");
    section.strips.push_back({"plots/" + tag + "-" + fs::path(in.strips[i]).filename().string(), std::move(png),
                              fs::path(in.strips[i]).stem().string()});
  }
  section.input = std::move(in);
  return section;
}

}  // namespace

ReportSummary write_report(const std::vector<std::string>& paths, const ReportOptions& options) {
  if (paths.empty()) throw Error("report: no results files given");
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (paths[i] == paths[j] || fs::equivalent(paths[i], paths[j], ec))
        throw Error(paths[i] + ": given twice; the report would show the same run as two");
    }
  std::vector<std::string> results_paths, prediction_paths, curves_paths;
  for (const std::string& path : paths)
    (is_prediction_file(path) ? prediction_paths : is_curves_file(path) ? curves_paths : results_paths).push_back(path);
  if (options.out_dir.empty()) throw Error("--out: the output folder is empty");
  if (!options.labels.empty() && options.labels.size() != results_paths.size())
    throw Error("--label: " + std::to_string(options.labels.size()) + " labels for " +
                std::to_string(results_paths.size()) + " results files (prediction files take none)");
  for (std::size_t i = 0; i < options.labels.size(); ++i) {
    if (options.labels[i].empty()) throw Error("--label: label " + std::to_string(i + 1) + " is empty");
    for (std::size_t j = 0; j < i; ++j)
      if (options.labels[j] == options.labels[i])
        throw Error("--label: `" + options.labels[i] + "` is given twice; the report could not tell the inputs apart");
  }

  // 1. Every input, before anything is written.
  std::vector<ReportInput> inputs;
  for (const std::string& path : results_paths) {
    inputs.push_back(load_report_input(path));
    if (inputs.back().scenarios.empty())
      throw Error(path + ": scenarios: the results file has none, so there is nothing to report");
  }
  std::vector<PredictionInput> prediction_inputs;
  for (const std::string& path : prediction_paths) prediction_inputs.push_back(load_prediction_input(path));
  const std::vector<std::string> labels = options.labels.empty() ? unique_labels(inputs) : options.labels;
  for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i].label = labels[i];

  ReportSummary summary;
  std::vector<std::string> notes;
  std::vector<CurvesSection> curves;
  for (std::size_t i = 0; i < curves_paths.size(); ++i) {
    CurvesSection section;
    section.input = load_curves_input(curves_paths[i]);
    for (std::size_t k = 0; k < section.input.plots.size(); ++k) {
      const CurvesInput::CurvePlot& plot = section.input.plots[k];
      std::vector<CurveSeries> series;
      for (std::size_t s = 0; s < plot.series.size(); ++s)
        if (!plot.series[s].points.empty())
          series.push_back({plot.series[s].label, policy_colour(s), plot.series[s].points});
      if (series.empty()) continue;
      const std::string file = "plots/curves-" + std::to_string(i + 1) + "-" + std::to_string(k + 1) + ".png";
      const std::string x_label = section.input.kind == "train" ? "optimizer step" : "fine-tuning step";
      section.plots.push_back({plot.title, file, encode_png(curve_plot(plot.title, x_label, series, plot.y_max), file)});
    }
    if (section.plots.empty()) notes.push_back(curves_paths[i] + ": no rows to plot");
    curves.push_back(std::move(section));
  }
  // Runs with other settings (another --duration, decide_every or background) are shown side by
  // side, as asked, but not without a word: merge and regress refuse such pairs.
  for (std::size_t i = 1; i < inputs.size(); ++i)
    if (inputs[i].settings != inputs[0].settings)
      notes.push_back(inputs[i].label + " ran with settings " +
                      (inputs[i].settings.is_null() ? "not recorded" : inputs[i].settings.dump()) + ", " +
                      inputs[0].label + " with " +
                      (inputs[0].settings.is_null() ? "none recorded" : inputs[0].settings.dump()) +
                      ": their metrics do not compare one to one");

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
      // A trajectory of another run (another policy or seed) would be drawn as this one's.
      if (g.traces[i] && ((!g.traces[i]->policy.empty() && !r.policy.empty() && g.traces[i]->policy != r.policy) || g.traces[i]->seed != r.seed))
        throw Error(trace_path(inputs[i].results_path, r.name, r.seed) + ": a trajectory of policy " +
                    g.traces[i]->policy + " seed " + std::to_string(g.traces[i]->seed) + ", but " +
                    inputs[i].results_path + " holds " + r.name + " of policy " + r.policy + " seed " +
                    std::to_string(r.seed) + "; was the folder mixed with another run's?");
      if (!g.traces[i] && r.status == "ok")
        notes.push_back(inputs[i].label + ": no trajectory file for " + r.name + " seed " + std::to_string(r.seed) +
                        " (" + trace_path(inputs[i].results_path, r.name, r.seed) + ")");
    }
  std::vector<ScenarioGroup> groups;
  for (auto& [key, g] : by_key) groups.push_back(std::move(g));

  // 3. Scenario pictures. Each distinct scenario file is opened in SUMO once for its road map
  // (the map does not depend on the seed); one SumoWorld at a time, as libsumo requires.
  std::map<std::string, std::optional<RoadMap>> maps;
  std::map<std::string, std::string> map_notes, scenario_names;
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
            // The network alone: the scenario's sumo_args (outputs, ports) play no part in a map.
            const Scenario scenario = load_scenario(scenario_file);
            scenario_names[scenario_file] = scenario.name;
            maps[scenario_file] = load_road_map(scenario.network);
          } catch (const Error& e) {
            maps[scenario_file] = std::nullopt;
            map_notes[scenario_file] = std::string("map unavailable: ") + e.what();
          }
        }
        if (!maps[scenario_file]) notes.push_back(g.name + ": " + map_notes[scenario_file]);
      }
      if (maps[scenario_file] && scenario_names[scenario_file] != g.name) {
        // A trajectory that names another scenario's file would be drawn on the wrong roads.
        g.map_note = "map unavailable: the trajectory's scenario_file " + scenario_file + " is scenario `" +
                     scenario_names[scenario_file] + "`, not `" + g.name + "`";
        notes.push_back(g.name + ": " + g.map_note);
      } else if (maps[scenario_file]) {
        map = &*maps[scenario_file];
      } else {
        g.map_note = map_notes[scenario_file];
      }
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
      HorizonSeries s{inputs[i].label, policy_colour(i),
                      std::vector<std::optional<double>>(kPaperHorizonsS.size())};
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
    const std::vector<double> horizons(kPaperHorizonsS.begin(), kPaperHorizonsS.end());
    plots.push_back({metric, file, encode_png(horizon_plot(title, horizons, series, y_max), file)});
  }
  if (plots.empty() && !inputs.empty())
    notes.push_back("no input has per-horizon metrics, so there are no metric plots");
  std::vector<PredictionSection> predictions;
  for (std::size_t i = 0; i < prediction_inputs.size(); ++i)
    predictions.push_back(prediction_section(std::move(prediction_inputs[i]), i, notes));

  // 5. The files, in one burst with SIGINT/SIGTERM held off, all written before any is renamed
  // into place: a stopped report, or one that cannot write a file (a full disk), leaves an
  // earlier report in --out whole, or this one whole, never a mix of the two.
  const HeldSignals held;
  const PaperTable table = paper_table(inputs);
  const fs::path out(options.out_dir);
  AtomicFileSet files;  // nothing replaces an earlier report's file until every file is written
  auto write = [&](const std::string& rel, const std::string& contents) {
    files.add((out / rel).string(), contents);
    summary.files.push_back(rel);
  };
  for (const Plot& p : plots) write(p.file, p.png);
  for (const CurvesSection& c : curves)
    for (const Plot& plot : c.plots) write(plot.file, plot.png);
  for (const PredictionSection& p : predictions) {
    for (const Plot& plot : p.plots) write(plot.file, plot.png);
    for (const PredictionSection::Strip& s : p.strips) write(s.file, s.png);
  }
  for (const ScenarioGroup& g : groups)
    if (!g.picture.empty()) write(g.picture, g.png);
  write("summary.csv", summary_csv(inputs));
  write("scenarios.csv", scenarios_csv(inputs));
  write("report.json", dump_json(report_json(inputs, predictions, curves, table, notes)));
  write("report.md", markdown(inputs, predictions, curves, table, plots, groups, notes));
  write("index.html", html(inputs, predictions, curves, table, plots, groups, notes));
  files.commit();
  summary.notes = notes;
  return summary;
}

}  // namespace bevsim::tools
