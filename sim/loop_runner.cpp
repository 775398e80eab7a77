// The closed-loop runner. Each pass is driven by the event loop (sim/events.hpp): at every tick
// the loop runs, in this order, decide (every N ticks) -> plan -> tick (apply the ego control
// and step SUMO, snapshot the frame) -> score -> record, then schedules the next tick.
#include "sim/loop.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>

#include "sim/error.hpp"
#include "sim/events.hpp"
#include "sim/sumo_world.hpp"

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
      : scenario_(scenario), policy_(policy), options_(options), reference_(reference), result_(result),
        world_(scenario, seed, make_sumo_options(options)) {}

  void run() {
    policy_.begin_run(world_.road_map());
    ego_route_ = world_.ego_route();
    // The closed-loop pass lasts as long as the reference pass did.
    last_tick_ = static_cast<long>(reference_.frames.size()) - 1;
    dt_us_ = to_us(scenario_.step_length_s);
    schedule_tick(0);
    loop_.run();
    result_.ticks = static_cast<long>(frames_seen_) - 1;
    result_.frames_hash = hex(digest_);
  }

 private:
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
    history_.push_back(frame);
    while (history_.size() > options_.history_frames) history_.pop_front();
    record(frame);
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
    input.reference = &reference_.frames;
    input.tick = k;
    input.dt = scenario_.step_length_s;
    Decision decision;
    try {
      decision = policy_.decide(input);
      check_decision(decision);
    } catch (const std::exception& e) {
      decision.valid = false;
      decision.error = e.what();
    }
    if (!decision.valid) {
      ++result_.counters["policy_failures"];
      result_.events.push_back({"policy_failure", history_.back().t, "", decision.error,
                                history_.back().ego.pose.x, history_.back().ego.pose.y});
      plan_braking(k);
      return;
    }
    plan_from_decision(k, decision);
  }

  // Until the planner is wired in, a decision's waypoints are followed as a polyline in time.
  void plan_from_decision(long k, const Decision& decision) {
    const Pose ego = history_.back().ego.pose;
    plan_start_tick_ = k;
    planned_.clear();
    planned_.push_back(ego);
    for (const Vec2& w : decision.waypoints_ego) {
      const Vec2 p = world_from_body(ego, w);
      const Vec2 d = p - planned_.back().position();
      const double yaw = d.norm() > 1e-3 ? std::atan2(d.y(), d.x()) : planned_.back().yaw;
      planned_.push_back({p.x(), p.y(), yaw});
    }
  }

  // Brakes along the current heading within the comfort deceleration.
  void plan_braking(long k) {
    const Actor& ego = history_.back().ego;
    constexpr double kBrakeDecel = 4.0;  // m/s^2
    plan_start_tick_ = k;
    planned_.clear();
    planned_.push_back(ego.pose);
    double v = ego.speed, s = 0.0;
    for (int i = 1; i <= kDecisionSteps; ++i) {
      const double dt = scenario_.step_length_s;
      const double v_next = std::max(0.0, v - kBrakeDecel * dt);
      s += 0.5 * (v + v_next) * dt;
      v = v_next;
      const Vec2 p = ego.pose.position() + s * ego.pose.heading();
      planned_.push_back({p.x(), p.y(), ego.pose.yaw});
    }
  }

  void apply_ego_control(long k) {
    if (policy_.replays_reference()) {
      if (k < static_cast<long>(reference_.frames.size())) world_.place_ego(reference_.frames[k].ego.pose);
      return;
    }
    if (planned_.empty()) plan_braking(k - 1);
    const long index = std::min<long>(k - plan_start_tick_, static_cast<long>(planned_.size()) - 1);
    world_.place_ego(planned_[static_cast<std::size_t>(index)]);
  }

  void replay_background(long k) {
    if (k >= static_cast<long>(reference_.frames.size())) return;
    for (const Actor& a : reference_.frames[static_cast<std::size_t>(k)].actors)
      if (a.kind == ActorKind::vehicle) world_.place_actor(a.id, a.pose);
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
  const RunOptions& options_;
  const ReferenceRun& reference_;
  ScenarioResult& result_;
  SumoWorld world_;
  EventLoop loop_;
  std::deque<Frame> history_;
  std::vector<std::string> ego_route_;
  std::vector<Pose> planned_;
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
    ClosedLoopPass pass(scenario, seed, policy, options, reference, result);
    pass.run();
  } catch (const std::exception& e) {
    result.status = "failed";
    result.error = e.what();
  }
  return result;
}

}  // namespace bevsim
