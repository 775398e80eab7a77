// The paper's metrics, as pure functions of plain inputs (no SUMO, no Box2D, no state).
//
// Every metric returns a MetricValue {value, valid}; when `valid` is false the value means
// nothing and is left out of every average (Waymax-style). Metrics are addressed by stable keys
// that users read in results.json and reports:
//   "<name>@<t>s"  the metric over the first t seconds, t in kHorizonsS, formatted with %g
//                  ("L2@0.5s", "CR@1s", "ADE@4s");
//   "<name>@full"  the metric over the whole scenario ("L2@full", "progress@full");
//   "<name>@avg"   open loop only: the mean over the five horizons ("ADE@avg").
// Names are registered in one table (metric_info) that rejects unknown names.
//
// Closed loop (planning), per scenario, from per-tick records:
//   L2    mean distance (m) between executed and logged ego positions over [0, t]
//   CR    1 if the ego collided with any actor within [0, t], else 0 (a share in summaries)
//   OR    1 if the ego went off-road within [0, t], paper variant (a): the ego centre is more
//         than 2 m from the reference trajectory (a share in summaries)
//   ORda  as OR, drivable-area variant (b): a footprint corner more than 0.3 m outside the
//         union of drivable lanes and junctions
//   extras, "@full" only: progress (m along the ego's route), max_jerk (m/s^3),
//   max_lat_accel (m/s^2), red_light (count), min_ttc (s), near_miss (count), collisions (count
//   of events), and the planner's record over the decision ticks: planner_ok_share,
//   planner_soft_share, planner_stretched_share, planner_infeasible_share, policy_failure_share
//   (shares of decisions; invalid when the policy made none, as log replay does) and
//   brake_run_max (s, the longest run of consecutive decisions that ended in a braking fallback)
// Open loop (decision), per decision, from 0.1 s waypoints:
//   ADE/FDE  mean / final L2 distance (m) to the logged future over the first t seconds
//   ADR/FDR  mean / final distance (m) to the closest point of the reference polyline
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/world/results.hpp"
#include "sim/world/scenario.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

// A metric's result. If `valid` is false, `value` is meaningless (NaN) and is excluded from
// averages, e.g. L2@4s of a 3 s scene.
struct MetricValue {
  double value = std::numeric_limits<double>::quiet_NaN();
  bool valid = false;

  static MetricValue of(double v) { return {v, true}; }
  static MetricValue invalid() { return {}; }
};

// Metric key -> value for one scenario (closed loop) or one decision (open loop). A std::map,
// so that iteration (and JSON output) is in a fixed order.
using MetricMap = std::map<std::string, MetricValue>;

// The horizons of the paper's tables, in s.
inline constexpr double kHorizonsS[] = {0.5, 1.0, 2.0, 3.0, 4.0};

// ---- registry -------------------------------------------------------------------------------

enum class MetricKind {
  closed_loop,  // per-horizon and "@full" over a closed-loop scenario
  extra,        // closed loop, "@full" only
  open_loop,    // per-horizon and "@avg" over one decision
};

// How per-scenario values combine into a suite summary. Every metric is averaged over its
// valid values; `share` marks the 0/1 metrics whose mean is a share of scenes.
enum class MetricAggregate { mean, share };

struct MetricInfo {
  const char* name;  // "L2", "CR", ...
  MetricKind kind;
  MetricAggregate aggregate;
  const char* unit;         // "m", "1" (share), "m/s^3", "count", ...
  const char* description;  // one line, for reports and `--help`
};

// Every registered metric, in a fixed order (the order of the paper's tables, then extras).
const std::vector<MetricInfo>& all_metrics();
// The metric called `name`. Throws bevsim::Error naming `name` and listing the known names when
// it is not registered.
const MetricInfo& metric_info(const std::string& name);

// A parsed key. `horizon_s` is empty for "@full" and "@avg"; `average` marks "@avg".
struct MetricKey {
  std::string name;
  std::optional<double> horizon_s;
  bool average = false;
};

// "L2" + 0.5 -> "L2@0.5s"; "L2" + nullopt -> "L2@full". Throws bevsim::Error for an unknown
// name, or a horizon that is not one of kHorizonsS.
std::string metric_key(const std::string& name, std::optional<double> horizon_s);
// "ADE" -> "ADE@avg" (open-loop metrics only; throws bevsim::Error otherwise).
std::string metric_average_key(const std::string& name);
// The inverse of metric_key/metric_average_key. Throws bevsim::Error naming the key when the
// name is unknown, the suffix is malformed or the horizon is not one of kHorizonsS.
MetricKey parse_metric_key(const std::string& key);

// Checks the metrics of a results document against the registry, which results_from_json
// (sim/world) cannot see: each key is a registered metric at a known horizon, written as
// metric_key writes it ("L2@1s", not "L2@1.0s"); a share (CR, OR, ORda, *_share) lies in [0, 1]
// and every metric but progress is >= 0. Throws bevsim::Error "<where>: scenarios[i] (<name> seed <s>): metrics.<key>: why".
void check_result_metrics(const ResultsDocument& doc, const std::string& where);

// Checks a user's selection of metric names (e.g. from a config) against the registry and the
// expected kind(s); returns the names in registry order. An empty selection means "all of
// these kinds". Throws bevsim::Error naming the first unknown or misplaced name.
std::vector<std::string> select_metrics(const std::vector<std::string>& names,
                                        const std::vector<MetricKind>& kinds);

// ---- geometry shared by the scorer and the open-loop metrics --------------------------------

// The closest point of a polyline to a query point.
struct PolylineProjection {
  double distance_m = std::numeric_limits<double>::infinity();  // to the closest point
  double arc_length_m = 0.0;  // from the polyline's first vertex to the closest point
  std::size_t segment = 0;    // index i of the closest segment [p_i, p_{i+1}]
  Vec2 point{0.0, 0.0};       // the closest point, same frame as the polyline
};

// A polyline with its cumulative arc lengths, for repeated projections (the reference route).
class ReferenceLine {
 public:
  ReferenceLine() = default;
  // Throws bevsim::Error when `points` is empty or holds a non-finite coordinate.
  explicit ReferenceLine(Polyline points);

  // The closest point over the whole polyline. A one-point line projects onto that point.
  PolylineProjection project(const Vec2& p) const;
  // The closest point among the segments whose arc length range meets
  // [around_arc_m - window_m, around_arc_m + window_m]: for tracking a moving point without
  // jumping to another pass of a self-crossing route, and in O(window) instead of O(n).
  PolylineProjection project_near(const Vec2& p, double around_arc_m, double window_m) const;

  const Polyline& points() const { return points_; }
  double length_m() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  bool empty() const { return points_.empty(); }

 private:
  PolylineProjection project_range(const Vec2& p, std::size_t first_segment,
                                   std::size_t last_segment) const;

  Polyline points_;
  std::vector<double> cumulative_;  // cumulative_[i]: arc length (m) at points_[i]
};

// Distance (m) from `p` to the closest point of `polyline` (vertices and segment interiors).
// 0 on the polyline itself; +inf for an empty polyline.
double distance_to_polyline(const Vec2& p, const Polyline& polyline);

// ---- comfort --------------------------------------------------------------------------------

// Comfort of an executed trajectory, from finite differences of its sampled positions.
struct ComfortStats {
  MetricValue max_jerk;  // m/s^3, max |d^3 p/dt^3| (the jerk vector's norm); needs >= 4 samples
  MetricValue
      max_lat_accel;  // m/s^2, max |a x v|/|v| (acceleration across the velocity); >= 3 samples
};

// `t_s` strictly increasing (s), `positions` world frame, same length. Non-uniform steps are
// handled (divided differences). Throws bevsim::Error if the sizes differ, a time does not
// increase or a value is not finite.
ComfortStats comfort_stats(const std::vector<double>& t_s, const std::vector<Vec2>& positions);

// ---- closed loop ----------------------------------------------------------------------------

// What the closed-loop runner records for the ego at each tick.
struct TickRecord {
  double t_s = 0.0;        // scenario clock (s); the first record is t = 0 of the metrics
  Pose executed;           // the ego as simulated, box centre, world frame
  Pose logged;             // the ego in the log (reference pass) at the same t
  bool has_logged = true;  // false once the log has ended (left out of L2)
  bool collided = false;   // the ego overlapped an actor at this tick
  bool offroad_a = false;  // paper variant: centre > 2 m from the reference trajectory
  bool offroad_b = false;  // drivable-area variant: a corner > 0.3 m outside lanes/junctions
};

// How the decisions of a closed-loop pass went through the planner (counted by the runner).
struct PlannerRecord {
  int decisions = 0;         // decision ticks
  int ok = 0;                // planner statuses of valid decisions
  int soft = 0;
  int stretched = 0;
  int infeasible = 0;        // the planner's braking fallback
  int policy_failures = 0;   // invalid decisions (an exception, a NaN) and invalid requests
  double longest_brake_s = 0.0;  // s, consecutive decisions ending in braking, times their spacing
};

// Whole-scenario extras, from the scorer. NaN / infinite values make their metric invalid.
struct ClosedLoopExtras {
  double progress_m = std::numeric_limits<double>::quiet_NaN();  // arc length along the reference
  double max_jerk_mps3 = std::numeric_limits<double>::quiet_NaN();
  double max_lat_accel_mps2 = std::numeric_limits<double>::quiet_NaN();
  int red_light_violations = 0;
  // Smallest constant-velocity time to collision (s); +inf when no actor ever closed in within
  // the scorer's TTC horizon, which makes min_ttc invalid (a scene with no conflict has no TTC).
  double min_ttc_s = std::numeric_limits<double>::infinity();
  int near_misses = 0;
  int collisions = 0;  // collision events (one per actor and contiguous overlap episode)
  // The behaviour checks of sim/score/behaviour.hpp; NaN when they did not happen.
  double junction_crossed_s = std::numeric_limits<double>::quiet_NaN();
  double mean_speed_ratio = std::numeric_limits<double>::quiet_NaN();
  double start_delay_s = std::numeric_limits<double>::quiet_NaN();
  // The planner's record: decision ticks by outcome (they add up to `decisions`), and the
  // longest run of consecutive decisions that ended in braking (infeasible or a failure), in s.
  PlannerRecord planner;
};

// The scene covers horizon t when the last record is at least t after the first one.
// L2@t is valid when the horizon is covered and a logged pose exists within [0, t]. CR/OR/ORda@t
// are 1 as soon as an event happens within [0, t] (known even if the scene then ends), and 0
// only if the horizon is covered; otherwise invalid. "@full" uses every record; all are invalid
// for an empty record list.
MetricValue l2_metric(const std::vector<TickRecord>& records, std::optional<double> horizon_s);
MetricValue collision_rate_metric(const std::vector<TickRecord>& records,
                                  std::optional<double> horizon_s);
MetricValue offroad_metric(const std::vector<TickRecord>& records, std::optional<double> horizon_s,
                           bool drivable_area_variant);

// The per-scenario closed-loop map: for each selected closed-loop metric, "<name>@<t>s" for every
// horizon and "<name>@full"; for each selected extra, "<name>@full". `names` empty = all.
// `records` must be ordered by time (throws bevsim::Error otherwise).
MetricMap closed_loop_metrics(const std::vector<TickRecord>& records,
                              const ClosedLoopExtras& extras,
                              const std::vector<std::string>& names = {});

// ---- open loop ------------------------------------------------------------------------------

// One decision: predicted waypoints and the logged future, both in the same frame (the ego
// frame of the decision), waypoint i at time (i + 1) * dt_s. `reference` is the polyline for
// ADR/FDR; when empty, `truth` is used (the logged future polyline).
struct OpenLoopInput {
  std::vector<Vec2> predicted;
  std::vector<Vec2> truth;
  Polyline reference;
  double dt_s = 0.1;
};

// Over the first n = round(horizon_s / dt_s) waypoints; invalid if either sequence is shorter.
MetricValue ade_metric(const OpenLoopInput& in, double horizon_s);
MetricValue fde_metric(const OpenLoopInput& in, double horizon_s);
MetricValue adr_metric(const OpenLoopInput& in, double horizon_s);
MetricValue fdr_metric(const OpenLoopInput& in, double horizon_s);

// "<name>@<t>s" for every horizon and "<name>@avg" (the mean over the horizons, valid only when
// all five are) for each selected open-loop metric. `names` empty = ADE, FDE, ADR, FDR. Throws
// bevsim::Error for a non-positive dt_s or non-finite waypoints.
MetricMap open_loop_metrics(const OpenLoopInput& in, const std::vector<std::string>& names = {});

// ---- suites ---------------------------------------------------------------------------------

// One key of a suite summary: the mean over the valid per-scenario values (for CR/OR/ORda the
// share of scenes), and how many scenarios contributed. Invalid when none did.
struct MetricSummary {
  double value = std::numeric_limits<double>::quiet_NaN();
  bool valid = false;
  std::size_t count = 0;  // scenarios with a valid value
};
using SummaryMap = std::map<std::string, MetricSummary>;

// Means over valid values, key by key, over the union of the keys of `per_scenario`.
SummaryMap summarize(const std::vector<MetricMap>& per_scenario);

// The valid entries of `m` as plain numbers (results.json keeps only valid metrics).
std::map<std::string, double> valid_metric_values(const MetricMap& m);

// JSON, for results.json (found by nlohmann's ADL, so `nlohmann::json j = metric_map;` works):
// MetricValue -> {"value": v, "valid": true} or {"value": null, "valid": false};
// MetricSummary -> the same plus "count".
void to_json(nlohmann::json& j, const MetricValue& v);
void to_json(nlohmann::json& j, const MetricSummary& s);

// ---- behaviour checks (a scenario's `checks:`) -------------------------------------------------

// Throws bevsim::Error "<scenario file>:<line>: checks.<key>: why" for a check whose key is not a
// closed-loop metric key (an open-loop metric, an unknown name, a malformed horizon).
void validate_checks(const Scenario& scenario);
// Each check on the run's valid metrics: passed when the metric is there and within the bounds.
std::vector<CheckResult> evaluate_checks(const std::vector<ScenarioCheck>& checks,
                                         const std::map<std::string, double>& metrics);

}  // namespace bevsim
