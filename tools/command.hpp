// Subcommand registry of the `bevsim` CLI, and the option checks the subcommands share. Each
// tools/cmd_<name>.cpp registers itself with a static `CommandRegistration`; main() builds the
// CLI11 app from the registry. Defined in tools/main.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

#include "sim/world/scenario.hpp"

namespace bevsim::tools {

// Adds the options of one subcommand to `app` and returns the action that runs it. The action
// returns the process exit code (0 success, 1 a finding such as a regression, 2 an error).
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct CommandRegistration {
  CommandRegistration(const std::string& name, const std::string& description, CommandSetup setup);
};

// ---- option checks --------------------------------------------------------------------------
// CLI11's own range checks print a double's range with 309 digits and accept nan; these say
// "--flag: must be ..." in plain numbers, and refuse nan and inf.

// An integer in [lo, hi].
CLI::Validator int_range(long long lo, long long hi);
// A finite number in [lo, hi]; `unit` for the message (" s").
CLI::Validator number_range(double lo, double hi, const std::string& unit = "");
// An existing file (not a folder).
CLI::Validator existing_file();

// The options several commands share, each with its range in the help text.
void add_jobs_option(CLI::App& app, int& jobs, const std::string& what);  // -j/--jobs in [1, 1024]
void add_timeout_option(CLI::App& app, double& timeout_s);                // --timeout, s; 0 = none
void add_seed_option(CLI::App& app, int& seed, const std::string& what);  // --seed in [0, 2^31-1]
// --device: cpu, cuda or cuda:N (torch's device names).
void add_device_option(CLI::App& app, std::string& device, const std::string& what);
// --duration: 0 (each scenario's own) or in [0.1, kMaxScenarioDurationS] s (at least a tick).
void add_duration_option(CLI::App& app, double& duration_s, const std::string& what);

// --background scenario|reactive|replay: `scenario` keeps each scenario's own `background`; the
// others override it for every scenario (replay for `track` regressions that must reproduce the
// expert exactly).
void add_background_option(CLI::App& app, std::string& background);
// The override of --background's value (empty for `scenario`).
std::optional<Background> background_override(const std::string& background);

// Refuses a `gpt:<model>` whose model is missing or a folder, and options that the policy cannot
// honour: a gpt policy decides every tick (its tokens are one per tick), so --decide-every must
// be 1 for it.
void check_policy_options(const std::string& policy_spec, int decide_every);

// Checks, before a run, that every output file named after a suite item stays inside `out`
// (trajectories/<name>-s<seed>.json).
void check_output_names(const std::string& out, const Suite& suite);

}  // namespace bevsim::tools
