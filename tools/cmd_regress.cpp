// bevsim regress: run a suite and compare each scenario's metrics with a baseline.
// bevsim merge: join shard results into one results.json.
#include <chrono>
#include <algorithm>
#include <cstdio>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/loop/runner.hpp"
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
  int jobs = 1;
  double timeout_s = 600.0;
  bool update_baseline = false;
};

nlohmann::json read_json(const std::string& path) {
  try {
    return nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(path + ": not valid JSON: " + e.what());
  }
}

int regress_command(const RegressArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  Suite suite = load_suite(args.suite);
  if (!args.shard.empty()) suite.items = shard_items(suite.items, args.shard);
  // Under mpirun each rank takes its deterministic slice; rank 0 merges and compares.
  const MpiWorld mpi = mpi_world();
  const std::vector<SuiteItem> all_items = suite.items;
  if (mpi.size > 1)
    suite.items = shard_items(suite.items, std::to_string(mpi.rank + 1) + "/" + std::to_string(mpi.size));
  const ToleranceTable tolerances = args.tolerance.empty() ? ToleranceTable{} : load_tolerances(args.tolerance);
  nlohmann::json baseline;
  if (!args.update_baseline) {
    if (args.baseline.empty()) throw Error("--baseline: required (or give --update-baseline to write one)");
    baseline = read_json(args.baseline);
  }
  const std::string policy_name = make_policy(args.policy, args.device)->name();
  RunOptions options;
  options.keep_paths = true;
  WorkerOptions workers;
  workers.jobs = args.jobs;
  workers.timeout_s = args.timeout_s;
  // An MPI rank is a process of its own already: no forked workers (MPI and fork() mix badly).
  workers.in_process = mpi.size > 1 && args.jobs == 1;
  std::vector<ScenarioResult> results = run_suite(suite.items, args.policy, args.device, options, workers);
  if (mpi.size > 1) {
    nlohmann::json mine = nlohmann::json::array();
    for (const ScenarioResult& r : results) mine.push_back(to_json(r, /*with_paths=*/true));
    const std::vector<std::string> gathered = mpi_gather(mine.dump());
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
  const int failed = write_run_outputs(args.out, suite, policy_name, results, "regress", args.policy, wall_start);
  const nlohmann::json current = read_json(args.out + "/results.json");
  if (args.update_baseline) {
    if (args.baseline.empty()) throw Error("--update-baseline: give --baseline FILE to write");
    if (failed > 0) {
      std::fprintf(stderr, "regress: %d scenario(s) failed; the baseline was not updated\n", failed);
      return 2;
    }
    write_file_atomic(args.baseline, dump_json(current));
    std::printf("regress: wrote baseline %s\n", args.baseline.c_str());
    return 0;
  }
  const Comparison comparison = compare_results(baseline, current, tolerances);
  std::printf("%s", format_comparison(comparison).c_str());
  if (!args.junit.empty()) write_file_atomic(args.junit, junit_xml(current, comparison, suite.name));
  return comparison.exit_code();
}

const CommandRegistration regress_registration(
    "regress",
    "Run a suite and compare its metrics with a baseline (exit 0 ok, 1 regression, 2 errors)",
    [](CLI::App& app) {
      auto args = std::make_shared<RegressArgs>();
      app.add_option("suite", args->suite, "suite or scenario YAML")->required()->check(CLI::ExistingFile);
      app.add_option("--policy,-p", args->policy, std::string("policy: ") + policy_help())->capture_default_str();
      app.add_option("--baseline,-b", args->baseline, "baseline results.json to compare with (or to write)");
      app.add_option("--tolerance,-t", args->tolerance, "tolerance YAML (default: abs 0.05, rel 5%)");
      app.add_option("-j,--jobs", args->jobs, "worker processes")->check(CLI::PositiveNumber)->capture_default_str();
      app.add_option("--timeout", args->timeout_s, "per-scenario wall-clock limit, s")->capture_default_str();
      app.add_option("--out,-o", args->out, "output folder for results.json and run.json")->capture_default_str();
      app.add_option("--junit", args->junit, "also write a JUnit XML report here");
      app.add_option("--shard", args->shard, "run only the deterministic slice i/n (e.g. 2/4)");
      app.add_option("--device", args->device, "torch device for gpt policies")->capture_default_str();
      app.add_flag("--update-baseline", args->update_baseline, "write the results as the new baseline (atomically)");
      return [args] { return regress_command(*args); };
    });

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out = "results.json";
};

const CommandRegistration merge_registration(
    "merge", "Join results.json files of shards (--shard i/n) into one, as a whole run would write it",
    [](CLI::App& app) {
      auto args = std::make_shared<MergeArgs>();
      app.add_option("inputs", args->inputs, "results.json files")->required()->check(CLI::ExistingFile);
      app.add_option("--out,-o", args->out, "merged results.json")->capture_default_str();
      return [args] {
        std::vector<std::pair<std::string, nlohmann::json>> docs;
        for (const std::string& path : args->inputs) docs.emplace_back(path, read_json(path));
        const nlohmann::json merged = merge_results(docs);
        write_file_atomic(args->out, dump_json(merged));
        std::printf("merge: wrote %s (%zu scenarios from %zu files)\n", args->out.c_str(),
                    merged["scenarios"].size(), docs.size());
        return 0;
      };
    });

}  // namespace
}  // namespace bevsim::tools
