#include "sim/world/results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <limits>
#include <set>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

double round_metric(double v) {
  if (!std::isfinite(v)) return v;
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no negative zero
}

std::string dump_json(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}
std::string json_text(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json to_json(const ScenarioResult& r, bool with_paths) {
  nlohmann::json j;
  j["name"] = r.name;
  j["seed"] = r.seed;
  j["policy"] = r.policy;
  j["status"] = r.status;
  j["error"] = r.error;
  j["ticks"] = r.ticks;
  j["ego_distance_m"] = round_metric(r.ego_distance_m);
  j["frames_hash"] = r.frames_hash;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [k, v] : r.metrics) metrics[k] = round_metric(v);
  j["metrics"] = metrics;
  nlohmann::json counters = nlohmann::json::object();
  for (const auto& [k, v] : r.counters) counters[k] = round_metric(v);
  j["counters"] = counters;
  nlohmann::json events = nlohmann::json::array();
  for (const RunEvent& e : r.events)
    events.push_back({{"type", e.type}, {"t", round_metric(e.t)}, {"actor", e.actor}, {"detail", e.detail},
                      {"x", round_metric(e.x)}, {"y", round_metric(e.y)}});
  j["events"] = events;
  if (!r.checks.empty()) {
    nlohmann::json checks = nlohmann::json::array();
    for (const CheckResult& c : r.checks) {
      nlohmann::json o = {{"metric", c.metric}, {"passed", c.passed}};
      o["value"] = c.value ? nlohmann::json(round_metric(*c.value)) : nlohmann::json();
      if (c.min) o["min"] = *c.min;
      if (c.max) o["max"] = *c.max;
      checks.push_back(o);
    }
    j["checks"] = checks;
  }
  if (with_paths) {
    j["ego_path"] = r.ego_path;
    j["reference_path"] = r.reference_path;
  }
  return j;
}

namespace {

using nlohmann::json;

std::string type_of(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "true/false";
  if (v.is_number()) return v.dump();
  if (v.is_string()) return "a string (" + json_text(v) + ")";
  if (v.is_array()) return "a list";
  return "an object";
}

[[noreturn]] void bad_field(const std::string& field, const std::string& expected,
                            const json& got) {
  throw Error(field + ": expected " + expected + ", got " + type_of(got));
}

std::string string_field(const json& j, const char* key, const std::string& fallback,
                         bool required = false) {
  if (!j.contains(key)) {
    if (required) throw Error(std::string(key) + ": missing");
    return fallback;
  }
  if (!j.at(key).is_string()) bad_field(key, "a string", j.at(key));
  return j.at(key).get<std::string>();
}

double number_field(const json& j, const char* key, double fallback) {
  if (!j.contains(key) || j.at(key).is_null()) return fallback;
  if (!j.at(key).is_number()) bad_field(key, "a number", j.at(key));
  return j.at(key).get<double>();
}

// A map of name -> number (metrics, counters). Null values are left out (not valid).
std::map<std::string, double> number_map(const json& j, const char* key) {
  std::map<std::string, double> out;
  if (!j.contains(key) || j.at(key).is_null()) return out;
  if (!j.at(key).is_object()) bad_field(key, "an object of name -> number", j.at(key));
  for (const auto& [k, v] : j.at(key).items()) {
    if (v.is_null()) continue;
    if (!v.is_number()) bad_field(std::string(key) + "." + k, "a number", v);
    out[k] = v.get<double>();
  }
  return out;
}

std::vector<std::pair<double, double>> path_field(const json& j, const char* key) {
  std::vector<std::pair<double, double>> out;
  if (!j.contains(key)) return out;
  const json& a = j.at(key);
  if (!a.is_array()) bad_field(key, "a list of [x, y]", a);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& p = a[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      bad_field(std::string(key) + "[" + std::to_string(i) + "]", "[x, y] numbers", p);
    out.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return out;
}

}  // namespace

std::vector<RunEvent> events_from_json(const nlohmann::json& events) {
  if (!events.is_array()) bad_field("events", "a list", events);
  std::vector<RunEvent> out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const json& e = events[i];
    const std::string where = "events[" + std::to_string(i) + "]";
    if (!e.is_object()) bad_field(where, "an object", e);
    try {
      out.push_back({string_field(e, "type", ""), number_field(e, "t", 0.0),
                     string_field(e, "actor", ""), string_field(e, "detail", ""),
                     number_field(e, "x", 0.0), number_field(e, "y", 0.0)});
      if (out.back().t < 0.0) bad_field("t", "a time >= 0 (seconds since the scenario started)", e.at("t"));
    } catch (const Error& err) {
      throw Error(where + "." + err.what());
    }
  }
  return out;
}

ScenarioResult scenario_result_from_json(const nlohmann::json& j) {
  if (!j.is_object()) bad_field("(entry)", "an object", j);
  // What to_json writes, and nothing else: a misspelt `metricz` would leave a baseline entry
  // with nothing to compare.
  static const char* const kFields[] = {"name",    "seed",     "policy", "status", "error",    "ticks",    "ego_distance_m",
                                        "frames_hash", "metrics", "counters", "events", "checks", "ego_path",
                                        "reference_path"};
  for (const auto& item : j.items())
    if (std::none_of(std::begin(kFields), std::end(kFields), [&](const char* f) { return item.key() == f; }))
      throw Error(item.key() + ": unknown field of a scenario's result (its fields: name, seed, policy, status, "
                  "error, ticks, ego_distance_m, frames_hash, metrics, counters, events, checks, ego_path, "
                  "reference_path)");
  ScenarioResult r;
  r.name = string_field(j, "name", "", /*required=*/true);
  if (!j.contains("seed")) throw Error("seed: missing");
  const json& seed = j.at("seed");
  if (!seed.is_number_integer()) bad_field("seed", "an integer", seed);
  if (seed.is_number_unsigned() ? seed.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                                : (seed.get<std::int64_t>() < 0 || seed.get<std::int64_t>() > std::numeric_limits<int>::max()))
    bad_field("seed", "an integer in [0, 2147483647] (a SUMO seed)", seed);
  r.seed = seed.get<int>();
  // Names become parts of file names (trajectories/<name>-s<seed>.json): nothing that leaves a
  // folder. (eval-open's "<scenario>:<ego>" is fine.)
  const bool control = std::any_of(r.name.begin(), r.name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  if (r.name.empty() || r.name[0] == '.' || r.name.find_first_of("/\\") != std::string::npos || control)
    throw Error("name: `" + r.name + "` is empty, starts with `.` or holds `/`, `\\` or a control byte "
                "(scenario names become file names)");
  // The longest name for which trajectories/<name>-s<seed>.json fits a 255-byte file name.
  constexpr std::size_t kLongestName = 255 - std::char_traits<char>::length("-s2147483647.json");
  if (r.name.size() > kLongestName)
    throw Error("name: " + std::to_string(r.name.size()) + " bytes, longer than " + std::to_string(kLongestName) +
                " (trajectories/<name>-s<seed>.json must fit a file name)");
  r.policy = string_field(j, "policy", "");
  r.status = string_field(j, "status", "ok");
  if (r.status != "ok" && r.status != "failed")
    throw Error("status: must be \"ok\" or \"failed\", not \"" + r.status + "\"");
  r.error = string_field(j, "error", "");
  if (j.contains("ticks")) {
    if (!j.at("ticks").is_number_integer() || j.at("ticks").get<long>() < 0)
      bad_field("ticks", "an integer >= 0", j.at("ticks"));
    r.ticks = j.at("ticks").get<long>();
    // A scenario runs at least one tick (duration_s >= step_length_s), so an ok entry with none
    // was not made by a run.
    if (r.ticks == 0 && r.status == "ok")
      throw Error("ticks: 0 on an ok scenario (an ok run has at least one tick; status \"failed\" if it stopped early)");
  }
  r.ego_distance_m = number_field(j, "ego_distance_m", 0.0);
  if (r.ego_distance_m < 0.0) bad_field("ego_distance_m", "a distance >= 0", j.at("ego_distance_m"));
  r.frames_hash = string_field(j, "frames_hash", "");
  r.metrics = number_map(j, "metrics");
  r.counters = number_map(j, "counters");
  for (const auto& [name, value] : r.counters)  // counts, shares and hours
    if (value < 0.0) bad_field("counters." + name, "a number >= 0", j.at("counters").at(name));
  if (j.contains("events")) r.events = events_from_json(j.at("events"));
  // A tick lasts at most 1 s (step_length_s is in (0, 1]) and no actor is faster than
  // kMaxActorSpeedMps: nothing in a run happens later, or goes farther, than its ticks allow.
  if (j.contains("ticks")) {
    constexpr double kLongestTickS = 1.0;  // step_length_s is in (0, 1]
    const double longest_s = static_cast<double>(r.ticks) * kLongestTickS;
    for (std::size_t i = 0; i < r.events.size(); ++i)
      if (r.events[i].t > longest_s)
        throw Error("events[" + std::to_string(i) + "].t: " + json_text(r.events[i].t) + " s is after the run's end (" +
                    std::to_string(r.ticks) + " ticks of at most 1 s)");
    if (r.ego_distance_m > longest_s * kMaxActorSpeedMps)
      throw Error("ego_distance_m: " + json_text(r.ego_distance_m) + " m in " + std::to_string(r.ticks) +
                  " ticks of at most 1 s is faster than " + json_text(kMaxActorSpeedMps) + " m/s");
  }
  if (j.contains("checks")) {
    const json& checks = j.at("checks");
    if (!checks.is_array()) bad_field("checks", "a list", checks);
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const json& c = checks[i];
      const std::string where = "checks[" + std::to_string(i) + "]";
      if (!c.is_object()) bad_field(where, "an object", c);
      try {
        CheckResult out;
        out.metric = string_field(c, "metric", "", /*required=*/true);
        if (!c.contains("passed") || !c.at("passed").is_boolean()) bad_field("passed", "true/false", c.value("passed", json()));
        out.passed = c.at("passed").get<bool>();
        auto optional_number = [&](const char* key) -> std::optional<double> {
          if (!c.contains(key) || c.at(key).is_null()) return std::nullopt;
          return number_field(c, key, 0.0);
        };
        out.value = optional_number("value");
        out.min = optional_number("min");
        out.max = optional_number("max");
        for (const CheckResult& other : r.checks)
          if (other.metric == out.metric) throw Error("metric: " + out.metric + " is checked twice");
        r.checks.push_back(out);
      } catch (const Error& err) {
        throw Error(where + "." + err.what());
      }
    }
  }
  r.ego_path = path_field(j, "ego_path");
  r.reference_path = path_field(j, "reference_path");
  return r;
}

namespace {

// `settings` of a results document: the keys that run_settings() writes (tools/common.hpp),
// each of its type. Throws bevsim::Error "settings.<key>: why".
void check_run_settings(const json& settings) {
  if (!settings.is_object()) bad_field("settings", "an object", settings);
  for (const auto& [key, value] : settings.items()) {
    const std::string field = "settings." + key;
    if (key == "duration_s") {
      // What `--duration` takes: 0 (each scenario's own) or 0.1 to 3600 s.
      const double d = value.is_number() ? value.get<double>() : -1.0;
      if (!value.is_number() || !std::isfinite(d) || !(d == 0.0 || (d >= 0.1 && d <= 3600.0)))
        bad_field(field, "0 (each scenario's own) or a duration in [0.1, 3600] s, as --duration takes", value);
    } else if (key == "decide_every") {
      if (!value.is_number_integer() || value.get<std::int64_t>() < 1) bad_field(field, "an integer >= 1", value);
    } else if (key == "background") {
      if (!value.is_string() ||
          (value != "scenario" && value != "reactive" && value != "replay"))
        bad_field(field, "\"scenario\", \"reactive\" or \"replay\"", value);
    } else {
      throw Error(field + ": unknown setting (known: background, decide_every, duration_s)");
    }
  }
}

}  // namespace

ResultsDocument results_from_json(const nlohmann::json& doc, const std::string& where) {
  if (!doc.is_object())
    throw Error(where + ": not a bevsim results document (expected a JSON object)");
  ResultsDocument out;
  try {
    out.format = string_field(doc, "format", "");
    out.suite = string_field(doc, "suite", "");
    out.policy = string_field(doc, "policy", "");
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  if (!out.format.empty() && out.format != kResultsFormat)
    throw Error(where + ": format: \"" + out.format + "\" is not \"" + kResultsFormat + "\"");
  if (!doc.contains("scenarios") || !doc.at("scenarios").is_array())
    throw Error(where + ": scenarios: missing or not a list; not a bevsim results document");
  if (doc.contains("settings")) {
    try {
      check_run_settings(doc.at("settings"));
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    out.settings = doc.at("settings");
  }
  for (const auto& item : doc.items())
    if (item.key() != "format" && item.key() != "suite" && item.key() != "policy" && item.key() != "settings" &&
        item.key() != "scenarios" && item.key() != "summary")
      throw Error(where + ": " + item.key() +
                  ": unknown field of a results document (its fields: format, suite, policy, settings, scenarios, "
                  "summary)");
  if (doc.contains("summary") && !doc.at("summary").is_object())
    throw Error(where + ": summary: expected an object, got " + type_of(doc.at("summary")));
  const json& scenarios = doc.at("scenarios");
  std::map<std::pair<std::string, int>, std::size_t> index_of;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string entry = where + ": scenarios[" + std::to_string(i) + "]";
    try {
      out.scenarios.push_back(scenario_result_from_json(scenarios[i]));
    } catch (const Error& e) {
      const json& s = scenarios[i];
      const bool named = s.is_object() && s.contains("name") && s.at("name").is_string();
      throw Error(entry + ": " + e.what() +
                  (named ? " (scenario " + s.at("name").get<std::string>() + ")" : ""));
    }
    const ScenarioResult& r = out.scenarios.back();
    if (!out.policy.empty() && !r.policy.empty() && r.policy != out.policy)
      throw Error(entry + ": policy: `" + r.policy + "` differs from the file's `" + out.policy + "`");
    if (r.status == "ok" && !r.error.empty())
      throw Error(entry + ": error: \"" + r.error + "\" on a scenario whose status is ok");
    const auto [it, added] = index_of.emplace(std::make_pair(r.name, r.seed), i);
    if (!added)
      throw Error(entry + ": scenario " + r.name + " seed " + std::to_string(r.seed) +
                  " appears twice (also scenarios[" + std::to_string(it->second) + "])");
  }
  return out;
}

std::string trajectory_file(const std::string& scenario_name, int seed) {
  return "trajectories/" + scenario_name + "-s" + std::to_string(seed) + ".json";
}

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path + ": " + what + " not found");
  if (std::filesystem::is_directory(path, ec))
    throw Error(path + ": " + what + " is a folder, not a JSON file");
  // A FIFO would block the read, a device (/dev/zero) never end it.
  const std::string text = read_regular_file(path, what);
  // A key given twice in one object would be kept once, silently (the last one wins).
  std::vector<std::set<std::string>> keys_of_open_objects;
  const nlohmann::json::parser_callback_t no_duplicate_keys = [&](int, nlohmann::json::parse_event_t event,
                                                                   nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keys_of_open_objects.emplace_back();
    if (event == Event::object_end) keys_of_open_objects.pop_back();
    if (event == Event::key && !keys_of_open_objects.back().insert(parsed.get<std::string>()).second)
      throw Error(path + ": " + what + ": key \"" + parsed.get<std::string>() +
                  "\" is given twice in one object (a JSON reader would keep one of them)");
    return true;
  };
  try {
    return nlohmann::json::parse(text, no_duplicate_keys);
  } catch (const nlohmann::json::exception& e) {
    // parse_error for bad syntax, out_of_range.406 for a number beyond a double ("1e999").
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 2: ..."; the
    // library's tag tells a user nothing.
    std::string why = e.what();
    if (why.rfind("[json.exception.", 0) == 0 && why.find("] ") != std::string::npos)
      why = why.substr(why.find("] ") + 2);
    throw Error(path + ": " + what + " is not valid JSON: " + why);
  }
}

}  // namespace bevsim
