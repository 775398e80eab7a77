// Results of a run, and their JSON form (results.json). The JSON is deterministic: the same
// inputs give the same bytes (sorted keys, scenarios ordered by name then seed, metric values
// rounded to 1e-9, no wall-clock times; those go to run.json).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bevsim {

// One collision, near miss or failure event of a run, as reported in results.json `events`.
struct RunEvent {
  std::string type;      // "collision", "policy_failure", "planner_fallback", "red_light"
  double t = 0.0;        // s, scenario clock
  std::string actor;     // the other actor's id, where there is one
  std::string detail;    // collision type (front/rear/side) or the failure's reason
  double x = 0.0, y = 0.0;  // m, world frame: where it happened
};

struct ScenarioResult {
  std::string name;
  int seed = 0;
  std::string policy;
  std::string status = "ok";  // "ok" or "failed"
  std::string error;          // why it failed
  long ticks = 0;             // ticks of the closed-loop pass
  double ego_distance_m = 0.0;  // path length the ego drove, m
  std::string frames_hash;    // FNV-1a over every frame of the run (determinism checks)
  std::map<std::string, double> metrics;  // only valid metrics; keys as in sim/score/metrics.hpp
  std::map<std::string, double> counters; // policy_failures, planner_fallbacks, ...
  std::vector<RunEvent> events;
  // Executed and reference ego paths (x, y per tick), for reports; not written to results.json
  // unless asked, since they are large.
  std::vector<std::pair<double, double>> ego_path, reference_path;
};

nlohmann::json to_json(const ScenarioResult& r, bool with_paths = false);
ScenarioResult scenario_result_from_json(const nlohmann::json& j);

// Rounds to 1e-9 so that printed values do not carry floating-point noise from the last bits.
double round_metric(double v);

// Deterministic byte form of a JSON document (2-space indent, trailing newline).
std::string dump_json(const nlohmann::json& j);

}  // namespace bevsim
