// Tests of the paper's metrics on hand-made fixtures. The displacement cases mirror L5Kit's
// test_metrics.py (identical trajectories give 0, an offset of (1, 1) gives sqrt(2)).
#include "sim/score/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/world/error.hpp"

namespace bevsim {
namespace {

// A scene of `ticks` records at 0.1 s along +x at 10 m/s; the executed ego is the logged one
// shifted by `offset`.
std::vector<TickRecord> scene(int ticks, Vec2 offset = {0.0, 0.0}) {
  std::vector<TickRecord> out;
  for (int i = 0; i < ticks; ++i) {
    TickRecord r;
    r.t_s = 0.1 * i;
    r.logged = {1.0 * i, 0.0, 0.0};
    r.executed = {1.0 * i + offset.x(), offset.y(), 0.0};
    out.push_back(r);
  }
  return out;
}

TEST(Keys, FormatAndParse) {
  EXPECT_EQ(metric_key("L2", 0.5), "L2@0.5s");
  EXPECT_EQ(metric_key("CR", 1.0), "CR@1s");
  EXPECT_EQ(metric_key("ORda", 4.0), "ORda@4s");
  EXPECT_EQ(metric_key("L2", std::nullopt), "L2@full");
  EXPECT_EQ(metric_average_key("ADE"), "ADE@avg");
  const MetricKey k = parse_metric_key("FDR@2s");
  EXPECT_EQ(k.name, "FDR");
  ASSERT_TRUE(k.horizon_s);
  EXPECT_DOUBLE_EQ(*k.horizon_s, 2.0);
  EXPECT_FALSE(parse_metric_key("progress@full").horizon_s);
  EXPECT_TRUE(parse_metric_key("ADE@avg").average);
  EXPECT_THROW(parse_metric_key("L2@1.0s"), Error);  // not canonical
  EXPECT_THROW(parse_metric_key("L2@1.5s"), Error);  // not a horizon of the paper
  EXPECT_THROW(parse_metric_key("L2@soon"), Error);
  EXPECT_THROW(parse_metric_key("progress@1s"), Error);  // extras are whole-scenario only
  EXPECT_THROW(metric_key("ADE", std::nullopt), Error);  // open loop has no @full
}

TEST(Registry, RejectsUnknownNames) {
  EXPECT_EQ(metric_info("CR").aggregate, MetricAggregate::share);
  EXPECT_EQ(metric_info("ADE").kind, MetricKind::open_loop);
  try {
    metric_info("L3");
    FAIL() << "unknown name accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'L3'"), std::string::npos);
    EXPECT_NE(what.find("L2"), std::string::npos);  // lists the known names
  }
  EXPECT_THROW(parse_metric_key("L3@1s"), Error);
  EXPECT_THROW(closed_loop_metrics(scene(5), {}, {"L2", "typo"}), Error);
  EXPECT_THROW(closed_loop_metrics(scene(5), {}, {"ADE"}), Error);  // open loop in closed loop
  EXPECT_EQ(select_metrics({"CR", "L2"}, {MetricKind::closed_loop}),
            (std::vector<std::string>{"L2", "CR"}));  // registry order
}

TEST(ClosedLoop, IdenticalTrajectoriesGiveZeroAndOffsetOneOneGivesSqrtTwo) {
  const MetricMap same = closed_loop_metrics(scene(51), {});
  const MetricMap offset = closed_loop_metrics(scene(51, {1.0, 1.0}), {});
  for (const std::string key : {"L2@0.5s", "L2@1s", "L2@2s", "L2@3s", "L2@4s", "L2@full"}) {
    ASSERT_TRUE(same.at(key).valid) << key;
    EXPECT_DOUBLE_EQ(same.at(key).value, 0.0) << key;
    ASSERT_TRUE(offset.at(key).valid) << key;
    EXPECT_NEAR(offset.at(key).value, 1.41421, 1e-5) << key;
  }
}

TEST(ClosedLoop, L2IsTheMeanOverTheWindow) {
  // Lateral offset grows by 0.1 m a tick: mean over [0, 0.5 s] (ticks 0..5) is 0.25 m.
  std::vector<TickRecord> r = scene(11);
  for (std::size_t i = 0; i < r.size(); ++i) r[i].executed.y = 0.1 * static_cast<double>(i);
  EXPECT_NEAR(l2_metric(r, 0.5).value, 0.25, 1e-12);
  EXPECT_NEAR(l2_metric(r, 1.0).value, 0.5, 1e-12);
  EXPECT_NEAR(l2_metric(r, std::nullopt).value, 0.5, 1e-12);
  // Ticks with no logged pose are left out.
  r[10].has_logged = false;
  EXPECT_NEAR(l2_metric(r, std::nullopt).value, 0.45, 1e-12);
}

TEST(ClosedLoop, HorizonsBeyondTheSceneAreInvalid) {
  const MetricMap m = closed_loop_metrics(scene(26), {});  // t = 0 .. 2.5 s
  EXPECT_TRUE(m.at("L2@2s").valid);
  EXPECT_FALSE(m.at("L2@3s").valid);
  EXPECT_FALSE(m.at("L2@4s").valid);
  EXPECT_TRUE(m.at("L2@full").valid);
  EXPECT_TRUE(m.at("CR@2s").valid);
  EXPECT_FALSE(m.at("CR@3s").valid);
  EXPECT_FALSE(m.at("OR@4s").valid);
  EXPECT_FALSE(m.at("ORda@4s").valid);
  EXPECT_TRUE(std::isnan(m.at("L2@4s").value));
  const MetricMap empty = closed_loop_metrics({}, {});
  EXPECT_FALSE(empty.at("L2@full").valid);
  EXPECT_FALSE(empty.at("CR@full").valid);
  EXPECT_FALSE(empty.at("progress@full").valid);
}

TEST(ClosedLoop, CollisionAndOffroadWithinTheHorizon) {
  std::vector<TickRecord> r = scene(51);
  r[15].collided = true;   // t = 1.5 s
  r[35].offroad_a = true;  // t = 3.5 s
  r[5].offroad_b = true;   // t = 0.5 s, on the boundary of [0, 0.5]
  const MetricMap m = closed_loop_metrics(r, {});
  EXPECT_EQ(m.at("CR@1s").value, 0.0);
  EXPECT_EQ(m.at("CR@2s").value, 1.0);
  EXPECT_EQ(m.at("CR@full").value, 1.0);
  EXPECT_EQ(m.at("OR@3s").value, 0.0);
  EXPECT_EQ(m.at("OR@4s").value, 1.0);
  EXPECT_EQ(m.at("ORda@0.5s").value, 1.0);
  // A scene that ends 1.6 s in, after its collision: CR@4s is known to be 1; OR@4s is unknown.
  r.resize(17);
  r[16].offroad_a = false;
  const MetricMap short_scene = closed_loop_metrics(r, {});
  EXPECT_TRUE(short_scene.at("CR@4s").valid);
  EXPECT_EQ(short_scene.at("CR@4s").value, 1.0);
  EXPECT_FALSE(short_scene.at("OR@4s").valid);
}

TEST(ClosedLoop, ExtrasAndSelection) {
  ClosedLoopExtras x;
  x.progress_m = 42.0;
  x.max_jerk_mps3 = 1.5;
  x.red_light_violations = 1;
  x.near_misses = 2;
  x.collisions = 1;
  const MetricMap m = closed_loop_metrics(scene(5), x);
  EXPECT_EQ(m.at("progress@full").value, 42.0);
  EXPECT_EQ(m.at("max_jerk@full").value, 1.5);
  EXPECT_FALSE(m.at("max_lat_accel@full").valid);  // NaN -> invalid
  EXPECT_FALSE(m.at("min_ttc@full").valid);        // +inf: no conflict -> invalid
  EXPECT_EQ(m.at("red_light@full").value, 1.0);
  EXPECT_EQ(m.at("near_miss@full").value, 2.0);
  EXPECT_EQ(m.at("collisions@full").value, 1.0);
  for (const auto& [key, v] : m) EXPECT_NO_THROW(parse_metric_key(key)) << key;

  const MetricMap only = closed_loop_metrics(scene(5), x, {"CR", "progress"});
  EXPECT_EQ(only.size(), 7u);  // CR at 5 horizons + full, progress@full
  EXPECT_EQ(only.count("L2@full"), 0u);
}

TEST(ClosedLoop, PlannerRecordBecomesSharesOfDecisions) {
  ClosedLoopExtras x;
  x.planner.decisions = 20;
  x.planner.ok = 12;
  x.planner.soft = 4;
  x.planner.stretched = 1;
  x.planner.infeasible = 2;
  x.planner.policy_failures = 1;
  x.planner.longest_brake_s = 0.3;
  const MetricMap m = closed_loop_metrics(scene(5), x);
  EXPECT_DOUBLE_EQ(m.at("planner_ok_share@full").value, 0.6);
  EXPECT_DOUBLE_EQ(m.at("planner_soft_share@full").value, 0.2);
  EXPECT_DOUBLE_EQ(m.at("planner_stretched_share@full").value, 0.05);
  EXPECT_DOUBLE_EQ(m.at("planner_infeasible_share@full").value, 0.1);
  EXPECT_DOUBLE_EQ(m.at("policy_failure_share@full").value, 0.05);
  EXPECT_DOUBLE_EQ(m.at("brake_run_max@full").value, 0.3);
  // Log replay makes no decisions: it has no planner record at all.
  const MetricMap replay = closed_loop_metrics(scene(5), ClosedLoopExtras{});
  for (const char* key : {"planner_ok_share@full", "policy_failure_share@full", "brake_run_max@full"})
    EXPECT_FALSE(replay.at(key).valid) << key;
}

TEST(ClosedLoop, RejectsRecordsOutOfOrder) {
  std::vector<TickRecord> r = scene(5);
  std::swap(r[1], r[2]);
  EXPECT_THROW(closed_loop_metrics(r, {}), Error);
}

TEST(Summary, MeansOverValidValuesAndSharesOfScenes) {
  std::vector<TickRecord> long_hit = scene(51, {1.0, 0.0});
  long_hit[3].collided = true;
  const std::vector<MetricMap> per_scenario = {
      closed_loop_metrics(long_hit, {}),               // L2 1, collision at 0.3 s
      closed_loop_metrics(scene(51), {}),              // L2 0, no collision
      closed_loop_metrics(scene(11, {3.0, 0.0}), {}),  // 1 s long: L2@4s invalid
  };
  const SummaryMap s = summarize(per_scenario);
  EXPECT_EQ(s.at("L2@4s").count, 2u);
  EXPECT_DOUBLE_EQ(s.at("L2@4s").value, 0.5);  // the short scene's 3 m is left out
  EXPECT_EQ(s.at("L2@1s").count, 3u);
  EXPECT_DOUBLE_EQ(s.at("L2@1s").value, (1.0 + 0.0 + 3.0) / 3.0);
  EXPECT_NEAR(s.at("CR@1s").value, 1.0 / 3.0, 1e-12);  // a share of scenes
  EXPECT_DOUBLE_EQ(s.at("CR@4s").value, 0.5);
  EXPECT_FALSE(s.at("min_ttc@full").valid);
  EXPECT_EQ(s.at("min_ttc@full").count, 0u);

  const nlohmann::json j = s;
  EXPECT_EQ(j["L2@4s"]["count"], 2);
  EXPECT_TRUE(j["min_ttc@full"]["value"].is_null());
  const std::map<std::string, double> plain = valid_metric_values(per_scenario[2]);
  EXPECT_EQ(plain.count("L2@4s"), 0u);
  EXPECT_DOUBLE_EQ(plain.at("L2@1s"), 3.0);
  const nlohmann::json one = per_scenario[2];
  EXPECT_FALSE(one["L2@4s"]["valid"].get<bool>());
}

// ---- open loop ------------------------------------------------------------------------------

OpenLoopInput straight_future(Vec2 offset = {0.0, 0.0}) {
  OpenLoopInput in;
  for (int i = 1; i <= 40; ++i) {
    in.truth.push_back({1.0 * i, 0.0});
    in.predicted.push_back(Vec2(1.0 * i, 0.0) + offset);
  }
  return in;
}

TEST(OpenLoop, IdenticalGivesZeroAndOffsetGivesSqrtTwo) {
  const MetricMap same = open_loop_metrics(straight_future());
  OpenLoopInput shifted = straight_future({1.0, 1.0});
  // The logged future ends at x = 40, where the shifted prediction's last point (41, 1) would
  // be sqrt(2) away; an explicit, longer reference polyline keeps ADR/FDR at 1.
  shifted.reference = {{0.0, 0.0}, {50.0, 0.0}};
  const MetricMap off = open_loop_metrics(shifted);
  for (const char* h : {"0.5s", "1s", "2s", "3s", "4s"}) {
    for (const char* name : {"ADE", "FDE"}) {
      const std::string key = std::string(name) + "@" + h;
      EXPECT_DOUBLE_EQ(same.at(key).value, 0.0) << key;
      EXPECT_NEAR(off.at(key).value, 1.41421, 1e-5) << key;
    }
    // Shifted by (1, 1) along a straight line, the distance to the line itself is 1.
    EXPECT_NEAR(off.at(std::string("ADR@") + h).value, 1.0, 1e-12);
    EXPECT_NEAR(off.at(std::string("FDR@") + h).value, 1.0, 1e-12);
  }
  EXPECT_NEAR(off.at("ADE@avg").value, std::sqrt(2.0), 1e-12);
  // Without it, the default reference is the logged future itself.
  EXPECT_NEAR(open_loop_metrics(straight_future({1.0, 1.0})).at("FDR@4s").value, std::sqrt(2.0),
              1e-12);
}

TEST(OpenLoop, HorizonWaypointsAndDistanceToTheReference) {
  // Error grows linearly: waypoint i (at t = 0.1 i) is i cm off to the left.
  OpenLoopInput in = straight_future();
  for (int i = 0; i < 40; ++i) in.predicted[i].y() = 0.01 * (i + 1);
  const MetricMap m = open_loop_metrics(in);
  EXPECT_NEAR(m.at("ADE@0.5s").value, 0.03, 1e-12);  // mean of 1..5 cm
  EXPECT_NEAR(m.at("FDE@0.5s").value, 0.05, 1e-12);
  EXPECT_NEAR(m.at("FDE@4s").value, 0.40, 1e-12);
  EXPECT_NEAR(m.at("ADE@4s").value, 0.205, 1e-12);
  // Predicted 0.5 m late along the same line: large ADE, zero ADR (on the reference polyline).
  OpenLoopInput late = straight_future();
  for (Vec2& p : late.predicted) p.x() -= 0.5;
  const MetricMap l = open_loop_metrics(late);
  EXPECT_NEAR(l.at("FDE@2s").value, 0.5, 1e-12);
  EXPECT_NEAR(l.at("FDR@2s").value, 0.0, 1e-12);
  // Too short a prediction: longer horizons are invalid, and so is the average.
  OpenLoopInput short_in = straight_future();
  short_in.predicted.resize(15);
  const MetricMap s = open_loop_metrics(short_in);
  EXPECT_TRUE(s.at("ADE@1s").valid);
  EXPECT_FALSE(s.at("ADE@2s").valid);
  EXPECT_FALSE(s.at("FDR@4s").valid);
  EXPECT_FALSE(s.at("ADE@avg").valid);
  EXPECT_THROW(open_loop_metrics(in, {"ADE", "L2"}), Error);
}

TEST(Geometry, DistanceToAReferenceIsZeroOnTheReference) {
  const Polyline ref = {{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 20.0}};
  for (const Vec2& p : ref) EXPECT_EQ(distance_to_polyline(p, ref), 0.0);
  EXPECT_EQ(distance_to_polyline({5.0, 0.0}, ref), 0.0);
  EXPECT_NEAR(distance_to_polyline({5.0, 15.0}, ref), 0.0, 1e-12);
  EXPECT_NEAR(distance_to_polyline({5.0, 3.0}, ref), 3.0, 1e-12);
  EXPECT_NEAR(distance_to_polyline({12.0, 5.0}, ref), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(distance_to_polyline({1.0, 1.0}, {})));

  const ReferenceLine line(ref);
  const PolylineProjection p = line.project({12.0, 5.0});
  EXPECT_NEAR(p.arc_length_m, 15.0, 1e-12);
  EXPECT_EQ(p.segment, 1u);
  EXPECT_NEAR(line.length_m(), 20.0 + std::sqrt(200.0), 1e-12);
  // A window around arc 2 m sees only the first leg; (9, 9) is nearest to the second overall.
  EXPECT_NEAR(line.project({9.0, 9.0}).distance_m, 1.0, 1e-12);
  EXPECT_NEAR(line.project_near({9.0, 9.0}, 2.0, 3.0).distance_m, 9.0, 1e-12);
  EXPECT_NEAR(line.project_near({9.0, 9.0}, 12.0, 3.0).distance_m, 1.0, 1e-12);
  EXPECT_THROW(ReferenceLine(Polyline{}), Error);
}

TEST(Comfort, JerkAndLateralAccelerationFromSamples) {
  // x = t^3: jerk 6 everywhere, with uneven steps too.
  std::vector<double> t = {0.0, 0.1, 0.25, 0.3, 0.5, 0.7};
  std::vector<Vec2> p;
  for (double ti : t) p.push_back({ti * ti * ti, 0.0});
  const ComfortStats cubic = comfort_stats(t, p);
  ASSERT_TRUE(cubic.max_jerk.valid);
  EXPECT_NEAR(cubic.max_jerk.value, 6.0, 1e-9);
  EXPECT_NEAR(cubic.max_lat_accel.value, 0.0, 1e-12);
  // A circle of radius 20 m at 10 m/s: lateral acceleration v^2 / r = 5 m/s^2.
  t.clear();
  p.clear();
  for (int i = 0; i < 30; ++i) {
    const double ti = 0.1 * i, a = 10.0 * ti / 20.0;
    t.push_back(ti);
    p.push_back({20.0 * std::sin(a), 20.0 * (1.0 - std::cos(a))});
  }
  const ComfortStats circle = comfort_stats(t, p);
  EXPECT_NEAR(circle.max_lat_accel.value, 5.0, 0.01);
  EXPECT_NEAR(circle.max_jerk.value, 10.0 * 5.0 / 20.0, 0.01);  // |jerk| = v^3 / r^2
  EXPECT_FALSE(comfort_stats({0.0, 0.1, 0.2}, {{0, 0}, {1, 0}, {2, 0}}).max_jerk.valid);
  EXPECT_THROW(comfort_stats({0.0, 0.0}, {{0, 0}, {1, 0}}), Error);
  EXPECT_THROW(comfort_stats({0.0}, {}), Error);
}

}  // namespace
}  // namespace bevsim
