#include "sim/world/policy.hpp"

#include <cmath>

namespace bevsim {

Decision ReferencePolicy::decide(const PolicyInput& /*input*/) {
  Decision d;
  d.error = name() + " follows the reference pass and needs it (decide_on_reference)";
  return d;
}

void check_decision(Decision& decision) {
  if (!decision.valid) return;
  if (decision.waypoints_ego.size() != static_cast<std::size_t>(kDecisionSteps)) {
    decision.valid = false;
    decision.error = "expected " + std::to_string(kDecisionSteps) + " waypoints, got " +
                     std::to_string(decision.waypoints_ego.size());
    return;
  }
  for (std::size_t k = 0; k < decision.waypoints_ego.size(); ++k) {
    const Vec2& w = decision.waypoints_ego[k];
    if (!std::isfinite(w.x()) || !std::isfinite(w.y())) {
      decision.valid = false;
      decision.error = "waypoint " + std::to_string(k) + " is not finite";
      return;
    }
  }
}

}  // namespace bevsim
