// bevsim regress: run a suite and compare each scenario's metrics with a baseline.
// bevsim merge: join shard results into one results.json.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "sim/loop/runner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/mpi.hpp"
#include "tools/regress.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

struct RegressArgs {
  std::string suite;
  std::string policy = "idm";
  std::string baseline;
  std::string tolerance;
  std::string out = "regress";
  std::string junit;
  std::string shard;
  std::string device = "cpu";
  std::string background = "scenario";
  int jobs = 1;
  double timeout_s = 600.0;
  bool update_baseline = false;
  bool allow_new = false;
};

// Only the baseline entries of the (scenario, seed) pairs this run covers: with --shard the
// other slices are not "missing".
nlohmann::json baseline_for_items(nlohmann::json baseline, const std::vector<SuiteItem>& items) {
  std::set<std::pair<std::string, int>> keep;
  for (const SuiteItem& item : items) keep.emplace(item.scenario.name, item.seed);
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& s : baseline["scenarios"])
    if (keep.count({s["name"].get<std::string>(), s["seed"].get<int>()})) kept.push_back(s);
  baseline["scenarios"] = kept;
  return baseline;
}

int regress_command(const RegressArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  Suite suite = load_suite(args.suite);
  check_suite_checks(suite);
  const bool sharded = !args.shard.empty();
  if (sharded) {
    const std::size_t all = suite.items.size();
    suite.items = shard_items(suite.items, args.shard);
    if (suite.items.empty())
      throw Error("--shard " + args.shard + ": this slice of the suite's " + std::to_string(all) +
                  " item(s) is empty; use fewer shards");
  }
  if (args.baseline.empty())
    throw Error(args.update_baseline
                    ? "--update-baseline: give --baseline FILE to write"
                    : "--baseline: required (or give --update-baseline to write one)");
  if (args.update_baseline && sharded)
    throw Error(
        "--update-baseline: not with --shard, since the baseline would hold only one slice");
  if (args.allow_new && args.update_baseline)
    throw Error("--allow-new: only applies when comparing, not with --update-baseline");
  if (!args.junit.empty() && args.update_baseline)
    throw Error("--junit: a report of the comparison, and --update-baseline compares nothing; give one of them");
  // Under mpirun each rank takes its deterministic slice; rank 0 merges and compares.
  const MpiWorld mpi = mpi_world();
  const std::vector<SuiteItem> all_items = suite.items;
  if (mpi.size > 1)
    suite.items = shard_items(suite.items, std::to_string(mpi.rank + 1) + "/" + std::to_string(mpi.size));
  const ToleranceTable tolerances = args.tolerance.empty() ? ToleranceTable{} : load_tolerances(args.tolerance);
  check_policy_options(args.policy, 1);
  const std::unique_ptr<Policy> policy = make_policy(args.policy, args.device);
  const std::string policy_name = policy->name();
  // Everything that can be refused is refused before the suite runs; no output may be an input.
  std::vector<NamedPath> files = {{"--baseline", args.baseline, args.update_baseline},
                                  {"--junit", args.junit, true},
                                  {"--tolerance", args.tolerance}};
  for (const NamedPath& output : run_output_files(args.out)) files.push_back(output);
  for (const NamedPath& output : trajectory_outputs(args.out, suite)) files.push_back(output);
  for (const NamedPath& input : suite_inputs(suite)) files.push_back(input);
  if (args.policy.rfind("gpt:", 0) == 0) files.push_back({"the model", args.policy.substr(4)});
  check_distinct_files(files);
  check_sumo_args_spare(suite, files);
  // The ranks of one mpirun write the same outputs together (rank 0 the merged ones).
  const OutputLock lock = mpi.size > 1 ? OutputLock::shared : OutputLock::exclusive;
  nlohmann::json baseline;
  if (args.update_baseline) {
    prepare_output_file(args.baseline, "--baseline", lock);
  } else {
    baseline = read_json_file(args.baseline, "baseline");
    check_baseline(results_from_json(baseline, args.baseline), policy_name, suite.name,
                   args.baseline);
    if (sharded) baseline = baseline_for_items(baseline, all_items);
  }
  prepare_output_dir(args.out, "--out", lock);
  check_output_names(args.out, suite);
  if (!args.junit.empty()) prepare_output_file(args.junit, "--junit", lock);

  RunOptions options;
  options.keep_paths = true;
  options.background = background_override(args.background);
  if (!args.update_baseline)  // a baseline run with other settings cannot gate this run
    check_same_settings(run_settings(options), "this run", results_from_json(baseline, args.baseline).settings,
                        args.baseline);
  WorkerOptions workers;
  workers.jobs = args.jobs;
  workers.timeout_s = args.timeout_s;
  // An MPI rank is a process of its own already: no forked workers (MPI and fork() mix badly).
  workers.in_process = mpi.size > 1 && args.jobs == 1;
  std::vector<ScenarioResult> results = run_suite(suite.items, *policy, args.policy, args.device, options, workers);
  if (mpi.size > 1) {
    nlohmann::json mine = nlohmann::json::array();
    for (const ScenarioResult& r : results) mine.push_back(to_json(r, /*with_paths=*/true));
    const std::vector<std::string> gathered = mpi_gather(json_text(mine));
    mpi_finalize();
    if (mpi.rank != 0) return 0;  // rank 0 reports for the whole suite
    results.clear();
    for (const std::string& part : gathered)
      for (const auto& entry : nlohmann::json::parse(part)) results.push_back(scenario_result_from_json(entry));
    std::sort(results.begin(), results.end(), [](const ScenarioResult& a, const ScenarioResult& b) {
      return a.name != b.name ? a.name < b.name : a.seed < b.seed;
    });
    suite.items = all_items;
    std::printf("regress: merged the results of %d MPI ranks\n", mpi.size);
  }
  const int failed = write_run_outputs(args.out, suite, *policy, results, options, "regress", args.policy,
                                       wall_start);
  const nlohmann::json current = read_json_file(args.out + "/results.json", "results file");
  if (args.update_baseline) {
    if (failed > 0) {
      std::fprintf(stderr, "regress: %d scenario(s) failed; the baseline was not updated\n", failed);
      return 2;
    }
    write_file_atomic(args.baseline, dump_json(current));
    std::printf("regress: wrote baseline %s\n", args.baseline.c_str());
    // A failed check is a finding whatever the baseline: say so, and exit 1.
    const std::vector<std::string> failed_checks_of_run = failed_checks(results);
    for (const std::string& f : failed_checks_of_run) std::printf("regress: FAILED check: %s\n", f.c_str());
    return failed_checks_of_run.empty() ? 0 : 1;
  }
  CompareOptions compare;
  compare.allow_new = args.allow_new;
  compare.baseline_name = args.baseline;
  const Comparison comparison = compare_results(baseline, current, tolerances, compare);
  std::printf("%s", format_comparison(comparison).c_str());
  if (!args.junit.empty()) write_file_atomic(args.junit, junit_xml(current, comparison, suite.name));
  return comparison.exit_code();
}

const char* const kGateRules =
    "Exit codes:\n"
    "  0  no finding\n"
    "  1  a finding: a metric worse than its tolerance, a baseline scenario missing from the run, "
    "a\n"
    "     baseline metric missing from the results, or a scenario or metric the baseline lacks\n"
    "     (new; --allow-new lists them without failing)\n"
    "  2  an error: a scenario failed, or the baseline cannot gate this run (unreadable, no or\n"
    "     another `format`, another policy or suite, no scenarios, a non-numeric or contradictory\n"
    "     metric, an unknown field, an entry without metrics, a failed scenario in it); bad options\n"
    "     or input files\n"
    "With --shard i/n only the baseline's scenarios of that slice are expected.";

const CommandRegistration regress_registration(
    "regress",
    "Run a suite and compare its metrics with a baseline (exit 0 ok, 1 a finding, 2 an error)",
    [](CLI::App& app) {
      auto args = std::make_shared<RegressArgs>();
      app.footer(kGateRules);
      app.add_option("suite", args->suite, "suite or scenario YAML")
          ->required()
          ->check(existing_file());
      app.add_option("--policy,-p", args->policy, std::string("policy: ") + policy_help())->capture_default_str();
      app.add_option("--baseline,-b", args->baseline, "baseline results.json to compare with (or to write)");
      app.add_option("--tolerance,-t", args->tolerance,
                     "tolerance YAML (default: abs 0.05, rel 5%)")
          ->check(existing_file());
      add_jobs_option(app, args->jobs, "worker processes");
      add_timeout_option(app, args->timeout_s);
      add_background_option(app, args->background);
      app.add_option("--out,-o", args->out, "output folder for results.json and run.json")->capture_default_str();
      CLI::Option* junit = app.add_option("--junit", args->junit, "also write a JUnit XML report here");
      app.add_option("--shard", args->shard, "run only the deterministic slice i/n (e.g. 2/4)");
      add_device_option(app, args->device, "torch device for gpt policies");
      app.add_flag("--update-baseline", args->update_baseline, "write the results as the new baseline (atomically)");
      app.add_flag("--allow-new", args->allow_new,
                   "scenarios and metrics that the baseline lacks are listed, not findings (a "
                   "growing suite)");
      return [args, junit] {
        if (junit->count() > 0 && args->junit.empty()) throw Error("--junit: the file name is empty");
        return regress_command(*args);
      };
    });

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out = "results.json";
};

const CommandRegistration merge_registration(
    "merge", "Join results.json files of shards (--shard i/n) into one, as a whole run would write it",
    [](CLI::App& app) {
      auto args = std::make_shared<MergeArgs>();
      app.add_option("inputs", args->inputs, "results.json files")
          ->required()
          ->check(existing_file());
      app.add_option("--out,-o", args->out, "merged results.json")->capture_default_str();
      return [args] {
        std::vector<NamedPath> files = {{"--out", args->out, true}};
        for (const std::string& path : args->inputs) files.push_back({"an input", path});
        check_distinct_files(files);
        prepare_output_file(args->out, "--out");
        std::vector<std::pair<std::string, nlohmann::json>> docs;
        for (const std::string& path : args->inputs)
          docs.emplace_back(path, read_json_file(path, "results file"));
        const nlohmann::json merged = merge_results(docs);
        write_file_atomic(args->out, dump_json(merged));
        std::printf("merge: wrote %s (%zu scenarios from %zu files)\n", args->out.c_str(),
                    merged["scenarios"].size(), docs.size());
        return 0;
      };
    });

}  // namespace
}  // namespace bevsim::tools
