// `bevsim plan --in waypoints.json [--out traj.json] [--sample-dt S]`: runs the min-jerk
// planner on one request and writes the sampled trajectory.
//
// Input:  {"initial": {"x", "y", "vx", "vy", optional "ax", "ay", "theta"},
//          "waypoints": [[x, y], ...], "dt": 0.1, optional "final": {"vx", "vy"},
//          optional "limits": {any of "v_max", "accel", "decel", "emergency_decel",
//                              "lat_accel", "steer_max", "wheelbase", "creep_speed"},
//          optional "fallback": {"waypoint_tolerance": m, how far an `ok` may pass from the
//                                waypoints (planner::FallbackOptions)}}
//   waypoint i is the position at t = (i + 1) dt; the initial position is at t = 0. A limit
//   that is not given keeps planner::Limits' default (SUMO's default passenger vType); an
//   unknown one is an error.
// Output: {"status": "ok"|"soft"|"stretched"|"infeasible", "cost", "duration", "soft_weight",
//          "time_scale", "max_deviation" (m, null when infeasible), "hard_violations" (why the
//          hard-waypoint solution was not ok, "" when it was),
//          "samples": [{"t", "x", "y", "theta", "v", "a", "phi", "jerk"}, ...]}
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "planner/planner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/results.hpp"
#include "tools/command.hpp"

namespace bevsim::tools {
namespace {

using nlohmann::json;

// Reads the request, naming the file and the JSON field of any problem.
class RequestReader {
 public:
  explicit RequestReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw Error(path_ + ": field '" + field + "': " + why);
  }

  const json& object(const json& parent, const std::string& key, const std::string& field) const {
    if (!parent.contains(key)) fail(field, "missing");
    const json& value = parent.at(key);
    if (!value.is_object()) fail(field, "must be an object");
    return value;
  }

  // Refuses a key of `object` (at `field`) that is not one of `known`.
  void only_keys(const json& object, const std::string& field, std::initializer_list<const char*> known) const {
    for (const auto& item : object.items()) {
      std::string names;
      bool found = false;
      for (const char* k : known) {
        found = found || item.key() == k;
        names += (names.empty() ? "" : ", ") + std::string(k);
      }
      if (!found) fail(field + "." + item.key(), "unknown; known: " + names);
    }
  }

  double number(const json& parent, const std::string& key, const std::string& field) const {
    if (!parent.is_object() || !parent.contains(key)) fail(field, "missing");
    return finite(parent.at(key), field);
  }

  double finite(const json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "must be a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(field, "not a finite number");
    return x;
  }

  planner::PlanRequest read() const {
    const json doc = read_json_file(path_, "plan request");
    if (!doc.is_object()) throw Error(path_ + ": the top level must be a JSON object");
    for (const auto& item : doc.items())
      if (item.key() != "initial" && item.key() != "waypoints" && item.key() != "dt" && item.key() != "final" &&
          item.key() != "limits" && item.key() != "fallback")
        fail(item.key(), "unknown; known: initial, waypoints, dt, final, limits, fallback");

    planner::PlanRequest request;
    const json& initial = object(doc, "initial", "initial");
    only_keys(initial, "initial", {"x", "y", "vx", "vy", "ax", "ay", "theta"});
    request.p0 = {number(initial, "x", "initial.x"), number(initial, "y", "initial.y")};
    request.v0 = {number(initial, "vx", "initial.vx"), number(initial, "vy", "initial.vy")};
    if (initial.contains("ax") || initial.contains("ay")) {
      request.a0 =
          Eigen::Vector2d(number(initial, "ax", "initial.ax"), number(initial, "ay", "initial.ay"));
    }
    if (initial.contains("theta")) {
      request.theta0 = number(initial, "theta", "initial.theta");
      if (std::fabs(*request.theta0) > 1e6) fail("initial.theta", "beyond +-1e6 rad; give the heading in radians");
    }

    if (!doc.contains("waypoints")) fail("waypoints", "missing");
    const json& waypoints = doc.at("waypoints");
    if (!waypoints.is_array() || waypoints.empty()) fail("waypoints", "must be a non-empty array");
    for (size_t i = 0; i < waypoints.size(); ++i) {
      const std::string field = "waypoints[" + std::to_string(i) + "]";
      const json& w = waypoints[i];
      if (!w.is_array() || w.size() != 2) fail(field, "must be an [x, y] array");
      request.waypoints.emplace_back(finite(w[0], field + "[0]"), finite(w[1], field + "[1]"));
    }

    request.dt_s = number(doc, "dt", "dt");
    if (!(request.dt_s > 0.0)) fail("dt", "must be > 0");

    if (doc.contains("final")) {
      const json& final_state = object(doc, "final", "final");
      only_keys(final_state, "final", {"vx", "vy"});
      request.v_final = Eigen::Vector2d(number(final_state, "vx", "final.vx"),
                                        number(final_state, "vy", "final.vy"));
    }

    if (doc.contains("limits")) {
      // The fields of planner::Limits, each optional (the units are in planner/limits.hpp).
      static const std::pair<const char*, double planner::Limits::*> kFields[] = {
          {"v_max", &planner::Limits::v_max},
          {"accel", &planner::Limits::accel},
          {"decel", &planner::Limits::decel},
          {"emergency_decel", &planner::Limits::emergency_decel},
          {"lat_accel", &planner::Limits::lat_accel},
          {"steer_max", &planner::Limits::steer_max},
          {"wheelbase", &planner::Limits::wheelbase},
          {"creep_speed", &planner::Limits::creep_speed},
      };
      const json& limits = object(doc, "limits", "limits");
      // A default that a given limit rules out follows it, as Limits::from_vtype does: a slow
      // v_max caps the creep speed, and a hard decel raises the emergency one.
      if (!limits.contains("creep_speed") && limits.contains("v_max") && limits["v_max"].is_number())
        request.limits.creep_speed = std::min(request.limits.creep_speed, limits["v_max"].get<double>());
      if (!limits.contains("emergency_decel") && limits.contains("decel") && limits["decel"].is_number())
        request.limits.emergency_decel =
            std::max(request.limits.emergency_decel, limits["decel"].get<double>());
      for (const auto& item : limits.items()) {
        const std::string& key = item.key();
        const std::string field = "limits." + key;
        if (key == "a_max") {
          fail(field, "no longer a limit: give accel, emergency_decel and lat_accel (m/s^2)");
        }
        const auto* known = std::find_if(std::begin(kFields), std::end(kFields),
                                         [&](const auto& f) { return key == f.first; });
        if (known == std::end(kFields)) {
          std::string names;
          for (const auto& f : kFields) names += (names.empty() ? "" : ", ") + std::string(f.first);
          fail(field, "unknown; known: " + names);
        }
        request.limits.*(known->second) = finite(item.value(), field);
      }
    }

    if (doc.contains("fallback")) {
      const json& fallback = object(doc, "fallback", "fallback");
      for (const auto& item : fallback.items()) {
        const std::string field = "fallback." + item.key();
        if (item.key() != "waypoint_tolerance") fail(field, "unknown; known: waypoint_tolerance");
        request.fallback.waypoint_tolerance = finite(item.value(), field);
      }
    }

    // Range checks (> 0, steer_max < pi/2, ...) live in one place, the planner's validate().
    if (const std::string why = planner::validate(request); !why.empty()) {
      throw Error(path_ + ": " + why);
    }
    return request;
  }

 private:
  std::string path_;
};

int run_plan(const std::string& in_path, const std::string& out_path, double sample_dt) {
  if (in_path.empty()) throw Error("--in: the file name is empty");
  check_distinct_files({{"--in", in_path}, {"--out", out_path, true}});
  if (!std::isfinite(sample_dt) || !(sample_dt > 0.0)) {
    throw Error("--sample-dt: must be a finite number > 0");
  }
  const planner::PlanRequest request = RequestReader(in_path).read();
  const planner::PlanResult result = planner::plan(request);
  if (!result.valid()) throw Error(in_path + ": " + result.error);

  nlohmann::ordered_json out;
  out["status"] = planner::to_string(result.status);
  out["cost"] = result.cost;
  out["duration"] = result.trajectory.duration();
  out["soft_weight"] = result.soft_weight;
  out["time_scale"] = result.time_scale;
  if (std::isfinite(result.max_deviation)) {
    out["max_deviation"] = result.max_deviation;
  } else {
    out["max_deviation"] = nullptr;
  }
  out["hard_violations"] = result.hard_knots.violations(request.limits);
  constexpr double kMaxSamples = 1e7;
  if (result.trajectory.duration() / sample_dt > kMaxSamples) {
    char why[160];
    std::snprintf(why, sizeof why, "--sample-dt: %g s over the %g s trajectory makes more than 10^7 samples", sample_dt,
                  result.trajectory.duration());
    throw Error(why);
  }
  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  for (const planner::FlatState& s : result.trajectory.sample(sample_dt)) {
    samples.push_back({{"t", s.t},
                       {"x", s.x},
                       {"y", s.y},
                       {"theta", s.theta},
                       {"v", s.v},
                       {"a", s.a},
                       {"phi", s.phi},
                       {"jerk", s.jerk}});
  }
  out["samples"] = std::move(samples);
  const std::string text = out.dump(2) + "\n";
  if (out_path.empty()) {
    std::fputs(text.c_str(), stdout);
  } else {
    write_file_atomic(out_path, text);
  }
  return 0;
}

const CommandRegistration reg(
    "plan", "Plan a min-jerk trajectory through waypoints (JSON in, sampled states out)",
    [](CLI::App& app) -> std::function<int()> {
      auto in_path = std::make_shared<std::string>();
      auto out_path = std::make_shared<std::string>();
      auto sample_dt = std::make_shared<double>(0.1);
      app.add_option("--in", *in_path, "request JSON: initial state, waypoints, dt, [limits]")
          ->required();
      CLI::Option* out = app.add_option("--out", *out_path, "where to write the trajectory JSON (default: stdout)");
      app.add_option("--sample-dt", *sample_dt, "sampling period of the output, s")
          ->capture_default_str();
      return [in_path, out_path, sample_dt, out]() -> int {
        if (out->count() > 0 && out_path->empty())
          throw Error("--out: the file name is empty (leave --out out to write to stdout)");
        return run_plan(*in_path, *out_path, *sample_dt);
      };
    });

}  // namespace
}  // namespace bevsim::tools
