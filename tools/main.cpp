// bevsim: command-line entry point. Subcommands live in tools/cmd_*.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "sim/world/error.hpp"
#include "tools/command.hpp"

namespace bevsim::tools {
namespace {
struct Entry {
  std::string description;
  CommandSetup setup;
};
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> commands;
  return commands;
}
}  // namespace

CommandRegistration::CommandRegistration(const std::string& name, const std::string& description,
                                         CommandSetup setup) {
  registry()[name] = Entry{description, std::move(setup)};
}

}  // namespace bevsim::tools

int main(int argc, char** argv) {
  using namespace bevsim::tools;
  // SUMO validates its XML inputs against schemas under SUMO_HOME; Debian sets it only in
  // login shells.
  setenv("SUMO_HOME", "/usr/share/sumo", /*overwrite=*/0);

  CLI::App app{"bevsim " BEVSIM_VERSION
               ": a closed-loop driving simulator (SUMO traffic, BEV rasters, a GPT agent,\n"
               "a min-jerk planner and Box2D scoring). Run `bevsim <command> --help` for details."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "bevsim " BEVSIM_VERSION);
  std::map<CLI::App*, std::function<int()>> actions;
  for (auto& [name, entry] : registry()) {
    CLI::App* sub = app.add_subcommand(name, entry.description);
    actions[sub] = entry.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    try {
      return action();
    } catch (const bevsim::Error& e) {
      std::fprintf(stderr, "bevsim: error: %s\n", e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bevsim: error: %s\n", e.what());
      return 2;
    }
  }
  return 2;
}
