// The model's input (agent/model_input.hpp) on a real SUMO run: the route channel covers the
// ego's own lane all along its route, lies on the road, drops the edges the ego has passed, and
// is empty for a model or a run without a route; a dataset sample carries it as channel 3.
#include <gtest/gtest.h>

#include <cstdlib>

#include "agent/model_input.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim::agent {
namespace {

constexpr int kPx = 224;
constexpr std::size_t kPlane = static_cast<std::size_t>(kPx) * kPx;

// Pixel (u, v) of a world point in the raster of an ego at `ego` (DESIGN.md's convention).
bool pixel_of(const Pose& ego, const Vec2& p, int& u, int& v) {
  const Pose local = body_from_world(ego, Pose{p.x(), p.y(), 0.0});
  u = static_cast<int>(std::lround(0.25 * kPx + local.x / 0.5));
  v = static_cast<int>(std::lround(0.5 * kPx - local.y / 0.5));
  return u >= 0 && u < kPx && v >= 0 && v < kPx;
}

const ReferenceRun& grid3_run() {
  static const ReferenceRun run = [] {
    setenv("SUMO_HOME", "/usr/share/sumo", 0);
    const Scenario s = load_scenario(std::string(BEVSIM_SOURCE_DIR) + "/scenarios/grid3/grid3.yaml");
    return run_reference(s, s.seed, RunOptions{});
  }();
  return run;
}

TEST(RouteChannel, CoversTheEgosLaneLiesOnTheRoadAndDropsPassedEdges) {
  const ReferenceRun& run = grid3_run();
  ASSERT_GE(run.ego_route.size(), 3u);
  ASSERT_GE(run.frames.size(), 200u);
  BevRasterizer raster(run.map);
  const RouteChannel route(run.map, run.ego_route);
  ASSERT_FALSE(route.empty());
  std::vector<float> input(4 * kPlane);
  std::size_t step = 0, last_step = 0;
  int frames = 0, passed_checks = 0;
  for (std::size_t i = 0; i < run.frames.size(); i += 5) {
    const Frame& frame = run.frames[i];
    draw_model_input(raster, route, step, frame, 4, input.data());
    const float* road = input.data();
    const float* channel = input.data() + 3 * kPlane;
    ++frames;
    EXPECT_GE(step, last_step) << "t=" << frame.t;  // the step never goes back
    last_step = step;
    // The expert drives its route: the pixel under the ego is on it, at full intensity.
    EXPECT_EQ(channel[112 * kPx + 56], 1.0f) << "t=" << frame.t << " step " << step;
    // The route is road: every pixel fully inside it is drivable in ch0.
    std::size_t inside = 0, off_road = 0;
    for (std::size_t p = 0; p < kPlane; ++p)
      if (channel[p] == 1.0f) {
        ++inside;
        if (road[p] < 0.4f) ++off_road;
      }
    EXPECT_GT(inside, 500u) << "t=" << frame.t;
    EXPECT_LE(off_road, inside / 100) << "t=" << frame.t;
    // Once past the first edge, its lanes are gone: the first edge's end, where it is in view
    // and 10 m or more from the ego, reads 0.
    if (step >= 1) {
      for (const Lane& lane : run.map.lanes) {
        if (lane.edge_id != run.ego_route.front() || lane.centreline.empty()) continue;
        const Vec2 end = lane.centreline.back();
        int u, v;
        if ((end - frame.ego.pose.position()).norm() < 10.0 || !pixel_of(frame.ego.pose, end, u, v)) continue;
        EXPECT_EQ(channel[v * kPx + u], 0.0f) << "t=" << frame.t << " lane " << lane.id;
        ++passed_checks;
      }
    }
  }
  EXPECT_GE(last_step, 2u) << "the ego should pass two junctions of its route in 30 s";
  EXPECT_GT(passed_checks, 0) << "no frame looked back at the first edge";
  EXPECT_GT(frames, 40);
}

TEST(RouteChannel, IsZeroWithoutARouteAndThreeChannelInputsHaveNone) {
  const ReferenceRun& run = grid3_run();
  BevRasterizer raster(run.map);
  const RouteChannel none;
  std::vector<float> input(4 * kPlane, 0.5f);
  std::size_t step = 0;
  draw_model_input(raster, none, step, run.frames[10], 4, input.data());
  for (std::size_t p = 3 * kPlane; p < 4 * kPlane; ++p) ASSERT_EQ(input[p], 0.0f);
  // Three channels: the BEV alone, bit for bit, and nothing written after it.
  std::vector<float> three(4 * kPlane, 0.5f);
  draw_model_input(raster, RouteChannel(run.map, run.ego_route), step, run.frames[10], 3, three.data());
  const Bev full = raster.full(run.frames[10]);
  for (std::size_t p = 0; p < 3 * kPlane; ++p) ASSERT_EQ(three[p], full.data[p]);
  EXPECT_EQ(three[3 * kPlane], 0.5f);
  EXPECT_THROW(draw_model_input(raster, none, step, run.frames[10], 5, three.data()), Error);
}

TEST(RouteChannel, AnEdgeTheMapLacksIsNamed) {
  const ReferenceRun& run = grid3_run();
  try {
    RouteChannel(run.map, {run.ego_route.front(), "no_such_edge"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("edge 'no_such_edge' (step 1 of 2)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bevsim::agent
