// bevsim report: metric reports over one or more results files (see tools/report/report.hpp).
#include <cstdio>
#include <memory>
#include <set>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/command.hpp"
#include "tools/report/report.hpp"

namespace bevsim::tools {
namespace {

struct ReportArgs {
  std::vector<std::string> results;
  ReportOptions options;
  bool no_map = false;
  bool allow_different_scenarios = false;
};

using ScenarioSet = std::set<std::pair<std::string, int>>;

ScenarioSet scenario_set(const ReportInput& in) {
  ScenarioSet out;
  for (const ScenarioResult& r : in.scenarios) out.emplace(r.name, r.seed);
  return out;
}

// Loads every input (so that a bad one stops the report before anything is written) and
// compares their (scenario, seed) sets: a side-by-side table of runs over different scenarios
// compares different things, so that is refused unless asked for, and then noted.
std::vector<std::string> check_same_scenarios(const std::vector<std::string>& all_paths, bool allow) {
  std::vector<std::string> paths;  // the results files; prediction files have no scenario rows
  for (const std::string& path : all_paths)
    if (!is_prediction_file(path) && !is_curves_file(path)) paths.push_back(path);
  std::vector<ScenarioSet> sets;
  for (const std::string& path : paths) sets.push_back(scenario_set(load_report_input(path)));
  std::vector<std::string> notes;
  if (sets.empty()) return notes;
  const ScenarioSet& first = sets.front();
  for (std::size_t i = 1; i < paths.size(); ++i) {
    const ScenarioSet& other = sets[i];
    if (other == first) continue;
    std::vector<std::string> only_first, only_other;
    for (const auto& key : first)
      if (!other.count(key))
        only_first.push_back(key.first + " seed " + std::to_string(key.second));
    for (const auto& key : other)
      if (!first.count(key))
        only_other.push_back(key.first + " seed " + std::to_string(key.second));
    std::string what = paths[i] + ": its scenarios differ from those of " + paths[0] + " (";
    if (!only_first.empty())
      what += std::to_string(only_first.size()) + " only in the first, e.g. " + only_first.front();
    if (!only_first.empty() && !only_other.empty()) what += "; ";
    if (!only_other.empty())
      what += std::to_string(only_other.size()) + " only in this one, e.g. " + only_other.front();
    what += ")";
    if (!allow)
      throw Error(what +
                  "; the suite averages would compare different scenarios "
                  "(--allow-different-scenarios to go on)");
    notes.push_back(what);
  }
  return notes;
}

int report_command(const ReportArgs& args) {
  ReportOptions options = args.options;
  options.draw_maps = !args.no_map;
  const std::vector<std::string> mismatch =
      check_same_scenarios(args.results, args.allow_different_scenarios);
  std::vector<NamedPath> files;
  for (const char* name : {"summary.csv", "scenarios.csv", "report.json", "report.md", "index.html"})
    files.push_back({std::string("--out's ") + name, options.out_dir + "/" + name, true});
  for (const std::string& input : args.results) files.push_back({"an input", input});
  check_distinct_files(files);
  prepare_output_dir(options.out_dir, "--out");
  const ReportSummary summary = write_report(args.results, options);
  for (const std::string& note : mismatch) std::printf("note: %s\n", note.c_str());
  for (const std::string& note : summary.notes) std::printf("note: %s\n", note.c_str());
  std::printf("wrote %s/index.html, report.md, report.json, summary.csv, scenarios.csv (%zu files in all)\n",
              options.out_dir.c_str(), summary.files.size());
  return 0;
}

const CommandRegistration registration(
    "report",
    "Compare results files side by side: DIR/report.md, a self-contained DIR/index.html, CSVs and plots",
    [](CLI::App& app) {
      auto args = std::make_shared<ReportArgs>();
      app.add_option("results", args->results,
                     "results.json files (one per policy), written by `bevsim run` "
                     "or `bevsim eval-open`, all over the same scenarios; and prediction.json files of "
                     "`bevsim predict` (a section each: IoU/MSE versus horizon and strips); and curves files "
                     "NAME.train.csv of `bevsim train` and NAME.finetune.csv of `bevsim finetune` (a section "
                     "each: losses and closed-loop CR/ORda/progress versus step)")
          ->required();
      app.add_option("--out,-o", args->options.out_dir, "output folder")->required();
      app.add_option("--label", args->options.labels,
                     "names for the results files, in order: --label a,b or --label a --label b "
                     "(default: the policies, made unique)")
          ->delimiter(',')
          ->allow_extra_args(false);
      app.add_flag("--no-map", args->no_map, "do not open scenarios in SUMO to draw the road map under trajectories");
      app.add_flag("--allow-different-scenarios", args->allow_different_scenarios,
                   "compare results files whose (scenario, seed) sets differ (said in the notes)");
      app.add_option("--picture-size", args->options.picture_px,
                     "longest side of scenario pictures, px")
          ->check(int_range(200, 4000))
          ->capture_default_str();
      return [args] { return report_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
