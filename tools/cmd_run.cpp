// bevsim run: closed-loop runs of a scenario or a suite under one policy.
#include <chrono>
#include <cstdio>

#include "sim/io.hpp"
#include "sim/loop.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"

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
};

int run_command(const RunArgs& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  Suite suite = load_suite(args.input);
  if (args.seed >= 0)
    for (SuiteItem& item : suite.items) item.seed = args.seed;
  RunOptions options;
  options.duration_s = args.duration_s;
  options.decide_every = args.decide_every;
  options.gui = args.gui;
  std::unique_ptr<Policy> policy = make_policy(args.policy, args.device);

  std::vector<ScenarioResult> results;
  nlohmann::json timings = nlohmann::json::array();
  int failed = 0;
  for (std::size_t i = 0; i < suite.items.size(); ++i) {
    const SuiteItem& item = suite.items[i];
    const auto t0 = std::chrono::steady_clock::now();
    ScenarioResult r = run_scenario(item.scenario, item.seed, *policy, options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.status != "ok") ++failed;
    std::printf("[%zu/%zu] %-24s seed=%-4d policy=%-8s %-6s ticks=%-5ld ego=%.1fm  %.2fs%s%s\n", i + 1,
                suite.items.size(), r.name.c_str(), r.seed, r.policy.c_str(), r.status.c_str(), r.ticks,
                r.ego_distance_m, wall, r.error.empty() ? "" : "  error: ", r.error.c_str());
    std::fflush(stdout);
    timings.push_back({{"name", r.name}, {"seed", r.seed}, {"wall_s", wall}});
    results.push_back(std::move(r));
  }
  const std::string results_path = args.out + "/results.json";
  write_file_atomic(results_path, dump_json(results_document(suite.name, policy->name(), results)));
  nlohmann::json run = provenance();
  run["command"] = "run";
  run["input"] = suite.file;
  run["policy"] = args.policy;
  run["scenarios"] = timings;
  run["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_file_atomic(args.out + "/run.json", dump_json(run));
  std::printf("wrote %s (%zu scenarios, %d failed)\n", results_path.c_str(), results.size(), failed);
  return failed > 0 ? 2 : 0;
}

const CommandRegistration registration(
    "run", "Run a scenario or suite in closed loop and write DIR/results.json and DIR/run.json",
    [](CLI::App& app) {
      auto args = std::make_shared<RunArgs>();
      app.add_option("input", args->input, "scenario or suite YAML")->required()->check(CLI::ExistingFile);
      app.add_option("--policy,-p", args->policy, std::string("policy: ") + policy_help())->capture_default_str();
      app.add_option("--out,-o", args->out, "output folder")->capture_default_str();
      app.add_option("--duration", args->duration_s, "override every scenario's duration, s (0 = keep)");
      app.add_option("--seed", args->seed, "override every scenario's seed");
      app.add_option("--decide-every", args->decide_every, "ticks between policy decisions")
          ->check(CLI::PositiveNumber)->capture_default_str();
      app.add_option("--device", args->device, "torch device for gpt policies: cpu or cuda")->capture_default_str();
      app.add_flag("--gui", args->gui, "show the closed-loop pass live in sumo-gui (needs a display)");
      return [args] { return run_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
