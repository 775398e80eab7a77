// bevsim: command-line entry point, the subcommand registry and the shared option checks of
// tools/command.hpp. Subcommands live in tools/cmd_*.cpp.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <iostream>
#include <new>
#include <sstream>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/results.hpp"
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

std::string plain(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A validator of the finite numbers that `accept` takes; its message and help name `range`.
CLI::Validator number_validator(const std::string& range, std::function<bool(double)> accept) {
  return CLI::Validator(
      [range, accept](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        // strtod also reads C hex floats ("0x2"), which YAML numbers and integer flags refuse.
        const bool decimal = text.find_first_of("xX") == std::string::npos;
        if (!decimal) return "must be " + range + " (a decimal number), not `" + text + "`";
        const bool ok = !text.empty() && *end == '\0' && std::isfinite(v) && accept(v);
        return ok ? "" : "must be " + range + ", not `" + text + "`";
      },
      range);
}

// A command line names commands before any option: the first word that is not an option must be
// a command of the app reached so far (`bevsim fine-tune --help` would otherwise print the main
// help and exit 0). Only apps without positionals and without value options are walked, so a
// word there cannot be an option's value.
std::string unknown_command(const CLI::App& app, int argc, char** argv) {
  const CLI::App* current = &app;
  std::string path = "bevsim";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] == '-') continue;
    const auto subs = current->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty()) return "";
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : subs)
      if (sub->check_name(arg)) next = sub;
    if (!next) {
      std::string names;
      for (const CLI::App* sub : subs) names += (names.empty() ? "" : ", ") + sub->get_name();
      return "unknown command `" + path + " " + arg + "`; the commands are: " + names;
    }
    current = next;
    path += " " + arg;
  }
  return "";
}
}  // namespace

CommandRegistration::CommandRegistration(const std::string& name, const std::string& description,
                                         CommandSetup setup) {
  registry()[name] = Entry{description, std::move(setup)};
}

CLI::Validator int_range(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
          return "must be an integer in " + range + ", not `" + text + "`";
        // CLI11 reads `010` as octal 8 (and a check cannot change the text it reads).
        const std::size_t digits = text.find_first_not_of("+-");
        if (text.size() > digits + 1 && text[digits] == '0')
          return "must be an integer in " + range + " without a leading zero (it would read as octal), not `" +
                 text + "`";
        return "";
      },
      "in " + range);
}

CLI::Validator number_range(double lo, double hi, const std::string& unit) {
  return number_validator("a number in [" + plain(lo) + ", " + plain(hi) + "]" + unit,
                          [lo, hi](double v) { return v >= lo && v <= hi; });
}

CLI::Validator existing_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) return not_found_reason(path, "no such file") + ": " + path;
        if (std::filesystem::is_directory(path, ec)) return "is a folder, not a file: " + path;
        return "";
      },
      "FILE");
}

void add_jobs_option(CLI::App& app, int& jobs, const std::string& what) {
  app.add_option("-j,--jobs", jobs, what)->check(int_range(1, 1024))->capture_default_str();
}

void add_timeout_option(CLI::App& app, double& timeout_s) {
  app.add_option("--timeout", timeout_s,
                 "per-scenario wall-clock limit, s; a hung scenario fails (0 = no limit)")
      ->check(number_range(0.0, 7 * 24 * 3600.0, " s"))
      ->capture_default_str();
}

void add_seed_option(CLI::App& app, int& seed, const std::string& what) {
  app.add_option("--seed", seed, what)->check(int_range(0, 2147483647));
}

void add_duration_option(CLI::App& app, double& duration_s, const std::string& what) {
  app.add_option("--duration", duration_s, what)
      ->check(number_validator(
          "0 or in [0.1, " + plain(kMaxScenarioDurationS) + "] s (at least a tick)",
          [](double v) { return v == 0.0 || (v >= 0.1 && v <= kMaxScenarioDurationS); }));
}

void add_device_option(CLI::App& app, std::string& device, const std::string& what) {
  app.add_option("--device", device, what + ": cpu, cuda or cuda:N")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            // N up to 4 digits: no machine has more GPUs, and a longer number would overflow.
            const bool cuda_n = text.rfind("cuda:", 0) == 0 && text.size() > 5 && text.size() <= 9 &&
                                text.find_first_not_of("0123456789", 5) == std::string::npos;
            return text == "cpu" || text == "cuda" || cuda_n
                       ? ""
                       : "must be cpu, cuda or cuda:N (N from 0 to 9999), not `" + text + "`";
          },
          "cpu|cuda|cuda:N"))
      ->capture_default_str();
}

void add_background_option(CLI::App& app, std::string& background) {
  app.add_option("--background", background,
                 "background traffic: scenario (each scenario's own), reactive, or replay (every "
                 "background actor replays the reference pass)")
      ->check(CLI::IsMember({"scenario", "reactive", "replay"}))
      ->capture_default_str();
}

std::optional<Background> background_override(const std::string& background) {
  if (background == "reactive") return Background::reactive;
  if (background == "replay") return Background::replay;
  return std::nullopt;
}

void check_policy_options(const std::string& policy_spec, int decide_every) {
  if (policy_spec.rfind("gpt:", 0) != 0) return;
  const std::string model = policy_spec.substr(4);
  std::error_code ec;
  if (model.empty())
    throw Error("--policy: `gpt:` needs a model file, e.g. gpt:agent/models/bevgpt-small.pt");
  if (!std::filesystem::exists(model, ec))
    throw Error("--policy: " + model + ": no such model file");
  if (std::filesystem::is_directory(model, ec))
    throw Error("--policy: " + model + ": is a folder, not a model checkpoint");
  if (decide_every != 1)
    throw Error(
        "--decide-every: a gpt policy decides every tick (its model reads one token pair per "
        "tick), so "
        "only 1 is accepted with it, not " +
        std::to_string(decide_every));
}

void check_output_names(const std::string& out, const Suite& suite) {
  for (const SuiteItem& item : suite.items)
    path_inside(out, trajectory_file(item.scenario.name, item.seed));
}

// Ends the process once a command is done and its outputs are written and closed. The static
// destructors are skipped: libtorch's alone (unregistering thousands of operators) cost about
// 90 ms of CPU, a tenth of a short GPT run. Sanitizer builds exit normally, so that
// LeakSanitizer still runs.
[[noreturn]] void leave(int code) {
  release_output_locks();
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
#ifdef BEVSIM_SANITIZED
  std::exit(code);
#else
  std::_Exit(code);
#endif
}

int run_main(int argc, char** argv) {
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
  if (const std::string unknown = unknown_command(app, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "bevsim: error: %s\nRun `bevsim --help` for the list.\n", unknown.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    try {
      const int code = action();
      // Output that could not be written (a full disk, a closed pipe: `plan > /dev/full`) is a
      // failure, not a success with nothing written.
      if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::fprintf(stderr, "bevsim: error: cannot write to standard output: %s\n", std::strerror(errno));
        return 2;
      }
      return code;
    } catch (const std::bad_alloc&) {
      std::fprintf(
          stderr,
          "bevsim: error: out of memory (does an option ask for too many samples or steps?)\n");
      return 2;
    } catch (const std::exception& e) {
      // bevsim::Error and the rest: the message names what went wrong.
      std::fprintf(stderr, "bevsim: error: %s\n", e.what());
      return 2;
    }
  }
  return 2;
}

}  // namespace bevsim::tools

int main(int argc, char** argv) { bevsim::tools::leave(bevsim::tools::run_main(argc, argv)); }
