// The paper preset builds and runs a forward pass (about 1.3e9 parameters, ~5 GB of weights).
// Its own executable so that the quick tiny tests never pay for it. The context is the paper's
// K = 60, but the pass runs over 2 steps only: the weights, not the activations, are the cost.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/gpt.hpp"

namespace bevsim::agent {
namespace {

TEST(GptModel, PaperPresetForwardShapes) {
  const GptConfig c = GptConfig::preset("paper");
  GptModel model = GptModel::create(c);
  EXPECT_GT(model.parameter_count(), 1'200'000'000);
  const int T = 2;
  std::vector<float> bev(c.bev_floats() * T, 0.25f),
      motion = {1.0f, 0.0f, 0.0f, 10.0f, 1.1f, 0.0f, 0.01f, 11.0f};
  const GptOutputs out = model.forward(bev.data(), motion.data(), T);
  EXPECT_EQ(out.waypoints.size(), static_cast<std::size_t>(2 * kGptWaypoints * T));
  EXPECT_EQ(out.next_dyn.size(), c.dyn_floats() * T);
  for (float v : out.waypoints) ASSERT_TRUE(std::isfinite(v));
  const auto plan = model.decide(bev.data(), nullptr);
  EXPECT_NEAR(plan[0], out.waypoints[0], 1e-3);
}

}  // namespace
}  // namespace bevsim::agent
