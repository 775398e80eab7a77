// The closed-loop runner: the event loop that ties SUMO, the policy, the planner and the
// scorer together for one scenario and seed.
//
// Two passes per scenario and seed:
//   1. the reference pass: SUMO drives the ego (expert); it logs the ego's trajectory and the
//      background. Metrics compare against it.
//   2. the closed-loop pass: the same scenario and seed under the chosen policy; the planned
//      trajectory drives the ego through moveToXY. Background traffic is reactive, or replays
//      the reference pass (`background: replay`).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/planner.hpp"
#include "sim/world/policy.hpp"
#include "sim/world/results.hpp"
#include "sim/world/scenario.hpp"
#include "sim/world/world.hpp"

namespace bevsim {

// The planner's limits for an ego of these dynamics: those of its vType, so that whatever SUMO
// lets its own drivers do, the planner accepts (planner::Limits::from_vtype).
planner::Limits limits_for(const VehicleDynamics& ego);

struct RunOptions {
  double duration_s = 0.0;     // s; 0 = the scenario's own duration_s
  int decide_every = 1;        // ticks between policy decisions (the ego follows the latest plan)
  std::size_t history_frames = 64;  // frames of history kept for the policy
  bool gui = false;            // show the closed-loop pass in sumo-gui (libtraci)
  bool keep_paths = false;     // fill ScenarioResult::ego_path / reference_path
  bool record_routes = false;  // fill ReferenceRun::routes (recording)
  // The ego planner's dynamic limits; empty: from the ego's vType (limits_for).
  std::optional<planner::Limits> limits;
  // Overrides every scenario's `background` (e.g. replay for `track` regressions); empty: the
  // scenario's own.
  std::optional<Background> background;
  // Called for every frame of the closed-loop pass (t = 0 included), e.g. to render it.
  std::function<void(const Frame&, const RoadMap&)> on_frame;
};

// The reference pass of a scenario: every frame from t = 0 until the duration ends or the ego
// leaves the network. Also usable on its own (recording, rendering).
struct ReferenceRun {
  std::vector<Frame> frames;
  RoadMap map;
  std::vector<std::string> ego_route;
  // With RunOptions::record_routes: every vehicle's SUMO route (edge ids) as it was when the
  // vehicle was first seen, by vehicle id.
  std::map<std::string, std::vector<std::string>> routes;
};
ReferenceRun run_reference(const Scenario& scenario, int seed, const RunOptions& options,
                           const std::function<void(const Frame&, const RoadMap&)>& on_frame = {});

// Runs both passes and scores the closed-loop one. Never throws for a failure inside the run:
// SUMO errors and the like come back as status "failed" with the error.
ScenarioResult run_scenario(const Scenario& scenario, int seed, Policy& policy, const RunOptions& options);

// Digest of a frame's bytes (every double bit-exact), chained over a run for determinism checks.
std::uint64_t frame_digest(const Frame& frame, std::uint64_t seed_hash = 1469598103934665603ull);

}  // namespace bevsim
