// bevsim record: record SUMO runs of a suite as a SQLite driving log for training.
#include <chrono>
#include <cstdio>

#include "sim/world/error.hpp"
#include "tools/command.hpp"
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
};

// -j N: each worker process records one run into a part file of its own (libsumo holds one
// simulation per process); the parent then appends the parts to the log in suite order, so the
// log's content does not depend on N.
int record_parallel(const RecordArgs& args, const Suite& suite, const RecordOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto part_of = [&](const SuiteItem& item) {
    return args.out + ".part-" + item.scenario.name + "-s" + std::to_string(item.seed);
  };
  auto remove_part = [](const std::string& part) {
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((part + suffix).c_str());
  };
  LogWriter writer = LogWriter::open(args.out);  // fails early on a bad output file
  WorkerOptions workers;
  workers.jobs = args.jobs;
  workers.timeout_s = args.timeout_s;
  const std::vector<ScenarioResult> results = run_items(
      suite.items,
      [&](const SuiteItem& item) {
        remove_part(part_of(item));
        LogWriter part = LogWriter::open(part_of(item));
        const RecordStats s = record_item(part, item, options);
        ScenarioResult r;
        r.name = item.scenario.name;
        r.seed = item.seed;
        r.policy = "expert";
        r.ticks = s.frames;
        r.counters["scenes"] = static_cast<double>(s.scenes);
        r.counters["scene_hours"] = s.scene_hours;
        return r;
      },
      workers);
  RecordStats total;
  int failed = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::string part = part_of(suite.items[i]);
    if (results[i].status == "ok") {
      writer.append_log(part);
      total.frames += results[i].ticks;
      total.scenes += static_cast<long>(results[i].counters.at("scenes"));
      total.scene_hours += results[i].counters.at("scene_hours");
    } else {
      ++failed;
      std::fprintf(stderr, "record: %s seed %d failed: %s\n", results[i].name.c_str(), results[i].seed,
                   results[i].error.c_str());
    }
    remove_part(part);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("record: wrote %ld scenes (%.2f h of driving, %ld frames) to %s in %.1f s (%.0f frames/s, %d workers)%s\n",
              total.scenes, total.scene_hours, total.frames, args.out.c_str(), wall,
              total.frames / std::max(wall, 1e-9), args.jobs, failed ? ", some runs failed" : "");
  return failed > 0 ? 2 : 0;
}

int record_command(const RecordArgs& args) {
  if (args.egos != "all" && args.egos != "ego") throw Error("--egos: must be `all` or `ego`, not `" + args.egos + "`");
  Suite suite = load_suite(args.suite);
  if (args.duration_s > 0.0)
    for (SuiteItem& item : suite.items) item.scenario.duration_s = args.duration_s;
  RecordOptions options;
  options.all_egos = args.egos == "all";
  options.min_scene_s = args.min_scene_s;
  if (args.jobs > 1) return record_parallel(args, suite, options);
  LogWriter writer = LogWriter::open(args.out);
  const auto t0 = std::chrono::steady_clock::now();
  RecordStats total;
  int failed = 0;
  for (std::size_t i = 0; i < suite.items.size(); ++i) {
    const SuiteItem& item = suite.items[i];
    try {
      const RecordStats s = record_item(writer, item, options);
      total.frames += s.frames;
      total.scenes += s.scenes;
      total.scene_hours += s.scene_hours;
    } catch (const std::exception& e) {
      ++failed;
      std::fprintf(stderr, "record: %s seed %d failed: %s\n", item.scenario.name.c_str(), item.seed, e.what());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = wall / static_cast<double>(i + 1) * static_cast<double>(suite.items.size() - i - 1);
    std::fprintf(stderr, "\rrecord: %zu/%zu runs, %ld scenes, %.2f h, %.0f frames/s, ETA %.0f s   ", i + 1,
                 suite.items.size(), total.scenes, total.scene_hours, total.frames / std::max(wall, 1e-9), eta);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "\n");
  std::printf("record: wrote %ld scenes (%.2f h of driving, %ld frames) to %s in %.1f s (%.0f frames/s)%s\n",
              total.scenes, total.scene_hours, total.frames, args.out.c_str(), wall,
              total.frames / std::max(wall, 1e-9), failed ? ", some runs failed" : "");
  return failed > 0 ? 2 : 0;
}

const CommandRegistration registration(
    "record", "Record a suite's SUMO runs (expert ego, reactive background) as a SQLite driving log",
    [](CLI::App& app) {
      auto args = std::make_shared<RecordArgs>();
      app.add_option("suite", args->suite, "suite or scenario YAML")->required()->check(CLI::ExistingFile);
      app.add_option("--out,-o", args->out, "log database (created, or appended to)")->capture_default_str();
      app.add_option("--egos", args->egos,
                     "all: every vehicle that stays long enough is an ego of its own scene; ego: the scenario's ego")
          ->capture_default_str();
      app.add_option("--min-scene-s", args->min_scene_s, "drop scenes shorter than this, s")->capture_default_str();
      app.add_option("--duration", args->duration_s, "override every scenario's duration, s");
      app.add_option("-j,--jobs", args->jobs, "worker processes (each records into a part file, merged in order)")
          ->check(CLI::PositiveNumber)->capture_default_str();
      app.add_option("--timeout", args->timeout_s, "per-run wall-clock limit with -j, s")->capture_default_str();
      return [args] { return record_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
