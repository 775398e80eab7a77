// The closed-loop runner. Each pass is driven by the event loop (sim/world/events.hpp): at every tick
// the loop runs, in this order, decide (every N ticks) -> plan -> tick (apply the ego control
// and step SUMO, snapshot the frame) -> score -> record, then schedules the next tick.
#include "sim/loop/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>

#include "planner/planner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/events.hpp"
#include "sim/score/metrics.hpp"
#include "sim/score/scorer.hpp"
#include "sim/sumo/sumo_world.hpp"
#include "sim/world/route.hpp"

namespace bevsim {

namespace {

std::uint64_t mix_bytes(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}
std::uint64_t mix_double(std::uint64_t h, double v) { return mix_bytes(h, &v, sizeof v); }
std::uint64_t mix_actor(std::uint64_t h, const Actor& a) {
  h = mix_bytes(h, a.id.data(), a.id.size());
  for (double v : {a.pose.x, a.pose.y, a.pose.yaw, a.length, a.width, a.speed, a.accel}) h = mix_double(h, v);
  return mix_bytes(h, &a.kind, sizeof a.kind);
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

double duration_of(const Scenario& scenario, const RunOptions& options) {
  return options.duration_s > 0.0 ? options.duration_s : scenario.duration_s;
}

long tick_count(const Scenario& scenario, const RunOptions& options) {
  return static_cast<long>(std::llround(duration_of(scenario, options) / scenario.step_length_s));
}

}  // namespace

planner::Limits limits_for(const VehicleDynamics& ego) {
  return planner::Limits::from_vtype(ego.accel, ego.decel, ego.emergency_decel, ego.length,
                                     ego.max_speed, ego.sigma);
}

std::uint64_t frame_digest(const Frame& frame, std::uint64_t h) {
  h = mix_double(h, frame.t);
  h = mix_actor(h, frame.ego);
  for (const Actor& a : frame.actors) h = mix_actor(h, a);
  for (const SignalState& s : frame.signals) {
    h = mix_bytes(h, s.lane_id.data(), s.lane_id.size());
    h = mix_bytes(h, &s.color, sizeof s.color);
  }
  return h;
}

ReferenceRun run_reference(const Scenario& scenario, int seed, const RunOptions& options,
                           const std::function<void(const Frame&, const RoadMap&)>& on_frame) {
  SumoOptions sumo;
  sumo.ego_mode = EgoMode::expert;
  SumoWorld world(scenario, seed, sumo);
  ReferenceRun run;
  run.map = world.road_map();
  run.ego_route = world.ego_route();
  const long ticks = tick_count(scenario, options);
  const SimTimeUs dt_us = to_us(scenario.step_length_s);

  EventLoop loop;
  std::function<void(long)> schedule_tick;
  auto record = [&] {
    run.frames.push_back(world.frame());
    if (options.record_routes) {
      auto note_route = [&](const Actor& a) {
        if (a.kind == ActorKind::vehicle && !run.routes.count(a.id)) run.routes.emplace(a.id, world.vehicle_route(a.id));
      };
      note_route(run.frames.back().ego);
      for (const Actor& a : run.frames.back().actors) note_route(a);
    }
    if (on_frame) on_frame(run.frames.back(), run.map);
  };
  schedule_tick = [&](long k) {
    loop.schedule(dt_us * k, EventKind::tick, [&, k] {
      if (k > 0) world.step();
      if (!world.ego_present()) {
        loop.stop();
        return;
      }
      loop.schedule(dt_us * k, EventKind::record, record);
      if (k < ticks) schedule_tick(k + 1);
    });
  };
  schedule_tick(0);
  loop.run();
  return run;
}

namespace {

// One closed-loop pass: the state that the events of the loop share.
class ClosedLoopPass {
 public:
  ClosedLoopPass(const Scenario& scenario, int seed, Policy& policy, const RunOptions& options,
                 const ReferenceRun& reference, ScenarioResult& result)
      : scenario_(scenario), policy_(policy), reference_policy_(dynamic_cast<ReferencePolicy*>(&policy)),
        options_(options), reference_(reference), result_(result),
        world_(scenario, seed, make_sumo_options(options)),
        scorer_(world_.road_map(), reference_polyline(reference)),
        limits_(options.limits ? *options.limits : limits_for(world_.ego_dynamics())) {
    if (const std::string why = limits_.validate(); !why.empty())
      throw Error("scenario " + scenario.name + ": the ego's planner " + why);
    request_.dt_s = kDecisionDt;
    request_.limits = limits_;
  }

  void run() {
    policy_.begin_run(world_.road_map());
    ego_route_ = world_.ego_route();
    // Progress is measured along the ego's route, from where it starts.
    const RoutePath route = build_route_path(world_.road_map(), ego_route_, reference_.frames.front().ego.pose);
    if (route.points.size() >= 2) scorer_.set_route(route.points);
    // The closed-loop pass lasts as long as the reference pass did.
    last_tick_ = static_cast<long>(reference_.frames.size()) - 1;
    dt_us_ = to_us(scenario_.step_length_s);
    schedule_tick(0);
    loop_.run();
    result_.ticks = static_cast<long>(frames_seen_) - 1;
    result_.frames_hash = hex(digest_);
    finish_scoring();
  }

 private:
  static Polyline reference_polyline(const ReferenceRun& reference) {
    Polyline line;
    for (const Frame& f : reference.frames) {
      if (!line.empty() && (f.ego.pose.position() - line.back()).norm() < 1e-6) continue;
      line.push_back(f.ego.pose.position());
    }
    if (line.size() == 1) line.push_back(line.back() + Vec2(1e-3, 0.0));  // a stopped reference
    return line;
  }

  static SumoOptions make_sumo_options(const RunOptions& options) {
    SumoOptions sumo;
    sumo.ego_mode = EgoMode::external;
    sumo.gui = options.gui;
    return sumo;
  }

  void schedule_tick(long k) {
    const SimTimeUs t = dt_us_ * k;
    loop_.schedule(t, EventKind::tick, [this, k] { tick(k); });
  }

  // Steps the world to tick k (k = 0 is the start), snapshots it, and schedules what follows.
  void tick(long k) {
    if (k > 0) {
      apply_ego_control(k);
      if (scenario_.background == Background::replay) replay_background(k);
      world_.step();
    }
    if (!world_.ego_present()) {
      loop_.stop();
      return;
    }
    Frame frame = world_.frame();
    if (k > 0) report_driven_motion(k, frame.ego);
    history_.push_back(frame);
    while (history_.size() > options_.history_frames) history_.pop_front();
    record(frame);
    loop_.schedule(dt_us_ * k, EventKind::score, [this, k] { score(k, history_.back()); });
    if (k >= last_tick_) return;
    const SimTimeUs t = dt_us_ * k;
    if (k % options_.decide_every == 0) loop_.schedule(t, EventKind::decide, [this, k] { decide(k); });
    schedule_tick(k + 1);
  }

  void decide(long k) {
    if (policy_.replays_reference()) return;  // the ego is placed at the logged pose directly
    PolicyInput input;
    input.history = &history_;
    input.map = &world_.road_map();
    input.ego_route = &ego_route_;
    input.tick = k;
    input.dt = scenario_.step_length_s;
    Decision decision;
    try {
      // Only a ReferencePolicy sees the reference pass (the logged future).
      if (reference_policy_)
        decision = reference_policy_->decide_on_reference(input, reference_.frames);
      else
        decision = policy_.decide(input);
      check_decision(decision);
    } catch (const std::exception& e) {
      decision.valid = false;
      decision.error = e.what();
    }
    ++planner_record_.decisions;
    if (!decision.valid) {
      ++result_.counters["policy_failures"];
      ++planner_record_.policy_failures;
      result_.events.push_back({"policy_failure", history_.back().t, "", decision.error,
                                history_.back().ego.pose.x, history_.back().ego.pose.y});
      plan_braking(k);
      count_braking(true);
      return;
    }
    count_braking(plan_from_decision(k, decision));
  }

  // The planner's record: the current run of consecutive braking decisions and the longest.
  void count_braking(bool braking) {
    brake_run_ = braking ? brake_run_ + 1 : 0;
    const double run_s = brake_run_ * options_.decide_every * scenario_.step_length_s;
    planner_record_.longest_brake_s = std::max(planner_record_.longest_brake_s, run_s);
  }

  // The ego's state at decision tick k: from the plan it is following (so that consecutive plans
  // join with continuous velocity and acceleration), else from the frame.
  void ego_state(long k, Eigen::Vector2d& p, Eigen::Vector2d& v, Eigen::Vector2d& a, double& theta) const {
    const Actor& ego = history_.back().ego;
    p = ego.pose.position();
    theta = ego.pose.yaw;
    if (!trajectory_.empty()) {
      const double elapsed = static_cast<double>(k - plan_start_tick_) * scenario_.step_length_s;
      const planner::FlatState state = trajectory_.evaluate(elapsed);
      v = trajectory_.derivative(1, elapsed);
      a = trajectory_.derivative(2, elapsed);
      theta = state.theta;
      return;
    }
    v = ego.speed * ego.pose.heading();
    a = ego.accel * ego.pose.heading();
  }

  // Turns the policy's waypoints (ego frame) into a feasible min-jerk trajectory (world frame).
  // Returns true when the ego brakes instead (the planner's fallback or an invalid request).
  bool plan_from_decision(long k, const Decision& decision) {
    const Pose ego = history_.back().ego.pose;
    planner::PlanRequest& request = request_;
    double theta = 0.0;
    Eigen::Vector2d a0;
    ego_state(k, request.p0, request.v0, a0, theta);
    request.a0 = a0;  // fixed, so that consecutive plans join with continuous acceleration
    request.theta0 = theta;
    request.waypoints.clear();
    for (const Vec2& w : decision.waypoints_ego) request.waypoints.push_back(world_from_body(ego, w));
    planner::PlanResult plan = planner_.plan(request);
    if (!plan.valid()) {
      ++result_.counters["planner_failures"];
      ++planner_record_.policy_failures;
      result_.events.push_back({"planner_failure", history_.back().t, "", plan.error, ego.x, ego.y});
      plan_braking(k);
      return true;
    }
    switch (plan.status) {
      case planner::PlanStatus::ok: ++planner_record_.ok; break;
      case planner::PlanStatus::soft: ++planner_record_.soft; break;
      case planner::PlanStatus::stretched: ++planner_record_.stretched; break;
      case planner::PlanStatus::infeasible: ++planner_record_.infeasible; break;
      case planner::PlanStatus::invalid_input: break;  // handled above
    }
    if (plan.status != planner::PlanStatus::ok) {
      ++result_.counters[std::string("planner_") + to_string(plan.status)];
      // Why it left the exact rung: the bounds that the hard-waypoint solution broke.
      for (const auto& bound : plan.hard_knots.broken(limits_))
        ++result_.counters[std::string("planner_not_ok_") + bound.name];
    }
    if (plan.status == planner::PlanStatus::infeasible)
      result_.events.push_back({"planner_fallback", history_.back().t, "",
                                "infeasible (" + plan.hard_knots.violations(limits_) + "): braking", ego.x, ego.y});
    trajectory_ = std::move(plan.trajectory);
    plan_start_tick_ = k;
    return plan.status == planner::PlanStatus::infeasible;
  }

  // Brakes along the current heading at the vType's decel (after a policy or planner failure).
  void plan_braking(long k) {
    Eigen::Vector2d p, v, a;
    double theta = 0.0;
    ego_state(k, p, v, a, theta);
    trajectory_ = planner::braking_trajectory(p, v, limits_.decel, kDecisionHorizon, theta, limits_.wheelbase);
    plan_start_tick_ = k;
  }

  void apply_ego_control(long k) {
    if (policy_.replays_reference()) {
      if (k < static_cast<long>(reference_.frames.size())) world_.place_ego(reference_.frames[k].ego.pose);
      return;
    }
    if (trajectory_.empty()) plan_braking(k - 1);
    const double elapsed = static_cast<double>(k - plan_start_tick_) * scenario_.step_length_s;
    placed_ = trajectory_.evaluate(elapsed);
    world_.place_ego({placed_.x, placed_.y, placed_.theta});
  }

  // The ego's speed and acceleration in the frame of tick k are those it was driven with (the
  // trajectory's, or the reference's when it replays it), not SUMO's: SUMO reports a placed
  // vehicle's speed from its own lane positions, which on a junction's lanes lags the motion by
  // up to 3 m/s for several ticks (measured on generated grids), and a policy that starts its
  // plan from that speed asks for a jump that no car makes.
  void report_driven_motion(long k, Actor& ego) const {
    if (!policy_.replays_reference()) {
      ego.speed = placed_.v;
      ego.accel = placed_.a;
    } else if (k < static_cast<long>(reference_.frames.size())) {
      ego.speed = reference_.frames[static_cast<std::size_t>(k)].ego.speed;
      ego.accel = reference_.frames[static_cast<std::size_t>(k)].ego.accel;
    }
  }

  // Scores the frame of tick k against the reference pass.
  void score(long k, const Frame& frame) {
    const TickScore tick = scorer_.score(frame);
    TickRecord record;
    record.t_s = frame.t;
    record.executed = frame.ego.pose;
    record.has_logged = k < static_cast<long>(reference_.frames.size());
    if (record.has_logged) record.logged = reference_.frames[static_cast<std::size_t>(k)].ego.pose;
    record.collided = tick.collided;
    record.offroad_a = tick.offroad_reference;
    record.offroad_b = tick.offroad_drivable;
    records_.push_back(record);
  }

  void finish_scoring() {
    ScenarioScore total = scorer_.finish();
    total.extras.planner = planner_record_;
    result_.metrics = valid_metric_values(closed_loop_metrics(records_, total.extras));
    result_.checks = evaluate_checks(scenario_.checks, result_.metrics);
    for (const CollisionEvent& c : total.collisions)
      result_.events.push_back({"collision", c.t_s, c.actor_id, to_string(c.type), c.ego_pose.x, c.ego_pose.y});
    for (const RedLightEvent& r : total.red_lights)
      result_.events.push_back({"red_light", r.t_s, "", r.lane_id, r.position.x(), r.position.y()});
    std::stable_sort(result_.events.begin(), result_.events.end(),
                     [](const RunEvent& a, const RunEvent& b) { return a.t < b.t; });
  }

  // `background: replay`: every actor of reference frame k is placed where it was, and nothing
  // else stays (sim/sumo/sumo_world.hpp). An actor that the reference had at k - 1 too but SUMO
  // lacks is counted (replay_missing_actors): the replay is then not exact. (One that departs
  // at k is not there yet before the step that inserts it, in either pass.)
  void replay_background(long k) {
    if (k >= static_cast<long>(reference_.frames.size())) return;
    const auto& frames = reference_.frames;
    const std::vector<std::string> missing = world_.replay_background(frames[static_cast<std::size_t>(k)].actors);
    for (const std::string& id : missing) {
      const auto& before = frames[static_cast<std::size_t>(k - 1)].actors;
      if (std::any_of(before.begin(), before.end(), [&](const Actor& a) { return a.id == id; }))
        ++result_.counters["replay_missing_actors"];
    }
  }

  void record(const Frame& frame) {
    digest_ = frame_digest(frame, digest_);
    if (frames_seen_ > 0) result_.ego_distance_m += (frame.ego.pose.position() - last_ego_.position()).norm();
    last_ego_ = frame.ego.pose;
    ++frames_seen_;
    if (options_.keep_paths) result_.ego_path.emplace_back(frame.ego.pose.x, frame.ego.pose.y);
    if (options_.on_frame) options_.on_frame(frame, world_.road_map());
  }

  const Scenario& scenario_;
  Policy& policy_;
  ReferencePolicy* const reference_policy_;  // policy_, when it follows the reference, else null
  const RunOptions& options_;
  const ReferenceRun& reference_;
  ScenarioResult& result_;
  SumoWorld world_;
  Scorer scorer_;
  const planner::Limits limits_;
  planner::Planner planner_;
  planner::PlanRequest request_;  // reused by every decision: its limits and fallbacks are set once
  planner::Trajectory trajectory_;
  planner::FlatState placed_;  // the state the ego was last placed at (apply_ego_control)
  PlannerRecord planner_record_;
  long brake_run_ = 0;  // consecutive decisions so far that ended in braking
  std::vector<TickRecord> records_;
  EventLoop loop_;
  std::deque<Frame> history_;
  std::vector<std::string> ego_route_;
  long plan_start_tick_ = 0;
  long last_tick_ = 0;
  SimTimeUs dt_us_ = 100000;
  std::uint64_t digest_ = 1469598103934665603ull;
  std::size_t frames_seen_ = 0;
  Pose last_ego_;
};

}  // namespace

ScenarioResult run_scenario(const Scenario& scenario, int seed, Policy& policy, const RunOptions& options) {
  ScenarioResult result;
  result.name = scenario.name;
  result.seed = seed;
  result.policy = policy.name();
  try {
    const ReferenceRun reference = run_reference(scenario, seed, options);
    if (options.keep_paths)
      for (const Frame& f : reference.frames) result.reference_path.emplace_back(f.ego.pose.x, f.ego.pose.y);
    Scenario closed_loop = scenario;
    if (options.background) closed_loop.background = *options.background;
    ClosedLoopPass pass(closed_loop, seed, policy, options, reference, result);
    pass.run();
    // Results refuse an ok scenario without a tick (sim/world/results.cpp): nothing was scored.
    if (result.ticks == 0)
      throw Error("scenario " + scenario.name + ": the ego left the network at its first tick, so there is "
                  "nothing to score (does its route end where it starts?)");
  } catch (const std::exception& e) {
    result.status = "failed";
    result.error = e.what();
  }
  return result;
}

}  // namespace bevsim
