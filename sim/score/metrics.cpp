#include "sim/score/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>

#include "sim/world/error.hpp"

namespace bevsim {

namespace {

// Times are sums of 0.1 s steps, so "the scene covers 4 s" must tolerate rounding.
constexpr double kTimeEps = 1e-6;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string format_horizon(double h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", h);
  return buf;
}

bool is_known_horizon(double h) {
  for (double known : kHorizonsS) {
    if (std::abs(known - h) < 1e-9) return true;
  }
  return false;
}

std::string known_names() {
  std::string out;
  for (const MetricInfo& m : all_metrics()) {
    if (!out.empty()) out += ", ";
    out += m.name;
  }
  return out;
}

const char* to_string(MetricKind kind) {
  switch (kind) {
    case MetricKind::closed_loop:
      return "closed-loop";
    case MetricKind::extra:
      return "closed-loop extra";
    case MetricKind::open_loop:
      return "open-loop";
  }
  return "?";
}

}  // namespace

// ---- registry -------------------------------------------------------------------------------

const std::vector<MetricInfo>& all_metrics() {
  using K = MetricKind;
  using A = MetricAggregate;
  static const std::vector<MetricInfo> table = {
      {"L2", K::closed_loop, A::mean, "m",
       "mean distance between executed and logged ego positions"},
      {"CR", K::closed_loop, A::share, "1", "share of scenes with a collision"},
      {"OR", K::closed_loop, A::share, "1",
       "share of scenes off-road: ego centre > 2 m from the reference trajectory"},
      {"ORda", K::closed_loop, A::share, "1",
       "share of scenes off-road: a footprint corner > 0.3 m outside drivable lanes/junctions"},
      {"ADE", K::open_loop, A::mean, "m", "mean L2 distance to the logged future waypoints"},
      {"FDE", K::open_loop, A::mean, "m", "final L2 distance to the logged future waypoint"},
      {"ADR", K::open_loop, A::mean, "m", "mean distance to the reference polyline"},
      {"FDR", K::open_loop, A::mean, "m", "final distance to the reference polyline"},
      {"progress", K::extra, A::mean, "m",
       "arc length along the ego's route (its lane centrelines) from where it started"},
      {"max_jerk", K::extra, A::mean, "m/s^3", "max norm of the executed ego jerk"},
      {"max_lat_accel", K::extra, A::mean, "m/s^2", "max executed ego lateral acceleration"},
      {"red_light", K::extra, A::mean, "count", "stop lines crossed on red"},
      {"min_ttc", K::extra, A::mean, "s",
       "smallest constant-velocity time to collision (invalid when no actor closed in)"},
      {"near_miss", K::extra, A::mean, "count",
       "proximity episodes below the near-miss distance that never became a collision"},
      {"collisions", K::extra, A::mean, "count", "collision events (actor, contiguous overlap)"},
      {"junction_crossed_s", K::extra, A::mean, "s",
       "time until the ego left a signalized junction it entered (invalid if it never did)"},
      {"mean_speed_ratio", K::extra, A::mean, "1", "mean ego speed over the speed limit of its lane"},
      {"start_delay_s", K::extra, A::mean, "s",
       "time from a green for the standing ego to it moving at > 1 m/s (invalid without one)"},
      {"planner_ok_share", K::extra, A::mean, "1",
       "share of decisions the planner met exactly (hard waypoints within the limits)"},
      {"planner_soft_share", K::extra, A::mean, "1",
       "share of decisions planned with soft waypoints (fallback 1)"},
      {"planner_stretched_share", K::extra, A::mean, "1",
       "share of decisions planned with stretched timing (fallback 2)"},
      {"planner_infeasible_share", K::extra, A::mean, "1",
       "share of decisions the planner could not meet: the ego brakes (fallback 3)"},
      {"policy_failure_share", K::extra, A::mean, "1",
       "share of decisions that failed (exception, NaN, invalid request): the ego brakes"},
      {"brake_run_max", K::extra, A::mean, "s",
       "longest run of consecutive decisions that ended in a braking fallback"},
  };
  return table;
}

const MetricInfo& metric_info(const std::string& name) {
  for (const MetricInfo& m : all_metrics()) {
    if (name == m.name) return m;
  }
  throw Error("unknown metric '" + name + "' (known: " + known_names() + ")");
}

std::string metric_key(const std::string& name, std::optional<double> horizon_s) {
  const MetricInfo& info = metric_info(name);
  if (!horizon_s) {
    if (info.kind == MetricKind::open_loop) {
      throw Error("metric '" + name +
                  "' is open-loop: it has per-horizon keys and '@avg', no '@full'");
    }
    return name + "@full";
  }
  if (info.kind == MetricKind::extra) {
    throw Error("metric '" + name + "' is a whole-scenario extra: only '" + name + "@full' exists");
  }
  if (!is_known_horizon(*horizon_s)) {
    throw Error("metric '" + name + "': horizon " + format_horizon(*horizon_s) +
                " s is not one of 0.5, 1, 2, 3, 4");
  }
  return name + "@" + format_horizon(*horizon_s) + "s";
}

std::string metric_average_key(const std::string& name) {
  if (metric_info(name).kind != MetricKind::open_loop) {
    throw Error("metric '" + name + "': only open-loop metrics have an '@avg' key");
  }
  return name + "@avg";
}

MetricKey parse_metric_key(const std::string& key) {
  const std::size_t at = key.rfind('@');
  if (at == std::string::npos || at == 0 || at + 1 == key.size()) {
    throw Error("metric key '" + key + "': expected <name>@<t>s, <name>@full or <name>@avg");
  }
  MetricKey out;
  out.name = key.substr(0, at);
  metric_info(out.name);  // throws for an unknown name
  const std::string suffix = key.substr(at + 1);
  std::string canonical;
  if (suffix == "avg") {
    out.average = true;
    canonical = metric_average_key(out.name);
  } else if (suffix == "full") {
    canonical = metric_key(out.name, std::nullopt);
  } else {
    if (suffix.back() != 's') {
      throw Error("metric key '" + key + "': the horizon must end in 's' (e.g. '@0.5s')");
    }
    const std::string number = suffix.substr(0, suffix.size() - 1);
    char* end = nullptr;
    const double h = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(h)) {
      throw Error("metric key '" + key + "': '" + number + "' is not a number of seconds");
    }
    out.horizon_s = h;
    canonical = metric_key(out.name, h);
  }
  // Keys are looked up as strings, so "L2@1.0s" must not pass for "L2@1s".
  if (canonical != key) {
    throw Error("metric key '" + key + "' is not canonical: write '" + canonical + "'");
  }
  return out;
}

namespace {

// What values a metric can take: [0, 1] for shares, [0, inf) for distances, times, counts, ratios
// and norms, and any value for progress (which falls when the ego backs up).
struct MetricRange {
  double lo, hi;
  std::string what;  // "a share", "a count", ...
};

MetricRange metric_range(const MetricInfo& info) {
  const std::string name = info.name, unit = info.unit;
  const bool share = info.aggregate == MetricAggregate::share ||
                     (name.size() > 6 && name.compare(name.size() - 6, 6, "_share") == 0);
  if (share) return {0.0, 1.0, "a share"};
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (name == "progress") return {-inf, inf, "a signed distance"};
  return {0.0, inf,
          unit == "count" ? "a count" : unit == "m" ? "a distance" : unit == "s" ? "a time" : "never negative"};
}

// What one scenario's metrics say about each other, as a run writes them (metrics F5 of the
// hardening issue: a merge took `collisions@full` 3 beside `CR@full` 0):
//  - a scene's CR, OR and ORda are 0 or 1 (it collided, or left the road, or did not), and once
//    1 they stay 1 at every longer horizon;
//  - CR@full is 1 exactly when collisions@full counts at least one collision;
//  - the planner's shares of decisions (ok, soft, stretched, infeasible, policy failure) add up
//    to 1 when all five are there.
void check_metrics_agree(const std::map<std::string, double>& metrics, const std::string& entry) {
  const auto value = [&](const std::string& key) -> std::optional<double> {
    const auto it = metrics.find(key);
    return it == metrics.end() ? std::nullopt : std::optional<double>(it->second);
  };
  const auto text = [](double v) { return nlohmann::json(v).dump(); };
  for (const char* name : {"CR", "OR", "ORda"}) {
    std::optional<std::pair<std::string, double>> shorter;
    for (std::size_t i = 0; i <= std::size(kHorizonsS); ++i) {
      const std::string key = metric_key(name, i < std::size(kHorizonsS) ? std::optional<double>(kHorizonsS[i]) : std::nullopt);
      const std::optional<double> v = value(key);
      if (!v) continue;
      if (*v != 0.0 && *v != 1.0)
        throw Error(entry + key + ": " + text(*v) + " for one scene, which is 0 or 1 (the suite's share is in its summary)");
      if (shorter && shorter->second > *v)
        throw Error(entry + key + ": " + text(*v) + " contradicts " + shorter->first + " = " + text(shorter->second) +
                    " (what happened within a shorter horizon happened within a longer one)");
      shorter = std::make_pair(key, *v);
    }
  }
  const std::optional<double> cr = value("CR@full"), collisions = value("collisions@full");
  if (cr && collisions && (*cr == 1.0) != (*collisions > 0.0))
    throw Error(entry + "collisions@full: " + text(*collisions) + " contradicts CR@full = " + text(*cr) +
                " (a scene collided exactly when it counts a collision)");
  double sum = 0.0;
  int present = 0;
  for (const char* key : {"planner_ok_share@full", "planner_soft_share@full", "planner_stretched_share@full",
                          "planner_infeasible_share@full", "policy_failure_share@full"})
    if (const std::optional<double> v = value(key)) {
      sum += *v;
      ++present;
    }
  constexpr double kRoundingSlack = 1e-6;  // results round each metric to 1e-9
  if (present == 5 && std::abs(sum - 1.0) > kRoundingSlack)
    throw Error(entry + "planner_*_share@full and policy_failure_share@full add up to " + text(sum) +
                ", not 1 (every decision has exactly one outcome)");
}

}  // namespace

void check_result_metrics(const ResultsDocument& doc, const std::string& where) {
  for (std::size_t i = 0; i < doc.scenarios.size(); ++i) {
    const ScenarioResult& r = doc.scenarios[i];
    const std::string entry = where + ": scenarios[" + std::to_string(i) + "] (" + r.name + " seed " +
                              std::to_string(r.seed) + "): metrics.";
    for (const auto& [key, value] : r.metrics) {
      const MetricInfo* info = nullptr;
      try {
        info = &metric_info(parse_metric_key(key).name);
      } catch (const Error& e) {
        throw Error(entry + key + ": " + e.what());
      }
      const MetricRange range = metric_range(*info);
      if (range.hi == 1.0 && !(value >= 0.0 && value <= 1.0))
        throw Error(entry + key + ": " + nlohmann::json(value).dump() + " is a share, so in [0, 1]");
      if (!(value >= range.lo))
        throw Error(entry + key + ": " + nlohmann::json(value).dump() + " is " + range.what + ", so >= 0");
      if (std::string(info->unit) == "count" && value != std::floor(value))
        throw Error(entry + key + ": " + nlohmann::json(value).dump() + " is a count, so a whole number");
    }
    check_metrics_agree(r.metrics, entry);
  }
}

std::vector<std::string> select_metrics(const std::vector<std::string>& names,
                                        const std::vector<MetricKind>& kinds) {
  auto wanted = [&](MetricKind k) {
    return std::find(kinds.begin(), kinds.end(), k) != kinds.end();
  };
  for (const std::string& name : names) {
    const MetricInfo& info = metric_info(name);
    if (!wanted(info.kind)) {
      throw Error("metric '" + name + "' is " + to_string(info.kind) + " and does not belong here");
    }
  }
  std::vector<std::string> out;
  for (const MetricInfo& m : all_metrics()) {
    if (!wanted(m.kind)) continue;
    if (names.empty() || std::find(names.begin(), names.end(), m.name) != names.end()) {
      out.push_back(m.name);
    }
  }
  return out;
}

// ---- geometry -------------------------------------------------------------------------------

ReferenceLine::ReferenceLine(Polyline points) : points_(std::move(points)) {
  if (points_.empty()) throw Error("reference line: no points");
  cumulative_.resize(points_.size());
  cumulative_[0] = 0.0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw Error("reference line: point " + std::to_string(i) + " is not finite");
    }
    if (i > 0) cumulative_[i] = cumulative_[i - 1] + (points_[i] - points_[i - 1]).norm();
  }
}

PolylineProjection ReferenceLine::project_range(const Vec2& p, std::size_t first_segment,
                                                std::size_t last_segment) const {
  PolylineProjection best;
  if (points_.size() == 1) {
    best.distance_m = (p - points_[0]).norm();
    best.point = points_[0];
    return best;
  }
  for (std::size_t i = first_segment; i <= last_segment; ++i) {
    const Vec2& a = points_[i];
    const Vec2 ab = points_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + u * ab;
    const double d = (p - q).norm();
    if (d < best.distance_m) {
      best.distance_m = d;
      best.point = q;
      best.segment = i;
      best.arc_length_m = cumulative_[i] + u * (cumulative_[i + 1] - cumulative_[i]);
    }
  }
  return best;
}

PolylineProjection ReferenceLine::project(const Vec2& p) const {
  if (points_.empty()) return {};
  return project_range(p, 0, points_.size() < 2 ? 0 : points_.size() - 2);
}

PolylineProjection ReferenceLine::project_near(const Vec2& p, double around_arc_m,
                                               double window_m) const {
  if (points_.size() < 2) return project(p);
  const std::size_t last_seg = points_.size() - 2;
  // First segment whose end reaches around - window; last one whose start is within around +
  // window.
  const auto lo = std::lower_bound(cumulative_.begin(), cumulative_.end(), around_arc_m - window_m);
  const auto hi = std::upper_bound(cumulative_.begin(), cumulative_.end(), around_arc_m + window_m);
  std::size_t first =
      lo == cumulative_.begin() ? 0 : static_cast<std::size_t>(lo - cumulative_.begin()) - 1;
  std::size_t last =
      hi == cumulative_.begin() ? 0 : static_cast<std::size_t>(hi - cumulative_.begin()) - 1;
  first = std::min(first, last_seg);
  last = std::min(std::max(last, first), last_seg);
  return project_range(p, first, last);
}

double distance_to_polyline(const Vec2& p, const Polyline& polyline) {
  if (polyline.empty()) return std::numeric_limits<double>::infinity();
  if (polyline.size() == 1) return (p - polyline[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec2& a = polyline[i];
    const Vec2 ab = polyline[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + u * ab)).norm());
  }
  return best;
}

// ---- comfort --------------------------------------------------------------------------------

ComfortStats comfort_stats(const std::vector<double>& t_s, const std::vector<Vec2>& positions) {
  if (t_s.size() != positions.size()) {
    throw Error("comfort: " + std::to_string(t_s.size()) + " times but " +
                std::to_string(positions.size()) + " positions");
  }
  const std::size_t n = t_s.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t_s[i]) || !positions[i].allFinite()) {
      throw Error("comfort: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(t_s[i] > t_s[i - 1])) {
      throw Error("comfort: time of sample " + std::to_string(i) + " does not increase");
    }
  }
  // Newton divided differences: exact for polynomials of the matching degree even with uneven
  // steps, so a cubic path gives its jerk exactly and a quadratic one its acceleration.
  std::vector<Vec2> d1, d2;  // f[t_i, t_i+1], f[t_i, t_i+1, t_i+2]
  for (std::size_t i = 0; i + 1 < n; ++i)
    d1.push_back((positions[i + 1] - positions[i]) / (t_s[i + 1] - t_s[i]));
  for (std::size_t i = 0; i + 2 < n; ++i) d2.push_back((d1[i + 1] - d1[i]) / (t_s[i + 2] - t_s[i]));

  ComfortStats out;
  if (n >= 3) {
    double max_lat = 0.0;
    for (std::size_t i = 0; i + 2 < n; ++i) {
      const Vec2 accel = 2.0 * d2[i];
      // Velocity of the interpolating quadratic at the middle sample.
      const Vec2 vel = d1[i] + d2[i] * (t_s[i + 1] - t_s[i]);
      const double speed = vel.norm();
      // Standing still has no lateral direction; |a x v|/|v| is bounded by |a| anyway.
      if (speed < 1e-6) continue;
      const double lat = std::abs(vel.x() * accel.y() - vel.y() * accel.x()) / speed;
      max_lat = std::max(max_lat, lat);
    }
    out.max_lat_accel = MetricValue::of(max_lat);
  }
  if (n >= 4) {
    double max_jerk = 0.0;
    for (std::size_t i = 0; i + 3 < n; ++i) {
      const Vec2 d3 = (d2[i + 1] - d2[i]) / (t_s[i + 3] - t_s[i]);
      max_jerk = std::max(max_jerk, (6.0 * d3).norm());
    }
    out.max_jerk = MetricValue::of(max_jerk);
  }
  return out;
}

// ---- closed loop ----------------------------------------------------------------------------

namespace {

// Index one past the last record within [t0, t0 + horizon]; all records for the full scene.
std::size_t end_of_window(const std::vector<TickRecord>& records, std::optional<double> horizon_s) {
  if (!horizon_s) return records.size();
  const double t_end = records.front().t_s + *horizon_s + kTimeEps;
  std::size_t i = 0;
  while (i < records.size() && records[i].t_s <= t_end) ++i;
  return i;
}

bool covers(const std::vector<TickRecord>& records, std::optional<double> horizon_s) {
  if (records.empty()) return false;
  if (!horizon_s) return true;
  return records.back().t_s - records.front().t_s >= *horizon_s - kTimeEps;
}

template <typename Pred>
MetricValue any_event_metric(const std::vector<TickRecord>& records,
                             std::optional<double> horizon_s, Pred event) {
  if (records.empty()) return MetricValue::invalid();
  const std::size_t end = end_of_window(records, horizon_s);
  for (std::size_t i = 0; i < end; ++i) {
    if (event(records[i])) return MetricValue::of(1.0);
  }
  return covers(records, horizon_s) ? MetricValue::of(0.0) : MetricValue::invalid();
}

// The planner_* / policy_failure_share / brake_run_max extras; shares are invalid without
// decisions (log replay makes none).
MetricValue planner_record_metric(const std::string& name, const PlannerRecord& r) {
  if (name == "brake_run_max") return r.decisions > 0 ? MetricValue::of(r.longest_brake_s) : MetricValue::invalid();
  if (r.decisions <= 0) return MetricValue::invalid();
  const int count = name == "planner_ok_share"           ? r.ok
                    : name == "planner_soft_share"       ? r.soft
                    : name == "planner_stretched_share"  ? r.stretched
                    : name == "planner_infeasible_share" ? r.infeasible
                    : name == "policy_failure_share"     ? r.policy_failures
                                                         : -1;
  if (count < 0) throw Error("closed-loop metrics: no rule for the extra '" + name + "'");
  return MetricValue::of(static_cast<double>(count) / r.decisions);
}

MetricValue finite_or_invalid(double v) {
  return std::isfinite(v) ? MetricValue::of(v) : MetricValue::invalid();
}

}  // namespace

MetricValue l2_metric(const std::vector<TickRecord>& records, std::optional<double> horizon_s) {
  if (!covers(records, horizon_s)) return MetricValue::invalid();
  const std::size_t end = end_of_window(records, horizon_s);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if (!records[i].has_logged) continue;
    sum += (records[i].executed.position() - records[i].logged.position()).norm();
    ++count;
  }
  return count > 0 ? MetricValue::of(sum / static_cast<double>(count)) : MetricValue::invalid();
}

MetricValue collision_rate_metric(const std::vector<TickRecord>& records,
                                  std::optional<double> horizon_s) {
  return any_event_metric(records, horizon_s, [](const TickRecord& r) { return r.collided; });
}

MetricValue offroad_metric(const std::vector<TickRecord>& records, std::optional<double> horizon_s,
                           bool drivable_area_variant) {
  return any_event_metric(records, horizon_s, [drivable_area_variant](const TickRecord& r) {
    return drivable_area_variant ? r.offroad_b : r.offroad_a;
  });
}

MetricMap closed_loop_metrics(const std::vector<TickRecord>& records,
                              const ClosedLoopExtras& extras,
                              const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    const TickRecord& r = records[i];
    if (!std::isfinite(r.t_s) || !r.executed.is_finite() ||
        (r.has_logged && !r.logged.is_finite())) {
      throw Error("closed-loop metrics: record " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(r.t_s > records[i - 1].t_s)) {
      throw Error("closed-loop metrics: record " + std::to_string(i) +
                  " (t = " + std::to_string(r.t_s) + " s) is not after the previous one");
    }
  }
  const std::vector<std::string> selected =
      select_metrics(names, {MetricKind::closed_loop, MetricKind::extra});
  MetricMap out;
  for (const std::string& name : selected) {
    const MetricInfo& info = metric_info(name);
    if (info.kind == MetricKind::closed_loop) {
      auto compute = [&](std::optional<double> h) {
        if (name == "L2") return l2_metric(records, h);
        if (name == "CR") return collision_rate_metric(records, h);
        return offroad_metric(records, h, name == "ORda");
      };
      for (double h : kHorizonsS) out[metric_key(name, h)] = compute(h);
      out[metric_key(name, std::nullopt)] = compute(std::nullopt);
      continue;
    }
    // Extras describe a scenario that ran; with no record at all there is nothing to describe.
    MetricValue v;
    if (!records.empty()) {
      if (name == "progress")
        v = finite_or_invalid(extras.progress_m);
      else if (name == "max_jerk")
        v = finite_or_invalid(extras.max_jerk_mps3);
      else if (name == "max_lat_accel")
        v = finite_or_invalid(extras.max_lat_accel_mps2);
      else if (name == "red_light")
        v = MetricValue::of(extras.red_light_violations);
      else if (name == "min_ttc")
        v = finite_or_invalid(extras.min_ttc_s);
      else if (name == "near_miss")
        v = MetricValue::of(extras.near_misses);
      else if (name == "collisions")
        v = MetricValue::of(extras.collisions);
      else if (name == "junction_crossed_s")
        v = finite_or_invalid(extras.junction_crossed_s);
      else if (name == "mean_speed_ratio")
        v = finite_or_invalid(extras.mean_speed_ratio);
      else if (name == "start_delay_s")
        v = finite_or_invalid(extras.start_delay_s);
      else
        v = planner_record_metric(name, extras.planner);
    }
    out[metric_key(name, std::nullopt)] = v;
  }
  return out;
}

// ---- open loop ------------------------------------------------------------------------------

namespace {

// Number of waypoints within the horizon, or 0 if the input cannot cover it.
std::size_t waypoints_within(const OpenLoopInput& in, double horizon_s, std::size_t available) {
  if (!(in.dt_s > 0.0) || !(horizon_s > 0.0)) return 0;
  const long n = std::lround(horizon_s / in.dt_s);
  if (n < 1 || static_cast<std::size_t>(n) > available) return 0;
  return static_cast<std::size_t>(n);
}

const Polyline& reference_of(const OpenLoopInput& in) {
  return in.reference.empty() ? in.truth : in.reference;
}

}  // namespace

MetricValue ade_metric(const OpenLoopInput& in, double horizon_s) {
  const std::size_t n =
      waypoints_within(in, horizon_s, std::min(in.predicted.size(), in.truth.size()));
  if (n == 0) return MetricValue::invalid();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += (in.predicted[i] - in.truth[i]).norm();
  return MetricValue::of(sum / static_cast<double>(n));
}

MetricValue fde_metric(const OpenLoopInput& in, double horizon_s) {
  const std::size_t n =
      waypoints_within(in, horizon_s, std::min(in.predicted.size(), in.truth.size()));
  if (n == 0) return MetricValue::invalid();
  return MetricValue::of((in.predicted[n - 1] - in.truth[n - 1]).norm());
}

MetricValue adr_metric(const OpenLoopInput& in, double horizon_s) {
  const Polyline& ref = reference_of(in);
  const std::size_t n = waypoints_within(in, horizon_s, in.predicted.size());
  if (n == 0 || ref.empty()) return MetricValue::invalid();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += distance_to_polyline(in.predicted[i], ref);
  return MetricValue::of(sum / static_cast<double>(n));
}

MetricValue fdr_metric(const OpenLoopInput& in, double horizon_s) {
  const Polyline& ref = reference_of(in);
  const std::size_t n = waypoints_within(in, horizon_s, in.predicted.size());
  if (n == 0 || ref.empty()) return MetricValue::invalid();
  return MetricValue::of(distance_to_polyline(in.predicted[n - 1], ref));
}

MetricMap open_loop_metrics(const OpenLoopInput& in, const std::vector<std::string>& names) {
  if (!(in.dt_s > 0.0) || !std::isfinite(in.dt_s)) {
    throw Error("open-loop metrics: dt_s = " + std::to_string(in.dt_s) + " must be positive");
  }
  auto check = [](const std::vector<Vec2>& pts, const char* what) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!pts[i].allFinite()) {
        throw Error(std::string("open-loop metrics: ") + what + " waypoint " + std::to_string(i) +
                    " is not finite");
      }
    }
  };
  check(in.predicted, "predicted");
  check(in.truth, "truth");
  check(in.reference, "reference");
  MetricMap out;
  for (const std::string& name : select_metrics(names, {MetricKind::open_loop})) {
    auto compute = [&](double h) {
      if (name == "ADE") return ade_metric(in, h);
      if (name == "FDE") return fde_metric(in, h);
      if (name == "ADR") return adr_metric(in, h);
      return fdr_metric(in, h);
    };
    double sum = 0.0;
    bool all_valid = true;
    for (double h : kHorizonsS) {
      const MetricValue v = compute(h);
      out[metric_key(name, h)] = v;
      all_valid = all_valid && v.valid;
      sum += v.value;
    }
    const double count = static_cast<double>(std::size(kHorizonsS));
    out[metric_average_key(name)] =
        all_valid ? MetricValue::of(sum / count) : MetricValue::invalid();
  }
  return out;
}

// ---- suites ---------------------------------------------------------------------------------

SummaryMap summarize(const std::vector<MetricMap>& per_scenario) {
  SummaryMap out;
  for (const MetricMap& scenario : per_scenario) {
    for (const auto& [key, v] : scenario) {
      MetricSummary& s = out[key];
      if (!v.valid) continue;
      // Accumulate the sum in `value`; divided below.
      s.value = s.count == 0 ? v.value : s.value + v.value;
      ++s.count;
    }
  }
  for (auto& [key, s] : out) {
    s.valid = s.count > 0;
    s.value = s.valid ? s.value / static_cast<double>(s.count) : kNaN;
  }
  return out;
}

std::map<std::string, double> valid_metric_values(const MetricMap& m) {
  std::map<std::string, double> out;
  for (const auto& [key, v] : m) {
    if (v.valid) out.emplace(key, v.value);
  }
  return out;
}

void to_json(nlohmann::json& j, const MetricValue& v) {
  j = nlohmann::json{{"value", v.valid ? nlohmann::json(v.value) : nlohmann::json(nullptr)},
                     {"valid", v.valid}};
}

void to_json(nlohmann::json& j, const MetricSummary& s) {
  j = nlohmann::json{{"value", s.valid ? nlohmann::json(s.value) : nlohmann::json(nullptr)},
                     {"valid", s.valid},
                     {"count", s.count}};
}

// ---- behaviour checks --------------------------------------------------------------------------

void validate_checks(const Scenario& scenario) {
  for (const ScenarioCheck& c : scenario.checks) {
    try {
      const MetricKey key = parse_metric_key(c.metric);
      const MetricInfo& info = metric_info(key.name);
      if (key.average || info.kind == MetricKind::open_loop)
        throw Error("'" + key.name + "' is an open-loop metric; a check bounds a closed-loop one");
      // A bound that no run can meet fails every run, a finding no policy can fix.
      const MetricRange range = metric_range(info);
      auto number = [](double v) { return nlohmann::json(v).dump(); };
      if (c.max && *c.max < range.lo)
        throw Error("max " + number(*c.max) + " is below " + number(range.lo) + ", the least " + range.what +
                    " can be, so no run passes");
      if (c.min && *c.min > range.hi)
        throw Error("min " + number(*c.min) + " is above " + number(range.hi) + ", the most " + range.what +
                    " can be, so no run passes");
    } catch (const Error& e) {
      throw Error(scenario.file + ":" + std::to_string(c.line) + ": checks." + c.metric + ": " + e.what());
    }
  }
}

std::vector<CheckResult> evaluate_checks(const std::vector<ScenarioCheck>& checks,
                                         const std::map<std::string, double>& metrics) {
  std::vector<CheckResult> out;
  for (const ScenarioCheck& c : checks) {
    CheckResult r;
    r.metric = c.metric;
    r.min = c.min;
    r.max = c.max;
    if (const auto it = metrics.find(c.metric); it != metrics.end()) {
      r.value = it->second;
      r.passed = (!c.min || it->second >= *c.min) && (!c.max || it->second <= *c.max);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace bevsim
