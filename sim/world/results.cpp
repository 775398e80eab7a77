#include "sim/world/results.hpp"

#include <cmath>

#include "sim/world/error.hpp"

namespace bevsim {

double round_metric(double v) {
  if (!std::isfinite(v)) return v;
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;  // no negative zero
}

std::string dump_json(const nlohmann::json& j) { return j.dump(2) + "\n"; }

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
  if (with_paths) {
    j["ego_path"] = r.ego_path;
    j["reference_path"] = r.reference_path;
  }
  return j;
}

ScenarioResult scenario_result_from_json(const nlohmann::json& j) {
  ScenarioResult r;
  try {
    r.name = j.at("name").get<std::string>();
    r.seed = j.at("seed").get<int>();
    r.policy = j.value("policy", "");
    r.status = j.value("status", "ok");
    r.error = j.value("error", "");
    r.ticks = j.value("ticks", 0L);
    r.ego_distance_m = j.value("ego_distance_m", 0.0);
    r.frames_hash = j.value("frames_hash", "");
    if (j.contains("metrics"))
      for (const auto& [k, v] : j.at("metrics").items())
        if (v.is_number()) r.metrics[k] = v.get<double>();
    if (j.contains("counters"))
      for (const auto& [k, v] : j.at("counters").items())
        if (v.is_number()) r.counters[k] = v.get<double>();
    if (j.contains("events"))
      for (const auto& e : j.at("events"))
        r.events.push_back({e.value("type", ""), e.value("t", 0.0), e.value("actor", ""), e.value("detail", ""),
                            e.value("x", 0.0), e.value("y", 0.0)});
    if (j.contains("ego_path")) r.ego_path = j.at("ego_path").get<std::vector<std::pair<double, double>>>();
    if (j.contains("reference_path"))
      r.reference_path = j.at("reference_path").get<std::vector<std::pair<double, double>>>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("scenario entry: ") + e.what());
  }
  return r;
}

}  // namespace bevsim
