// The BEV rasterizer end to end on a real SUMO scenario (scenarios/intersection): the ego sits
// on drivable road, signals reach ch2, the channel split holds frame after frame, and the tiled
// static layer stays within its documented tolerance of the polygons'.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "sim/bev/rasterizer.hpp"
#include "sim/world/scenario.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace bevsim {
namespace {

TEST(BevScenario, IntersectionExpertRun) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const Scenario scenario =
      load_scenario(std::string(BEVSIM_SOURCE_DIR) + "/scenarios/intersection/intersection.yaml");
  SumoWorld world(scenario, scenario.seed);
  BevRasterizer r(world.road_map());
  BevConfig reference_config;
  reference_config.env_source = BevEnvSource::polygons;
  BevRasterizer reference(world.road_map(), reference_config);
  const int n = r.config().width_px * r.config().height_px;
  int frames = 0, with_signals = 0, with_actors = 0;
  long pixels = 0, equal = 0;
  for (int tick = 0; tick < 200 && world.ego_present(); ++tick) {
    if (tick > 0) world.step();
    if (tick % 10 != 0 || !world.ego_present()) continue;
    const Frame frame = world.frame();
    const Bev env = r.env(frame.ego.pose);
    const Bev dyn = r.dyn(frame);
    const Bev full = r.full(frame);
    ++frames;
    // SUMO keeps the ego on a lane: the pixel under its centre is road (drivable, a lane
    // boundary or a crosswalk), and it carries the ego intensity in ch1.
    EXPECT_GE(env.at(Bev::kRoad, 112, 56), 0.4f) << "t=" << frame.t;
    EXPECT_EQ(dyn.at(Bev::kActors, 112, 56), 0.5f) << "t=" << frame.t;
    std::vector<float> sum(full.data.size());
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = env.data[i] + dyn.data[i];
    ASSERT_EQ(std::memcmp(sum.data(), full.data.data(), sum.size() * sizeof(float)), 0);
    EXPECT_EQ(r.last_stats().signals_skipped, 0) << "a signal names a lane the map lacks";
    // The tiles' static layer against the polygons' (the tolerance of rasterizer.hpp, "Tiles").
    const Bev exact = reference.env(frame.ego.pose);
    int frame_equal = 0;
    for (int i = 0; i < n; ++i) {
      const float a = env.channel(Bev::kRoad)[i], b = exact.channel(Bev::kRoad)[i];
      frame_equal += a == b;
      ASSERT_LE(std::abs(a - b), 0.8f + 1e-6f) << "t=" << frame.t << " pixel " << i;
    }
    EXPECT_GE(frame_equal, 0.80 * n) << "t=" << frame.t;
    pixels += n;
    equal += frame_equal;
    with_signals += std::any_of(dyn.channel(2), dyn.channel(2) + n, [](float x) { return x > 0; });
    with_actors += r.last_stats().actors_drawn > 1;
  }
  EXPECT_GE(frames, 10);
  EXPECT_GE(equal, 0.86 * pixels);
  EXPECT_GT(with_signals, 0);
  EXPECT_GT(with_actors, 0);
}

}  // namespace
}  // namespace bevsim
