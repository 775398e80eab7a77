// Baseline policies, with no torch dependency: the floors and yardsticks the GPT agent is
// measured against.
//   expert : log replay of the reference pass (zero error by definition; a sanity check)
//   track  : the reference pass's next 4 s as waypoints, through the planner and moveToXY like
//            any other policy: the standing check that planner and control reproduce the expert
//   cv     : constant velocity and heading
//   idm    : follows the ego's route centreline with the Intelligent Driver Model
#pragma once

#include <memory>
#include <string>

#include "sim/world/policy.hpp"

namespace bevsim::agent {

// Replays the reference pass: the waypoints are the logged future in the ego frame, and the
// runner places the ego at the logged poses exactly.
class ExpertReplayPolicy final : public ReferencePolicy {
 public:
  std::string name() const override { return "expert"; }
  Decision decide_on_reference(const PolicyInput& input,
                               const std::vector<Frame>& reference) override;
  bool replays_reference() const override { return true; }
};

// Tracks the reference pass: at tick k the waypoints are the logged ego centres of ticks
// m+1 .. m+40 (past the end of the log, straight on at the log's last velocity), written in the
// ego frame of the ego as it is now in the closed loop. It tests the planner and the control
// path, not a driver: with `background: replay` it must reproduce the expert.
// m is the reference tick that the ego is at: k while it keeps to the reference's timetable
// (within 2 m of the reference's position at k). When it has fallen behind (after a braking
// fallback), m is the reference tick, between the last one matched and k, nearest to the ego
// along the reference's heading, and the waypoints follow the reference's path from there at
// the reference's speeds, reached from the ego's own speed at 1.5 m/s^2 at most. Without that
// it would be asked to jump to where the reference is at k, a plan that no planner can meet,
// and it would never start again. An ego off the reference's path joins it smoothly, and where
// the reference slides sideways while (nearly) standing, which SUMO's continuous lane change
// does and no car can, the ego stops where the reference stopped and changes lanes by driving
// once the reference drives on (agent/baselines.cpp, catch_up_path).
class TrackPolicy final : public ReferencePolicy {
 public:
  std::string name() const override { return "track"; }
  Decision decide_on_reference(const PolicyInput& input,
                               const std::vector<Frame>& reference) override;
  // The reference tick matched at the last decision (m above).
  std::size_t matched_tick() const { return matched_; }

 private:
  std::size_t matched_ = 0;
};

// Keeps the current speed and heading for the next 4 s.
class ConstantVelocityPolicy final : public Policy {
 public:
  std::string name() const override { return "cv"; }
  Decision decide(const PolicyInput& input) override;
};

// The logged future of the ego from tick k in the ego frame of the logged ego at tick k: 40
// waypoints, the last one repeated past the end of the log. Used by the replay policy and the
// dataset labels.
std::vector<Vec2> logged_future_ego(const std::vector<Frame>& frames, std::size_t k);

}  // namespace bevsim::agent
