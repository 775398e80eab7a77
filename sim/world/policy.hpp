// The Policy interface: given the frame history, decide the ego's next 4 s as 40 waypoints in
// the ego frame of the decision time. Policies live in agent/; the closed-loop runner in sim/
// only sees this interface.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "sim/world/world.hpp"

namespace bevsim {

constexpr int kDecisionSteps = 40;       // waypoints per decision
constexpr double kDecisionDt = 0.1;      // s between waypoints
constexpr double kDecisionHorizon = 4.0; // s

// A policy's output. `waypoints_ego[k]` is the ego centre at t + (k+1)·0.1 s, in the ego frame
// of the decision time (x forward, y left, m). `valid` is false when the policy failed (an
// exception, a NaN); the runner then brakes and counts the event.
struct Decision {
  std::vector<Vec2> waypoints_ego;
  bool valid = false;
  std::string error;  // why it is invalid
};

// Everything a policy may read at decision time. Nothing here holds the future: the reference
// pass reaches only a ReferencePolicy, through decide_on_reference().
struct PolicyInput {
  const std::deque<Frame>* history = nullptr;  // oldest first; back() is now
  const RoadMap* map = nullptr;
  const std::vector<std::string>* ego_route = nullptr;  // edge ids of the ego's route
  long tick = 0;                                        // ticks since t = 0
  double dt = 0.1;                                      // s per tick
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  // Called once at the start of a closed-loop pass.
  virtual void begin_run(const RoadMap& /*map*/) {}
  // The ego's plan for the next 4 s.
  virtual Decision decide(const PolicyInput& input) = 0;
  // True for log replay: the runner places the ego exactly at the reference poses instead of
  // following a planned trajectory, so that replay gives zero error by construction.
  virtual bool replays_reference() const { return false; }
  // The content hash of the model file it decides with (fnv1a_hex of the file), for provenance;
  // empty for a policy without one.
  virtual std::string model_hash() const { return {}; }
};

// A policy that follows the reference pass (SUMO's own drive of the ego): log replay (`expert`)
// and tracking (`track`). These alone see the logged future; the runner hands it to them, and
// their decide() without it is an invalid decision.
class ReferencePolicy : public Policy {
 public:
  Decision decide(const PolicyInput& input) final;
  // `reference`: the reference pass, frame k at tick k (input.tick indexes it).
  virtual Decision decide_on_reference(const PolicyInput& input,
                                       const std::vector<Frame>& reference) = 0;
};

// Checks a decision that crosses the module boundary: 40 finite waypoints. On failure marks it
// invalid with a reason.
void check_decision(Decision& decision);

}  // namespace bevsim
