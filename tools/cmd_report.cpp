// bevsim report: metric reports over one or more results files (see tools/report.hpp).
#include <cstdio>
#include <memory>

#include "tools/command.hpp"
#include "tools/report/report.hpp"

namespace bevsim::tools {
namespace {

struct ReportArgs {
  std::vector<std::string> results;
  ReportOptions options;
  bool no_map = false;
};

int report_command(const ReportArgs& args) {
  ReportOptions options = args.options;
  options.draw_maps = !args.no_map;
  const ReportSummary summary = write_report(args.results, options);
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
      app.add_option("results", args->results, "results.json files (one per policy), written by `bevsim run` "
                                               "or `bevsim eval-open`")
          ->required();
      app.add_option("--out,-o", args->options.out_dir, "output folder")->required();
      app.add_option("--label", args->options.labels,
                     "names for the results files, in order: --label a,b or --label a --label b "
                     "(default: the policies, made unique)")
          ->delimiter(',')
          ->allow_extra_args(false);
      app.add_flag("--no-map", args->no_map, "do not open scenarios in SUMO to draw the road map under trajectories");
      app.add_option("--picture-size", args->options.picture_px, "longest side of scenario pictures, px")
          ->check(CLI::Range(200, 4000))
          ->capture_default_str();
      return [args] { return report_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
