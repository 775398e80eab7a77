// The GPT policy (`--policy gpt:model.pt`): BEV of the current frame -> the GPT agent (with its
// KV cache) -> 40 waypoints. The runner then plans a min-jerk trajectory through them.
//
// The model is fed one step per decision, so it expects decisions every tick (0.1 s), as it was
// trained; the action token of the previous step is the ego motion executed since then (its
// pose now in the ego frame of the previous decision, and its speed now).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "agent/gpt.hpp"
#include "sim/bev/rasterizer.hpp"
#include "sim/world/policy.hpp"

namespace bevsim::agent {

class GptPolicy final : public Policy {
 public:
  // Loads the checkpoint; throws bevsim::Error naming the file for a missing or bad one.
  explicit GptPolicy(const std::string& checkpoint_path, const GptRuntime& runtime = {});
  std::string name() const override { return "gpt"; }
  void begin_run(const RoadMap& map) override;
  Decision decide(const PolicyInput& input) override;

  const GptConfig& config() const { return model_.config(); }
  const std::string& checkpoint_hash() const { return checkpoint_hash_; }

 private:
  GptModel model_;
  std::string checkpoint_hash_;
  std::optional<BevRasterizer> rasterizer_;
  Bev bev_;
  std::optional<Actor> last_ego_;  // the ego at the previous decision
};

}  // namespace bevsim::agent
