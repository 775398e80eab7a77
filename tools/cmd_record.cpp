// bevsim record: record SUMO runs of a suite as a SQLite driving log for training.
#include <chrono>
#include <cstdio>

#include "sim/error.hpp"
#include "tools/command.hpp"
#include "tools/record.hpp"

namespace bevsim::tools {
namespace {

struct RecordArgs {
  std::string suite;
  std::string out = "logs.db";
  std::string egos = "all";
  double min_scene_s = 24.0;
  double duration_s = 0.0;
};

int record_command(const RecordArgs& args) {
  if (args.egos != "all" && args.egos != "ego") throw Error("--egos: must be `all` or `ego`, not `" + args.egos + "`");
  Suite suite = load_suite(args.suite);
  if (args.duration_s > 0.0)
    for (SuiteItem& item : suite.items) item.scenario.duration_s = args.duration_s;
  RecordOptions options;
  options.all_egos = args.egos == "all";
  options.min_scene_s = args.min_scene_s;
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
      return [args] { return record_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
