// Helpers shared by the subcommands: policy construction, provenance, progress.
#pragma once

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/loop/runner.hpp"
#include "sim/world/policy.hpp"
#include "sim/world/io.hpp"
#include "sim/world/results.hpp"
#include "sim/world/scenario.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {

// Makes a policy from its CLI name: expert | cv | idm | gpt:<model.pt>. Throws bevsim::Error
// naming the flag for an unknown name. `device` applies to gpt only.
std::unique_ptr<Policy> make_policy(const std::string& spec, const std::string& device = "cpu");
// The names accepted by make_policy, for --help.
const char* policy_help();

// Provenance for run.json and reports: bevsim version, git commit, host, start time.
nlohmann::json provenance();

// results.json: {"suite", "policy", "settings", "scenarios": [...], "summary": {...}},
// deterministic; `settings` is left out when null.
nlohmann::json results_document(const std::string& suite, const std::string& policy,
                                const std::vector<ScenarioResult>& results,
                                const nlohmann::json& settings = nullptr);

// The settings of a run that change its results without changing the suite, as results.json
// records them: {"duration_s": 0 (each scenario's own) or the override, "decide_every",
// "background": "scenario" (each scenario's own) or the override}. `merge` refuses shards whose
// settings differ, and `regress` a baseline made with other settings.
nlohmann::json run_settings(const RunOptions& options);

// Throws bevsim::Error "<file>: settings.<key>: why" when `settings` (of the document `file`)
// differ from `expected` (of `expected_file`); nothing when either is null (a document written
// before settings were recorded).
void check_same_settings(const nlohmann::json& settings, const std::string& file,
                         const nlohmann::json& expected, const std::string& expected_file);

// Writes DIR/results.json (deterministic), DIR/run.json (what varies: wall times, host,
// versions) and DIR/trajectories/<name>-s<seed>.json (executed and reference ego paths and
// events, for reports). Returns the number of failed scenarios.
int write_run_outputs(const std::string& dir, const Suite& suite, const Policy& policy,
                      const std::vector<ScenarioResult>& results, const RunOptions& options,
                      const std::string& command, const std::string& policy_spec,
                      std::chrono::steady_clock::time_point wall_start);

// DIR/results.json and DIR/run.json, the outputs of write_run_outputs and eval-open, for
// check_distinct_files.
std::vector<NamedPath> run_output_files(const std::string& dir);

// The files a suite reads (its own file, and each scenario's YAML, network, routes and additional
// files), for check_distinct_files against a command's outputs.
std::vector<NamedPath> suite_inputs(const Suite& suite);
// DIR/trajectories/<name>-s<seed>.json of every item, the files write_run_outputs writes.
std::vector<NamedPath> trajectory_outputs(const std::string& dir, const Suite& suite);

// --seed N for every scenario: each item gets seed N, and a suite's several seeds of a scenario
// become one item (so that no run is made twice). A negative seed keeps the suite's seeds.
// Throws bevsim::Error "<scenario file>: sumo_args: ..." when a value in a scenario's sumo_args
// names one of `files` (the command's inputs and outputs), which SUMO could write over.
void check_sumo_args_spare(const Suite& suite, const std::vector<NamedPath>& files);

// --duration (`duration_s` > 0) must cover at least one tick of each scenario it overrides.
void check_duration_override(const Scenario& scenario, double duration_s);
void check_duration_override(const Suite& suite, double duration_s);

void override_seed(Suite& suite, int seed);

// Refuses, before anything runs, a scenario whose `checks:` name a metric key that a closed-loop
// result does not have (bevsim::Error "file:line: checks.<key>: why").
void check_suite_checks(const Suite& suite);

// "a.db,b.db" -> {"a.db", "b.db"} (empty items dropped), for options that take several files.
std::vector<std::string> split_commas(const std::string& s);

// Escapes &, <, >, " and ' for HTML and XML text and attribute values.
std::string markup_escape(const std::string& s);

// Runs suite items under `policy`, made by make_policy(policy_spec, device), each in a worker
// process (see tools/workers.hpp). A forked worker runs its own copy of `policy` as it stood
// before any run, so a model is read once per suite, not once per item; run in process, each
// item gets a fresh policy from the spec. The results are in item order.
std::vector<ScenarioResult> run_suite(const std::vector<SuiteItem>& items, Policy& policy,
                                      const std::string& policy_spec, const std::string& device,
                                      const RunOptions& options, const WorkerOptions& workers);

}  // namespace bevsim::tools
