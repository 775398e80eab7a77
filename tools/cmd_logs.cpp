// `bevsim logs info <db>`: what a driving log holds (scenes, hours of driving, frames per
// scenario family).
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/log/log.hpp"
#include "tools/command.hpp"

namespace bevsim::tools {
namespace {

int logs_info(const std::string& path, bool as_json) {
  const LogReader reader = LogReader::open(path);
  const LogSummary s = summarize_log(reader);
  if (as_json) {
    nlohmann::ordered_json j;
    j["path"] = path;
    j["format_version"] = kLogFormatVersion;
    j["bevsim_version"] = reader.bevsim_version();
    j["created_at"] = reader.created_at();
    j["scenes"] = s.scene_count;
    j["runs"] = s.run_count;
    j["driving_hours"] = s.driving_hours;
    j["scene_frames"] = s.scene_frames;
    j["families"] = nlohmann::ordered_json::object();
    for (const auto& [name, f] : s.families)
      j["families"][name] = {{"scenes", f.scenes}, {"frames", f.frames}, {"hours", f.hours}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("%s: bevsim log, format %d, written by bevsim %s, created %s\n", path.c_str(),
              kLogFormatVersion, reader.bevsim_version().c_str(), reader.created_at().c_str());
  std::printf("scenes:        %lld (from %lld runs)\n", static_cast<long long>(s.scene_count),
              static_cast<long long>(s.run_count));
  std::printf("driving:       %.3f h\n", s.driving_hours);
  std::printf("scene frames:  %lld\n", static_cast<long long>(s.scene_frames));
  if (s.families.empty()) return 0;
  std::printf("\n%-32s %10s %12s %10s\n", "family", "scenes", "frames", "hours");
  for (const auto& [name, f] : s.families)
    std::printf("%-32s %10lld %12lld %10.3f\n", name.c_str(), static_cast<long long>(f.scenes),
                static_cast<long long>(f.frames), f.hours);
  return 0;
}

const CommandRegistration reg(
    "logs", "Inspect SQLite driving logs", [](CLI::App& app) -> std::function<int()> {
      app.require_subcommand(1);
      CLI::App* info = app.add_subcommand(
          "info", "Scene count, hours of driving and frames per scenario family of a log");
      auto path = std::make_shared<std::string>();
      auto as_json = std::make_shared<bool>(false);
      info->add_option("db", *path, "the log (a SQLite file written by bevsim)")->required();
      info->add_flag("--json", *as_json, "print JSON instead of a table");
      return [info, path, as_json]() -> int {
        if (info->parsed()) return logs_info(*path, *as_json);
        return 2;
      };
    });

}  // namespace
}  // namespace bevsim::tools
