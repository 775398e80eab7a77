// The SUMO bridge on real scenarios: road map, frames, determinism, external driving.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/scenario.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace bevsim {
namespace {

const std::string kScenarios = std::string(BEVSIM_SOURCE_DIR) + "/scenarios/";

class SumoWorldTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SUMO_HOME", "/usr/share/sumo", 0); }
};

std::string frame_bytes(const Frame& f) {
  std::string s = std::to_string(f.t) + "|";
  auto add = [&](const Actor& a) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g;", a.id.c_str(), static_cast<int>(a.kind),
                  a.pose.x, a.pose.y, a.pose.yaw, a.speed, a.accel);
    s += buf;
  };
  add(f.ego);
  for (const Actor& a : f.actors) add(a);
  for (const SignalState& sig : f.signals) s += sig.lane_id + to_string(sig.color);
  return s;
}

std::string run_hash(const Scenario& scenario, int seed, int ticks) {
  SumoWorld world(scenario, seed);
  std::string all;
  for (int i = 0; i < ticks && world.ego_present(); ++i) {
    all += fnv1a_hex(frame_bytes(world.frame()));
    world.step();
  }
  return fnv1a_hex(all);
}

TEST_F(SumoWorldTest, ReadsTheIntersectionRoadMap) {
  const Scenario scenario = load_scenario(kScenarios + "intersection/intersection.yaml");
  SumoWorld world(scenario, 1);
  const RoadMap& map = world.road_map();
  EXPECT_EQ(map.crosswalks.size(), 4u);
  ASSERT_GE(map.junctions.size(), 1u);
  int drivable_incoming = 0, signalized_stop_lines = 0;
  for (const Lane& lane : map.lanes)
    if (!lane.internal && lane.drivable && lane.edge_id.find("A0") == lane.edge_id.size() - 2) ++drivable_incoming;
  for (const StopLine& s : map.stop_lines) signalized_stop_lines += s.signalized;
  EXPECT_EQ(drivable_incoming, 8);      // 4 approaches x 2 driving lanes
  EXPECT_EQ(signalized_stop_lines, 8);  // each ends at the signalized junction
  const auto index = map.lane_index("left0A0_1");
  ASSERT_TRUE(index.has_value());
  const Lane& lane = map.lanes[*index];
  EXPECT_TRUE(lane.drivable);
  EXPECT_FALSE(lane.successors.empty());
  EXPECT_GT(lane.width, 2.5);
  // The sidewalk is a lane too, but not drivable.
  ASSERT_TRUE(map.lane_index("left0A0_0").has_value());
  EXPECT_FALSE(map.lanes[*map.lane_index("left0A0_0")].drivable);
}

TEST_F(SumoWorldTest, FramesHoldTheEgoActorsAndSignals) {
  const Scenario scenario = load_scenario(kScenarios + "intersection/intersection.yaml");
  SumoWorld world(scenario, 1);
  ASSERT_TRUE(world.ego_present());
  EXPECT_EQ(world.time(), 0.0);
  for (int i = 0; i < 30; ++i) world.step();
  const Frame f = world.frame();
  EXPECT_NEAR(f.t, 3.0, 1e-9);
  EXPECT_EQ(f.ego.id, "ego");
  EXPECT_GT(f.ego.speed, 1.0);
  EXPECT_GT(f.actors.size(), 5u);
  EXPECT_TRUE(std::is_sorted(f.actors.begin(), f.actors.end(),
                             [](const Actor& a, const Actor& b) { return a.id < b.id; }));
  for (const Actor& a : f.actors) EXPECT_NE(a.id, "ego");
  EXPECT_EQ(f.signals.size(), 8u);
  // The ego drives east on left0A0 (y above the centre line at 150 is the eastbound side... SUMO
  // drives on the right, so eastbound lanes lie south of y = 150).
  EXPECT_NEAR(f.ego.pose.yaw, 0.0, 0.05);
  EXPECT_LT(f.ego.pose.y, 150.0);
}

TEST_F(SumoWorldTest, SameSeedGivesTheSameFramesAndAnotherSeedDiffers) {
  const Scenario scenario = load_scenario(kScenarios + "grid3/grid3.yaml");
  const std::string a = run_hash(scenario, 1, 80);
  const std::string b = run_hash(scenario, 1, 80);
  const std::string c = run_hash(scenario, 2, 80);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST_F(SumoWorldTest, ExternalModePlacesTheEgoExactly) {
  const Scenario scenario = load_scenario(kScenarios + "highway/highway.yaml");
  SumoOptions options;
  options.ego_mode = EgoMode::external;
  SumoWorld world(scenario, 1, options);
  Pose pose = world.frame().ego.pose;
  for (int i = 0; i < 20; ++i) {
    pose.x += 1.5;  // 15 m/s along +x
    world.place_ego(pose);
    world.step();
    const Frame f = world.frame();
    ASSERT_TRUE(world.ego_present());
    EXPECT_NEAR(f.ego.pose.x, pose.x, 1e-6);
    EXPECT_NEAR(f.ego.pose.y, pose.y, 1e-6);
  }
  EXPECT_NEAR(world.frame().ego.speed, 15.0, 1e-3);  // SUMO derives the speed from the displacement
}

TEST_F(SumoWorldTest, SecondWorldInOneProcessIsRefusedAndBadEgoIsNamed) {
  const Scenario scenario = load_scenario(kScenarios + "highway/highway.yaml");
  {
    SumoWorld world(scenario, 1);
    try {
      SumoWorld second(scenario, 1);
      FAIL() << "a second world must be refused";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("another SumoWorld"), std::string::npos);
    }
  }
  Scenario bad = scenario;
  bad.ego = EgoSpec{};
  bad.ego.from = "A0B0";
  bad.ego.to = "no_such_edge";
  try {
    SumoWorld world(bad, 1);
    FAIL() << "an unknown edge must be an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scenario highway"), std::string::npos) << e.what();
  }
  // After a failure, the next world opens fine (reload within one process).
  SumoWorld again(scenario, 1);
  EXPECT_TRUE(again.ego_present());
}

}  // namespace
}  // namespace bevsim
