// Torch-free: it only uses GptModel's pimpl API (agent/gpt.hpp).
#include "agent/gpt_policy.hpp"

#include <cmath>

#include "agent/dataset.hpp"
#include "sim/io.hpp"

namespace bevsim::agent {

GptPolicy::GptPolicy(const std::string& checkpoint_path, const GptRuntime& runtime)
    : model_(GptModel::load(checkpoint_path, runtime)), checkpoint_hash_(file_hash(checkpoint_path)) {}

void GptPolicy::begin_run(const RoadMap& map) {
  rasterizer_.emplace(map, bev_config_for_size(model_.config().bev_size));
  model_.reset();
  last_ego_.reset();
}

Decision GptPolicy::decide(const PolicyInput& input) {
  Decision decision;
  const Frame& now = input.history->back();
  rasterizer_->full(now, now.ego.pose, bev_);
  std::array<float, kGptMotionDim> motion{};
  if (last_ego_) motion = ego_motion(*last_ego_, now.ego);
  const auto waypoints = model_.decide(bev_.data.data(), last_ego_ ? motion.data() : nullptr);
  last_ego_ = now.ego;
  decision.waypoints_ego.reserve(kGptWaypoints);
  for (int k = 0; k < kGptWaypoints; ++k)
    decision.waypoints_ego.emplace_back(waypoints[2 * k], waypoints[2 * k + 1]);
  decision.valid = true;
  check_decision(decision);  // a NaN out of the model becomes an invalid decision (the ego brakes)
  return decision;
}

}  // namespace bevsim::agent
