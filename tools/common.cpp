#include "tools/common.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>

#include "agent/baselines.hpp"
#include "agent/idm_policy.hpp"
#ifdef BEVSIM_HAVE_GPT
#include "agent/gpt_policy.hpp"
#endif
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/score/metrics.hpp"

namespace bevsim::tools {

const char* policy_help() {
  return "expert (log replay), track (the reference's next 4 s through the planner), cv (constant "
         "velocity), idm, or gpt:<model.pt>";
}

std::unique_ptr<Policy> make_policy(const std::string& spec, const std::string& device) {
  if (spec == "expert") return std::make_unique<agent::ExpertReplayPolicy>();
  if (spec == "track") return std::make_unique<agent::TrackPolicy>();
  if (spec == "cv") return std::make_unique<agent::ConstantVelocityPolicy>();
  if (spec == "idm") return std::make_unique<agent::IdmPolicy>();
  if (spec.rfind("gpt:", 0) == 0) {
#ifdef BEVSIM_HAVE_GPT
    agent::GptRuntime runtime;
    runtime.device = device;
    runtime.threads = 1;  // one torch thread per worker process
    return std::make_unique<agent::GptPolicy>(spec.substr(4), runtime);
#else
    (void)device;
    throw Error("--policy: this bevsim was built without libtorch (BEVSIM_WITH_TORCH=OFF)");
#endif
  }
  throw Error("--policy: unknown policy `" + spec + "`; expected " + policy_help());
}

namespace {
std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    std::array<char, 256> buf{};
    while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}
}  // namespace

nlohmann::json provenance() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const std::string commit =
      command_output("git -C '" BEVSIM_SOURCE_DIR "' rev-parse --short=12 HEAD 2>/dev/null");
  const std::string sumo = command_output("sumo --version 2>/dev/null | head -n 1");
  return {{"bevsim_version", BEVSIM_VERSION}, {"git_commit", commit.empty() ? "unknown" : commit},
          {"host", host}, {"started_at", stamp}, {"sumo_version", sumo}};
}

nlohmann::json run_settings(const RunOptions& options) {
  return {{"duration_s", options.duration_s},
          {"decide_every", options.decide_every},
          {"background", options.background ? to_string(*options.background) : "scenario"}};
}

void check_same_settings(const nlohmann::json& settings, const std::string& file,
                         const nlohmann::json& expected, const std::string& expected_file) {
  if (settings.is_null() || expected.is_null()) return;
  for (const auto& [key, value] : expected.items()) {
    const nlohmann::json got = settings.contains(key) ? settings.at(key) : nlohmann::json();
    if (got != value)
      throw Error(file + ": settings." + key + ": " + got.dump() + " differs from " + value.dump() + " of " +
                  expected_file + " (runs with other settings do not compare)");
  }
  for (const auto& [key, value] : settings.items())
    if (!expected.contains(key))
      throw Error(file + ": settings." + key + ": " + value.dump() + " is not set in " + expected_file);
}

nlohmann::json results_document(const std::string& suite, const std::string& policy,
                                const std::vector<ScenarioResult>& results, const nlohmann::json& settings) {
  nlohmann::json doc;
  doc["format"] = "bevsim-results-1";
  doc["suite"] = suite;
  doc["policy"] = policy;
  if (!settings.is_null()) doc["settings"] = settings;
  nlohmann::json scenarios = nlohmann::json::array();
  int failed = 0;
  for (const ScenarioResult& r : results) {
    scenarios.push_back(to_json(r));
    if (r.status != "ok") ++failed;
  }
  doc["scenarios"] = scenarios;
  // Suite means over the scenarios where each metric is valid (CR/OR become shares).
  std::vector<MetricMap> per_scenario;
  for (const ScenarioResult& r : results) {
    if (r.status != "ok") continue;
    MetricMap m;
    for (const auto& [k, v] : r.metrics) m[k] = MetricValue::of(v);
    per_scenario.push_back(std::move(m));
  }
  nlohmann::json metrics = nlohmann::json::object(), counts = nlohmann::json::object();
  for (const auto& [key, summary] : summarize(per_scenario)) {
    if (!summary.valid) continue;
    metrics[key] = round_metric(summary.value);
    counts[key] = summary.count;
  }
  doc["summary"] = {{"scenarios", results.size()}, {"failed", failed}, {"metrics", metrics}, {"counts", counts}};
  return doc;
}

int write_run_outputs(const std::string& dir, const Suite& suite, const Policy& policy,
                      const std::vector<ScenarioResult>& results, const RunOptions& options,
                      const std::string& command, const std::string& policy_spec,
                      std::chrono::steady_clock::time_point wall_start) {
  int failed = 0;
  // Every file of --out is written before any replaces an earlier run's, so that a failure
  // (a full disk) leaves that run whole.
  AtomicFileSet files;
  std::map<std::string, std::string> file_of;
  for (const SuiteItem& item : suite.items) file_of[item.scenario.name] = item.scenario.file;
  for (const ScenarioResult& r : results) {
    if (r.status != "ok") ++failed;
    if (r.ego_path.empty()) continue;
    nlohmann::json trace = {{"name", r.name}, {"seed", r.seed}, {"policy", r.policy},
                            {"scenario_file", file_of[r.name]},
                            {"ego_path", r.ego_path}, {"reference_path", r.reference_path},
                            {"events", to_json(r)["events"]}};
    files.add(path_inside(dir, trajectory_file(r.name, r.seed)), json_text(trace) + "\n");
  }
  const std::string results_path = dir + "/results.json";
  files.add(results_path,
                    dump_json(results_document(suite.name, policy.name(), results, run_settings(options))));
  nlohmann::json run = provenance();
  run["command"] = command;
  run["input"] = suite.file;
  run["policy"] = policy_spec;
  // The model's content hash: which weights made these results (a path says nothing once the
  // file is retrained in place).
  if (const std::string hash = policy.model_hash(); !hash.empty()) run["model_hash"] = hash;
  run["seeds"] = nlohmann::json::array();
  for (const SuiteItem& item : suite.items) run["seeds"].push_back(item.seed);
  run["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  files.add(dir + "/run.json", dump_json(run));
  files.commit();
  std::printf("wrote %s (%zu scenarios, %d failed)\n", results_path.c_str(), results.size(), failed);
  return failed;
}

std::vector<NamedPath> run_output_files(const std::string& dir) {
  return {{"--out's results.json", dir + "/results.json", true}, {"--out's run.json", dir + "/run.json", true}};
}

std::vector<NamedPath> trajectory_outputs(const std::string& dir, const Suite& suite) {
  std::vector<NamedPath> files;
  for (const SuiteItem& item : suite.items)
    files.push_back({"--out's trajectory of " + item.scenario.name + " seed " + std::to_string(item.seed),
                     path_inside(dir, trajectory_file(item.scenario.name, item.seed)), true});
  return files;
}

std::vector<NamedPath> suite_inputs(const Suite& suite) {
  std::vector<NamedPath> files = {{"the suite", suite.file}};
  for (const SuiteItem& item : suite.items) {
    const Scenario& s = item.scenario;
    const std::string of = " of scenario " + s.name;
    files.push_back({"the scenario file" + of, s.file});
    files.push_back({"the network" + of, s.network});
    for (const std::string& r : s.routes) files.push_back({"a routes file" + of, r});
    for (const std::string& a : s.additional) files.push_back({"an additional file" + of, a});
  }
  return files;
}

void check_sumo_args_spare(const Suite& suite, const std::vector<NamedPath>& files) {
  std::set<std::string> checked;
  for (const SuiteItem& item : suite.items) {
    if (!checked.insert(item.scenario.file).second) continue;
    try {
      check_sumo_values_spare(item.scenario, files);
    } catch (const Error& e) {
      throw Error(item.scenario.file + ": sumo_args: " + e.what());
    }
  }
}

void check_duration_override(const Scenario& scenario, double duration_s) {
  if (duration_s <= 0.0 || duration_s >= scenario.step_length_s) return;
  char text[96];
  std::snprintf(text, sizeof text, "%g s is shorter than one tick (step_length_s %g s) of ", duration_s,
                scenario.step_length_s);
  throw Error("--duration: " + std::string(text) + scenario.file);
}

void check_duration_override(const Suite& suite, double duration_s) {
  for (const SuiteItem& item : suite.items) check_duration_override(item.scenario, duration_s);
}

void override_seed(Suite& suite, int seed) {
  if (seed < 0) return;
  for (SuiteItem& item : suite.items) item.seed = seed;
  suite.items.erase(std::unique(suite.items.begin(), suite.items.end(),
                                [](const SuiteItem& a, const SuiteItem& b) {
                                  return a.scenario.name == b.scenario.name && a.seed == b.seed;
                                }),
                    suite.items.end());
}

void check_suite_checks(const Suite& suite) {
  for (const SuiteItem& item : suite.items) validate_checks(item.scenario);
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    if (comma > start) out.push_back(s.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

std::string markup_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        // XML 1.0 has no way to write other control bytes, even as a reference: shown as \xNN.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += hex;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::vector<ScenarioResult> run_suite(const std::vector<SuiteItem>& items, Policy& policy,
                                      const std::string& policy_spec, const std::string& device,
                                      const RunOptions& options, const WorkerOptions& workers) {
  return run_items(
      items,
      [&](const SuiteItem& item) {
        if (!workers.in_process) return run_scenario(item.scenario, item.seed, policy, options);
        std::unique_ptr<Policy> fresh = make_policy(policy_spec, device);
        return run_scenario(item.scenario, item.seed, *fresh, options);
      },
      workers);
}

}  // namespace bevsim::tools
