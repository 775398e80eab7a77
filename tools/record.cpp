#include "tools/record.hpp"

#include <filesystem>
#include <map>
#include <vector>

#include "sim/loop/runner.hpp"
#include "sim/world/io.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {

RecordStats record_item(LogWriter& writer, const SuiteItem& item, const RecordOptions& options) {
  RunOptions run_options;
  run_options.record_routes = true;
  const ReferenceRun run = run_reference(item.scenario, item.seed, run_options);
  RecordStats stats;
  RunInfo info;
  info.scenario = item.scenario.name;
  info.seed = item.seed;
  info.network_path = item.scenario.network;
  info.network_hash = file_hash(item.scenario.network);
  info.dt = item.scenario.step_length_s;
  // Where each vehicle is first and last seen. SUMO vehicles never come back once they leave, so
  // [first, last] is one contiguous stay.
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> stay;
  writer.begin_run(info);
  try {
    for (std::size_t i = 0; i < run.frames.size(); ++i) {
      const Frame& frame = run.frames[i];
      if (i > 0) stats.ego_distance_m += (frame.ego.pose.position() - run.frames[i - 1].ego.pose.position()).norm();
      const std::int64_t index = writer.add_frame(frame);
      auto seen = [&](const Actor& a) {
        if (a.kind != ActorKind::vehicle) return;
        auto it = stay.find(a.id);
        if (it == stay.end()) {
          stay.emplace(a.id, std::make_pair(index, index));
        } else {
          it->second.second = index;
        }
      };
      seen(frame.ego);
      for (const Actor& a : frame.actors) seen(a);
      ++stats.frames;
    }
    const std::int64_t min_frames = static_cast<std::int64_t>(options.min_scene_s / info.dt + 0.5) + 1;
    for (const auto& [id, range] : stay) {
      if (!options.all_egos && id != item.scenario.ego.id) continue;
      if (range.second - range.first + 1 < min_frames) continue;
      const auto route = run.routes.find(id);
      writer.add_scene({id, range.first, range.second, route != run.routes.end() ? route->second : std::vector<std::string>{}});
      ++stats.scenes;
      stats.scene_hours += static_cast<double>(range.second - range.first) * info.dt / 3600.0;
    }
    writer.commit_run();
  } catch (...) {
    writer.abort_run();
    throw;
  }
  return stats;
}

std::map<std::pair<std::string, std::int64_t>, std::string> recorded_runs(const std::string& path) {
  std::map<std::pair<std::string, std::int64_t>, std::string> runs;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return runs;
  for (const SceneMeta& scene : LogReader::open(path).scenes())
    runs.emplace(std::make_pair(scene.scenario, scene.seed), scene.network_hash);
  return runs;
}

}  // namespace bevsim::tools
