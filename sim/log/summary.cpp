#include <cctype>
#include <set>

#include "sim/log/log.hpp"

namespace bevsim {

std::string scenario_family(const std::string& scenario) {
  std::size_t end = scenario.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(scenario[end - 1]))) --end;
  // Needs at least one digit, the separator, and something before it ("-3" stays "-3").
  if (end == scenario.size() || end < 2) return scenario;
  const char sep = scenario[end - 1];
  if (sep != '-' && sep != '_') return scenario;
  return scenario.substr(0, end - 1);
}

LogSummary summarize_log(const LogReader& reader) {
  LogSummary out;
  reader.check_stored_frames();
  std::set<std::int64_t> runs;
  for (const SceneMeta& s : reader.scenes()) {
    const double hours = s.duration_s / 3600.0;
    ++out.scene_count;
    out.driving_hours += hours;
    out.scene_frames += s.frame_count;
    runs.insert(s.run_id);
    LogSummary::Family& f = out.families[scenario_family(s.scenario)];
    ++f.scenes;
    f.frames += s.frame_count;
    f.hours += hours;
  }
  out.run_count = static_cast<std::int64_t>(runs.size());
  return out;
}

}  // namespace bevsim
