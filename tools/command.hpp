// Subcommand registry of the `bevsim` CLI. Each tools/cmd_<name>.cpp registers itself with a
// static `CommandRegistration`; main() builds the CLI11 app from the registry.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace bevsim::tools {

// Adds the options of one subcommand to `app` and returns the action that runs it. The action
// returns the process exit code (0 success, 1 a finding such as a regression, 2 an error).
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct CommandRegistration {
  CommandRegistration(const std::string& name, const std::string& description, CommandSetup setup);
};

}  // namespace bevsim::tools
