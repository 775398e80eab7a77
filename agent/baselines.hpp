// Baseline policies, with no torch dependency: the floors and yardsticks the GPT agent is
// measured against.
//   expert : log replay of the reference pass (zero error by definition; a sanity check)
//   cv     : constant velocity and heading
//   idm    : follows the ego's route centreline with the Intelligent Driver Model
#pragma once

#include <memory>
#include <string>

#include "sim/world/policy.hpp"

namespace bevsim::agent {

// Replays the reference pass: the waypoints are the logged future in the ego frame, and the
// runner places the ego at the logged poses exactly.
class ExpertReplayPolicy final : public Policy {
 public:
  std::string name() const override { return "expert"; }
  Decision decide(const PolicyInput& input) override;
  bool replays_reference() const override { return true; }
};

// Keeps the current speed and heading for the next 4 s.
class ConstantVelocityPolicy final : public Policy {
 public:
  std::string name() const override { return "cv"; }
  Decision decide(const PolicyInput& input) override;
};

// The logged future of the ego from tick k in the ego frame of tick k: 40 waypoints, the last
// one repeated past the end of the log. Used by the replay policy and the dataset labels.
std::vector<Vec2> logged_future_ego(const std::vector<Frame>& frames, std::size_t k);

}  // namespace bevsim::agent
