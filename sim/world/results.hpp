// Results of a run, and their JSON form (results.json). The JSON is deterministic: the same
// inputs give the same bytes (sorted keys, scenarios ordered by name then seed, metric values
// rounded to 1e-9, no wall-clock times; those go to run.json).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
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

// The outcome of one behaviour check (sim/world/scenario.hpp, ScenarioCheck) on a result.
struct CheckResult {
  std::string metric;
  std::optional<double> value;  // empty when the metric is not valid for the run
  std::optional<double> min, max;
  bool passed = false;          // the value exists and is within the bounds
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
  std::vector<CheckResult> checks;         // the scenario's `checks:`, by metric key
  // Executed and reference ego paths (x, y per tick), for reports; not written to results.json
  // unless asked, since they are large.
  std::vector<std::pair<double, double>> ego_path, reference_path;
};

// The `format` of results.json.
inline constexpr const char* kResultsFormat = "bevsim-results-1";

nlohmann::json to_json(const ScenarioResult& r, bool with_paths = false);
// Reads one entry of results.json `scenarios`, checking every field's type: `name` a string,
// `seed` an integer, each metric and counter a number (null, which is how JSON writes a
// non-finite value, means not valid and is left out; a string or anything else is an error).
// Throws bevsim::Error "<field>: why"; the caller adds the file and the entry.
ScenarioResult scenario_result_from_json(const nlohmann::json& j);

// A results.json `events` list (also in trajectory files), each field's type checked. Throws
// bevsim::Error "events[i].<field>: why".
std::vector<RunEvent> events_from_json(const nlohmann::json& events);

// A results.json document, checked.
struct ResultsDocument {
  std::string format;  // "" when the document has none
  std::string suite, policy;
  // The run's settings that change results without changing the suite (`settings`: duration_s,
  // decide_every, background); null in documents written before they were recorded.
  nlohmann::json settings;
  std::vector<ScenarioResult> scenarios;  // in file order
};
// Reads a results document. Throws bevsim::Error "<where>: <field>: why" naming the entry
// ("scenarios[2] (grid3 seed 1): metrics.L2@full: expected a number, got string"): not an object,
// another format, no `scenarios` list, a bad entry, or the same (name, seed) twice.
ResultsDocument results_from_json(const nlohmann::json& doc, const std::string& where);

// Reads and parses a JSON file. Throws bevsim::Error naming the path and `what` it should be
// ("baseline", "results file"): missing, a folder, unreadable, or not JSON.
nlohmann::json read_json_file(const std::string& path, const std::string& what);

// Where a run's folder keeps the ego paths of one scenario run, relative to the folder:
// trajectories/<name>-s<seed>.json.
std::string trajectory_file(const std::string& scenario_name, int seed);

// Rounds to 1e-9 so that printed values do not carry floating-point noise from the last bits.
double round_metric(double v);

// Deterministic byte form of a JSON document (2-space indent, trailing newline).
std::string dump_json(const nlohmann::json& j);
// Compact JSON text. Neither throws on strings that are not UTF-8 (a path in another encoding,
// SUMO's message about it): their bad bytes become U+FFFD.
std::string json_text(const nlohmann::json& j);

}  // namespace bevsim
