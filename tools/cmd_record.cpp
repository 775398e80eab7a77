// bevsim record: record SUMO runs of a suite as a SQLite driving log for training.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/record.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

struct RecordArgs {
  std::string suite;
  std::string out = "logs.db";
  std::string egos = "all";
  double min_scene_s = 24.0;
  double duration_s = 0.0;
  int jobs = 1;
  double timeout_s = 1800.0;
  bool resume = false;
};

const char* const kRecordFooter =
    "A log holds each (scenario, seed) run once: record refuses a suite whose runs are partly in\n"
    "--out already (a second copy would duplicate every scene), and --resume records only the\n"
    "missing ones, e.g. after a record was killed. It refuses a run recorded with another\n"
    "duration, --egos or --min-scene-s, or before the scenario's YAML, routes, additional or\n"
    "network file changed. Runs are committed whole, in suite order, as\n"
    "they finish; a killed record keeps the runs it committed. SIGINT or SIGTERM stops at once and\n"
    "leaves no part files. Each run is recorded by a worker process into a part log\n"
    "(<out>.part-<host>-<pid>/), appended to --out and removed; part folders of killed records are\n"
    "removed by the next record into the same --out.";

std::string join_first(const std::vector<std::string>& items, std::size_t most) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < most; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > most) out += ", ... (" + std::to_string(items.size() - most) + " more)";
  return out;
}

// Throws when a run that --out holds was recorded with other settings than `now`, or without
// any (stored: the JSON of the log's meta table `key`; empty when the row is missing).
void check_recorded_settings(const std::string& out, const SuiteItem& item, const std::string& key,
                             const std::string& stored, const nlohmann::json& now) {
  const std::string run = "--out: " + out + " holds " + item.scenario.name + " seed " + std::to_string(item.seed);
  if (stored.empty())
    throw Error(run + " without its record settings (meta row " + key + "): recorded by an older bevsim, or "
                "the log was edited, so a resume cannot tell how it was recorded; record into another --out");
  const nlohmann::json then = nlohmann::json::parse(stored, nullptr, false);
  if (!then.is_object())
    throw Error(run + " with settings that do not parse (" + stored + "); record into another --out");
  if (!then.contains("scenario_files_hash"))
    throw Error(run + ", recorded by an older bevsim that kept no hash of the scenario's files, so a "
                "resume cannot tell whether they changed; record into another --out");
  if (then.at("scenario_files_hash") != now.at("scenario_files_hash"))
    throw Error(run + ", recorded before its scenario file, routes or additional files changed (" +
                item.scenario.file + "); record the changed scenario into another --out");
  for (const char* key : {"duration_s", "egos", "min_scene_s"})
    if (!then.contains(key) || then.at(key) != now.at(key))
      throw Error(run + " recorded with " + key + " " + (then.contains(key) ? then.at(key).dump() : "unset") +
                  ", but this record has " + now.at(key).dump() +
                  " (--duration or the scenario's duration_s, --egos, --min-scene-s); give the same settings, or "
                  "another --out");
}

int record_command(const RecordArgs& args) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  if (args.egos != "all" && args.egos != "ego") throw Error("--egos: must be `all` or `ego`, not `" + args.egos + "`");
  Suite suite = load_suite(args.suite);
  check_duration_override(suite, args.duration_s);
  if (args.duration_s > 0.0)
    for (SuiteItem& item : suite.items) item.scenario.duration_s = args.duration_s;
  RecordOptions options;
  options.all_egos = args.egos == "all";
  options.min_scene_s = args.min_scene_s;

  // Everything that can be refused is refused before any run starts.
  std::vector<NamedPath> files = suite_inputs(suite);
  files.push_back({"--out", args.out, true});
  check_distinct_files(files);
  check_sumo_args_spare(suite, files);
  prepare_output_file(args.out, "--out");
  if (const int n = remove_stale_parts(args.out))
    std::printf("record: removed %d part log(s) left next to %s by a killed record\n", n, args.out.c_str());
  LogWriter writer = LogWriter::open(args.out);  // a file that is not a log fails here
  const auto recorded = recorded_runs(args.out);
  // The settings each run is recorded with, kept in the log's meta table: a resumed record must
  // not add runs of another duration or ego choice to the ones it completes. They are the values
  // in effect (the scenario's own duration unless --duration), and the content of the scenario's
  // own files, so that an edited YAML or routes file is a changed run too (the network is checked
  // against the run table).
  auto settings_of = [&](const SuiteItem& item) {
    const Scenario& s = item.scenario;
    std::string hashes = file_hash(s.file);
    for (const std::string& f : s.routes) hashes += file_hash(f);
    for (const std::string& f : s.additional) hashes += file_hash(f);
    return nlohmann::json{{"duration_s", s.duration_s},
                          {"egos", args.egos},
                          {"min_scene_s", args.min_scene_s},
                          {"scenario_files_hash", fnv1a_hex(hashes)}};
  };
  auto settings_key = [](const SuiteItem& item) {
    return "record:" + item.scenario.name + ":" + std::to_string(item.seed);
  };
  std::optional<LogReader> reader;
  if (!recorded.empty()) reader.emplace(LogReader::open(args.out));
  std::vector<SuiteItem> todo;
  std::vector<std::string> present;
  for (const SuiteItem& item : suite.items) {
    const auto run = recorded.find({item.scenario.name, item.seed});
    if (run != recorded.end()) {
      // A run recorded on another version of the network is not this run: resuming would mix
      // two maps under one scenario name.
      const std::string hash = file_hash(item.scenario.network);
      if (run->second != hash)
        throw Error("--out: " + args.out + " holds " + item.scenario.name + " seed " + std::to_string(item.seed) +
                    " recorded on a network with content hash " + run->second + ", but " + item.scenario.network +
                    " now hashes " + hash + "; record the changed scenario into another --out");
      check_recorded_settings(args.out, item, settings_key(item), reader->meta(settings_key(item)), settings_of(item));
      present.push_back(item.scenario.name + " seed " + std::to_string(item.seed));
    } else {
      todo.push_back(item);
    }
  }
  if (!present.empty() && !args.resume)
    throw Error("--out: " + args.out + " already holds " + std::to_string(present.size()) + " of the suite's " +
                std::to_string(suite.items.size()) + " runs (" + join_first(present, 4) +
                "); give --resume to record only the missing ones, or another --out (a second copy would "
                "duplicate every scene)");
  if (!present.empty() && !todo.empty())
    std::printf("record: --resume: %zu of %zu runs are in %s already; recording the other %zu\n", present.size(),
                suite.items.size(), args.out.c_str(), todo.size());
  if (todo.empty()) {
    std::printf("record: nothing to do, %s holds every run of the suite\n", args.out.c_str());
    return 0;
  }

  // Each worker process records one run into a part log of its own (libsumo holds one simulation
  // per process); the parent appends the parts in suite order as soon as every earlier run is in,
  // so the log's content does not depend on -j, and a killed record loses only unfinished runs.
  const PartFolder part_logs(args.out, "--out");  // removed however the record ends
  const std::string& parts = part_logs.path();
  auto part_of = [&](const SuiteItem& item) {
    return parts + "/" + item.scenario.name + "-s" + std::to_string(item.seed) + ".db";
  };
  auto remove_part = [](const std::string& part) {
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((part + suffix).c_str());
  };
  std::vector<ScenarioResult> finished(todo.size());
  std::vector<bool> ready(todo.size(), false);
  std::size_t appended = 0;
  RecordStats total;
  int failed = 0;
  auto append_ready = [&] {
    for (; appended < todo.size() && ready[appended]; ++appended) {
      const ScenarioResult& r = finished[appended];
      const std::string part = part_of(todo[appended]);
      if (r.status == "ok") {
        // The settings row goes first: a record killed between the two then leaves a row without
        // its run (recorded again on --resume), never a run without its row (refused).
        writer.set_meta(settings_key(todo[appended]), settings_of(todo[appended]).dump());
        writer.append_log(part);
        total.frames += r.ticks;
        total.scenes += static_cast<long>(r.counters.at("scenes"));
        total.scene_hours += r.counters.at("scene_hours");
      } else {
        ++failed;
        std::fprintf(stderr, "record: %s seed %d failed: %s\n", r.name.c_str(), r.seed, r.error.c_str());
      }
      remove_part(part);
    }
  };

  WorkerOptions workers;
  workers.jobs = args.jobs;
  workers.timeout_s = args.timeout_s;
  workers.on_result = [&](std::size_t index, const ScenarioResult& r) {
    finished[index] = r;
    ready[index] = true;
    append_ready();
  };
  workers.on_interrupt = [&] {
    std::error_code ec;
    fs::remove_all(parts, ec);
    { LogWriter closing(std::move(writer)); }  // checkpoints the WAL: no -wal/-shm files left
    std::fprintf(stderr, "record: %s holds the %zu run(s) committed before the stop; `--resume` records the rest\n",
                 args.out.c_str(), present.size() + appended - static_cast<std::size_t>(failed));
  };
  run_items(
      todo,
      [&](const SuiteItem& item) {
        remove_part(part_of(item));
        LogWriter part = LogWriter::open(part_of(item));
        const RecordStats s = record_item(part, item, options);
        ScenarioResult r;
        r.name = item.scenario.name;
        r.seed = item.seed;
        r.policy = "expert";
        r.ticks = s.frames;
        r.ego_distance_m = s.ego_distance_m;
        r.counters["scenes"] = static_cast<double>(s.scenes);
        r.counters["scene_hours"] = s.scene_hours;
        return r;
      },
      workers);
  append_ready();
  std::error_code ec;
  fs::remove_all(parts, ec);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("record: wrote %ld scenes (%.2f h of driving, %ld frames) to %s in %.1f s (%.0f frames/s, %d workers)%s\n",
              total.scenes, total.scene_hours, total.frames, args.out.c_str(), wall,
              total.frames / std::max(wall, 1e-9), args.jobs, failed ? ", some runs failed" : "");
  return failed > 0 ? 2 : 0;
}

const CommandRegistration registration(
    "record", "Record a suite's SUMO runs (expert ego, reactive background) as a SQLite driving log",
    [](CLI::App& app) {
      auto args = std::make_shared<RecordArgs>();
      app.footer(kRecordFooter);
      app.add_option("suite", args->suite, "suite or scenario YAML")->required()->check(existing_file());
      app.add_option("--out,-o", args->out, "log database (created, or appended to)")->capture_default_str();
      app.add_option("--egos", args->egos,
                     "all: every vehicle that stays long enough is an ego of its own scene; ego: the scenario's ego")
          ->capture_default_str();
      app.add_option("--min-scene-s", args->min_scene_s, "drop scenes shorter than this, s")
          ->check(number_range(0.0, kMaxScenarioDurationS, " s"))
          ->capture_default_str();
      add_duration_option(app, args->duration_s, "override every scenario's duration, s (0 = keep)");
      add_jobs_option(app, args->jobs, "worker processes (each records into a part log, appended in suite order)");
      add_timeout_option(app, args->timeout_s);
      app.add_flag("--resume", args->resume,
                   "record only the (scenario, seed) runs that --out does not hold yet (without it, record refuses "
                   "a suite whose runs are partly in --out)");
      return [args] { return record_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
