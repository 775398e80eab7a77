// bevsim run: closed-loop runs of a scenario or a suite under one policy.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "sim/loop/runner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/regress.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

struct RunArgs {
  std::string input;
  std::string policy = "expert";
  std::string out = "results";
  double duration_s = 0.0;
  int seed = -1;
  int decide_every = 1;
  bool gui = false;
  std::string device = "cpu";
  std::string background = "scenario";
  int jobs = 1;
  double timeout_s = 600.0;
  std::string shard;
};

int run_command(const RunArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The input is checked before it is parsed, and then every file of its scenarios.
  std::vector<NamedPath> files = run_output_files(args.out);
  files.push_back({"the input", args.input});
  check_distinct_files(files);
  Suite suite = load_suite(args.input);
  files = run_output_files(args.out);
  for (const NamedPath& output : trajectory_outputs(args.out, suite)) files.push_back(output);
  for (const NamedPath& input : suite_inputs(suite)) files.push_back(input);
  if (args.policy.rfind("gpt:", 0) == 0) files.push_back({"the model", args.policy.substr(4)});
  check_distinct_files(files);
  check_sumo_args_spare(suite, files);
  check_suite_checks(suite);
  check_policy_options(args.policy, args.decide_every);
  override_seed(suite, args.seed);
  RunOptions options;
  check_duration_override(suite, args.duration_s);
  options.duration_s = args.duration_s;
  options.decide_every = args.decide_every;
  options.gui = args.gui;
  // sumo-gui without a display retries its connection for a minute and then dies of SIGPIPE.
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if (args.gui && (display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0'))
    throw bevsim::Error("--gui: no display to show sumo-gui on (neither DISPLAY nor WAYLAND_DISPLAY is set)");
  options.keep_paths = true;
  options.background = background_override(args.background);

  if (!args.shard.empty()) suite.items = shard_items(suite.items, args.shard);
  const std::unique_ptr<Policy> policy = make_policy(args.policy, args.device);  // fails early on a bad name
  prepare_output_dir(args.out, "--out");
  check_output_names(args.out, suite);
  WorkerOptions workers;
  workers.jobs = args.jobs;
  workers.timeout_s = args.timeout_s;
  workers.in_process = args.gui;
  const std::vector<ScenarioResult> results = run_suite(suite.items, *policy, args.policy, args.device, options, workers);
  const int failed = write_run_outputs(args.out, suite, *policy, results, options, "run", args.policy, wall_start);
  // The scenarios' checks are reported here; `regress` gates on them.
  for (const std::string& f : failed_checks(results)) std::fprintf(stderr, "run: check failed: %s\n", f.c_str());
  return failed > 0 ? 2 : 0;
}

const CommandRegistration registration(
    "run", "Run a scenario or suite in closed loop and write DIR/results.json and DIR/run.json",
    [](CLI::App& app) {
      auto args = std::make_shared<RunArgs>();
      app.add_option("input", args->input, "scenario or suite YAML")
          ->required()
          ->check(existing_file());
      app.add_option("--policy,-p", args->policy, std::string("policy: ") + policy_help())->capture_default_str();
      app.add_option("--out,-o", args->out, "output folder (made if missing; must be writable)")
          ->capture_default_str();
      add_duration_option(app, args->duration_s,
                          "override every scenario's duration, s (0 = keep)");
      add_seed_option(app, args->seed, "override every scenario's seed");
      app.add_option("--decide-every", args->decide_every,
                     "ticks between policy decisions (gpt policies: 1 only)")
          ->check(int_range(1, 1000))
          ->capture_default_str();
      add_device_option(app, args->device, "torch device for gpt policies");
      add_jobs_option(app, args->jobs,
                      "worker processes (libsumo runs one simulation per process)");
      add_timeout_option(app, args->timeout_s);
      add_background_option(app, args->background);
      app.add_option("--shard", args->shard, "run only the deterministic slice i/n of the suite (e.g. 2/4)");
      app.add_flag("--gui", args->gui, "show the closed-loop pass live in sumo-gui (needs a display)");
      return [args] { return run_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
