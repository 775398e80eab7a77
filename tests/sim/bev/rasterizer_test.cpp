// Golden tests of the BEV raster conventions (orientation, channels, intensities), signals,
// culling, determinism and the picture helpers, on hand-built fixtures.
#include "sim/bev/rasterizer.hpp"
#include "sim/bev/kernels.hpp"
#include "tests/support/demo_intersection.hpp"

#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/error.hpp"

namespace bevsim {
namespace {

constexpr int kW = 224, kH = 224;
constexpr double kPs = 0.5;

// The world point at the centre of pixel (u, v): the convention of docs/DESIGN.md
// (u = 0.25 W + x / ps, v = 0.5 H - y / ps), written out independently of the rasterizer.
Vec2 world_of_pixel(const Pose& ego, double u, double v) {
  return world_from_body(ego, {(u - 0.25 * kW) * kPs, (0.5 * kH - v) * kPs});
}

void add_lane(RoadMap& map, const std::string& id, Polyline centre, bool drivable = true,
              bool internal = false) {
  Lane lane;
  lane.id = id;
  lane.edge_id = id.substr(0, id.find('_'));
  lane.centreline = std::move(centre);
  lane.width = 3.2;
  lane.drivable = drivable;
  lane.internal = internal;
  map.lanes.push_back(std::move(lane));
}

// A straight east-west road along y = 0: two eastbound lanes (A_0 at y = -1.6, A_1 at y = -4.8)
// that end at a stop line at x = 40 and continue as C_0 / C_1, one westbound lane B_0 at y = 1.6,
// a sidewalk (not drivable) at y = 6, and a crosswalk across the road at x = 30.
RoadMap straight_road() {
  RoadMap map;
  add_lane(map, "A_0", {{-200, -1.6}, {40, -1.6}});
  add_lane(map, "A_1", {{-200, -4.8}, {40, -4.8}});
  add_lane(map, "C_0", {{40, -1.6}, {200, -1.6}});
  add_lane(map, "C_1", {{40, -4.8}, {200, -4.8}});
  add_lane(map, "B_0", {{200, 1.6}, {-200, 1.6}});
  add_lane(map, "S_0", {{-200, 6.0}, {200, 6.0}}, /*drivable=*/false);
  Crosswalk cw;
  cw.id = ":X_c0";
  cw.centreline = {{30, -7.0}, {30, 4.0}};
  cw.width = 4.0;
  map.crosswalks.push_back(cw);
  map.stop_lines.push_back({"A_0", {40, -0.0}, {40, -3.2}, true});
  map.finalize();
  return map;
}

Actor make_actor(const std::string& id, ActorKind kind, Pose pose, double length, double width) {
  Actor a;
  a.id = id;
  a.kind = kind;
  a.pose = pose;
  a.length = length;
  a.width = width;
  return a;
}

Frame frame_with_ego(const Pose& ego) {
  Frame f;
  f.ego = make_actor("ego", ActorKind::vehicle, ego, 4.0, 2.0);
  return f;
}

bool same_bytes(const Bev& a, const Bev& b) {
  return a.height == b.height && a.width == b.width && a.data.size() == b.data.size() &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

// Intensity-weighted centroid of channel c inside the window [u0, u1] x [v0, v1].
cv::Point2d centroid(const Bev& bev, int c, int u0, int u1, int v0, int v1) {
  double sum = 0, su = 0, sv = 0;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const double x = bev.at(c, v, u);
      sum += x;
      su += x * u;
      sv += x * v;
    }
  return {su / sum, sv / sum};
}

// ---- orientation (golden) ----

TEST(BevOrientation, ActorTenMetresAheadLandsTwentyPixelsRightOfTheEgo) {
  const Pose ego{10.0, 20.0, 0.0};
  Frame f = frame_with_ego(ego);
  f.actors.push_back(make_actor("car", ActorKind::vehicle, {20.0, 20.0, 0.0}, 4.0, 2.0));
  BevRasterizer r(RoadMap{});
  const Bev bev = r.dyn(f);
  // u = 0.25 W + 20 = 76, v = 0.5 H = 112; the interior holds the vehicle intensity exactly.
  EXPECT_EQ(bev.at(Bev::kActors, 112, 76), 1.0f);
  const cv::Point2d c = centroid(bev, Bev::kActors, 66, 86, 100, 124);
  EXPECT_NEAR(c.x, 76.0, 0.05);
  EXPECT_NEAR(c.y, 112.0, 0.05);
  // 4 m long along +u (8 px), 2 m wide along v (4 px): pixel centres within the box are solid.
  EXPECT_EQ(bev.at(Bev::kActors, 112, 72), 1.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 112, 80), 1.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 110, 76), 1.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 114, 76), 1.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 116, 76), 0.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 112, 82), 0.0f);
  // The ego sits at (0.25 W, 0.5 H) with the ego intensity.
  EXPECT_EQ(bev.at(Bev::kActors, 112, 56), 0.5f);
}

TEST(BevOrientation, ActorFiveMetresLeftLandsTenPixelsAboveTheEgo) {
  const Pose ego{-3.0, 7.0, 0.0};
  Frame f = frame_with_ego(ego);
  f.actors.push_back(make_actor("ped", ActorKind::pedestrian, {-3.0, 12.0, 0.0}, 2.0, 2.0));
  BevRasterizer r(RoadMap{});
  const Bev bev = r.dyn(f);
  EXPECT_EQ(bev.at(Bev::kActors, 102, 56), 0.7f);  // v = 0.5 H - 10
  const cv::Point2d c = centroid(bev, Bev::kActors, 46, 66, 94, 106);
  EXPECT_NEAR(c.x, 56.0, 0.05);
  EXPECT_NEAR(c.y, 102.0, 0.05);
  EXPECT_EQ(bev.at(Bev::kActors, 122, 56), 0.0f);  // nothing mirrored to the right
}

TEST(BevOrientation, FollowsTheEgoHeading) {
  // The ego faces north: north is +u, west (its left) is -v, and a car heading north is long
  // along u.
  const Pose ego{100.0, 50.0, M_PI / 2};
  Frame f = frame_with_ego(ego);
  f.actors.push_back(make_actor("ahead", ActorKind::vehicle, {100.0, 60.0, M_PI / 2}, 4.0, 2.0));
  f.actors.push_back(make_actor("left", ActorKind::cyclist, {95.0, 50.0, 0.0}, 2.0, 2.0));
  BevRasterizer r(RoadMap{});
  const Bev bev = r.dyn(f);
  EXPECT_EQ(bev.at(Bev::kActors, 112, 76), 1.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 112, 72), 1.0f);
  EXPECT_EQ(bev.at(Bev::kActors, 116, 76), 0.0f);  // 2 m wide: v in [110, 114] plus 1 px fringe
  EXPECT_EQ(bev.at(Bev::kActors, 102, 56), 0.7f);
  const cv::Point2d c = centroid(bev, Bev::kActors, 66, 86, 100, 124);
  EXPECT_NEAR(c.x, 76.0, 0.05);
  EXPECT_NEAR(c.y, 112.0, 0.05);
}

TEST(BevOrientation, EgoFootprintIsPlacedFromItsFramePose) {
  // Seen from 10 m behind the ego (a pose it had earlier), the ego box is 20 px ahead.
  const Pose ego{0.0, 0.0, 0.0};
  Frame f = frame_with_ego(ego);
  BevRasterizer r(RoadMap{});
  const Bev bev = r.dyn(f, Pose{-10.0, 0.0, 0.0});
  EXPECT_EQ(bev.at(Bev::kActors, 112, 76), 0.5f);
  EXPECT_EQ(bev.at(Bev::kActors, 112, 56), 0.0f);
}

TEST(BevOrientation, RoadLayerIsInTheEgoFrame) {
  const RoadMap map = straight_road();
  BevRasterizer r(map);
  const Pose ego{0.0, -1.6, 0.0};  // centre of lane A_0, facing east along the road
  const Bev bev = r.env(ego);
  // Road edges at world y = 3.2 (v = 102.4) and y = -6.4 (v = 121.6); the lane boundaries at
  // y = 0 (v = 108.8) and y = -3.2 (v = 115.2). Interior pixels of a lane hold 0.4 exactly.
  EXPECT_EQ(bev.at(Bev::kRoad, 112, 10), 0.4f);
  EXPECT_EQ(bev.at(Bev::kRoad, 105, 200), 0.4f);
  EXPECT_EQ(bev.at(Bev::kRoad, 118, 3), 0.4f);
  EXPECT_EQ(bev.at(Bev::kRoad, 100, 10), 0.0f);  // north of the road (the sidewalk is not drivable)
  EXPECT_EQ(bev.at(Bev::kRoad, 124, 10), 0.0f);
  EXPECT_EQ(bev.at(Bev::kRoad, 90, 10), 0.0f);  // the sidewalk at y = 6 is not drawn
  for (int v : {102, 109, 115, 122}) {  // the pixel row nearest to each boundary is brighter
    float peak = 0.0f;
    for (int dv = -1; dv <= 1; ++dv) peak = std::max(peak, bev.at(Bev::kRoad, v + dv, 20));
    EXPECT_GT(peak, 0.6f) << "row " << v;
    EXPECT_LE(peak, 0.8f) << "row " << v;
  }
  // The crosswalk at x = 30 m is 4 m wide: u = 56 + 60 = 116, from 112 to 120; it overwrites.
  EXPECT_EQ(bev.at(Bev::kRoad, 112, 116), 0.6f);
  EXPECT_EQ(bev.at(Bev::kRoad, 109, 116), 0.6f);  // over the lane boundary
  EXPECT_EQ(bev.at(Bev::kRoad, 112, 124), 0.4f);
  // Nothing else than the three levels appears except at anti-aliased edges, and no value
  // exceeds the brightest intensity.
  for (float x : std::vector<float>(bev.channel(0), bev.channel(0) + kW * kH)) EXPECT_LE(x, 0.8f);
}

TEST(BevOrientation, RoadLayerTurnsWithTheEgo) {
  const RoadMap map = straight_road();
  BevRasterizer r(map);
  // Facing north at the road: the road runs along v, its north side (ahead) to the right.
  const Bev bev = r.env(Pose{0.0, -1.6, M_PI / 2});
  EXPECT_EQ(bev.at(Bev::kRoad, 10, 56), 0.4f);
  EXPECT_EQ(bev.at(Bev::kRoad, 200, 56), 0.4f);
  EXPECT_EQ(bev.at(Bev::kRoad, 112, 70), 0.0f);  // 7 m north of the lane centre: off the road
  EXPECT_EQ(bev.at(Bev::kRoad, 112, 62), 0.4f);  // 3 m north: lane B_0
}

// ---- channels ----

TEST(BevChannels, EnvOnlyRoadDynOnlyActorsAndSignalsAndTheySumToFull) {
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer r(scene.map);
  const Bev env = r.env(scene.frame.ego.pose);
  const Bev dyn = r.dyn(scene.frame);
  const Bev full = r.full(scene.frame);
  const int n = kW * kH;
  auto nonzero = [&](const Bev& b, int c) {
    return std::count_if(b.channel(c), b.channel(c) + n, [](float x) { return x != 0.0f; });
  };
  EXPECT_GT(nonzero(env, 0), 1000);
  EXPECT_EQ(nonzero(env, 1), 0);
  EXPECT_EQ(nonzero(env, 2), 0);
  EXPECT_EQ(nonzero(dyn, 0), 0);
  EXPECT_GT(nonzero(dyn, 1), 100);
  EXPECT_GT(nonzero(dyn, 2), 100);
  ASSERT_EQ(full.data.size(), static_cast<std::size_t>(3 * n));
  std::vector<float> sum(full.data.size());
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = env.data[i] + dyn.data[i];
  EXPECT_EQ(std::memcmp(sum.data(), full.data.data(), sum.size() * sizeof(float)), 0);
  for (float x : full.data) {
    EXPECT_GE(x, 0.0f);
    EXPECT_LE(x, 1.0f);
  }
}

TEST(BevChannels, EightBitVariantConvertsToTheFloatBuffer) {
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer r(scene.map);
  std::vector<std::uint8_t> levels;
  r.full_u8(scene.frame, scene.frame.ego.pose, levels);
  const Bev full = r.full(scene.frame);
  ASSERT_EQ(levels.size(), full.data.size());
  for (std::size_t i = 0; i < levels.size(); ++i)
    ASSERT_EQ(bev_level_value(levels[i]), full.data[i]);
  // Default intensities are exact levels.
  EXPECT_EQ(bev_level_value(100), 0.4f);
  EXPECT_EQ(bev_level_value(175), 0.7f);
  EXPECT_EQ(bev_level_value(75), 0.3f);
  EXPECT_EQ(bev_level_value(250), 1.0f);
}

// ---- signals ----

TEST(BevSignals, RedColoursExactlyTheControlledLane) {
  const RoadMap map = straight_road();
  BevConfig cfg;
  cfg.signal_length_m = 1000.0;  // the whole lane
  BevRasterizer r(map, cfg);
  const Pose ego{0.0, -1.6, 0.0};
  Frame f = frame_with_ego(ego);
  f.signals.push_back({"A_0", SignalColor::red});
  const Bev bev = r.dyn(f);
  // A_0 spans x in [-200, 40], y in [-3.2, 0]. Pixels whose centre is more than 1 px inside it
  // are exactly red; pixels more than 1.5 px outside it are untouched.
  int inside = 0;
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) {
      const Vec2 p = world_of_pixel(ego, u, v);
      const double dx = std::max(-200.0 - p.x(), p.x() - 40.0);
      const double dy = std::max(-3.2 - p.y(), p.y() - 0.0);
      const double outside_m = std::max(dx, dy);  // > 0 outside the lane rectangle
      const float s = bev.at(Bev::kSignals, v, u);
      if (outside_m < -kPs) {
        ASSERT_EQ(s, 1.0f) << u << "," << v;
        ++inside;
      } else if (outside_m > 1.5 * kPs) {
        ASSERT_EQ(s, 0.0f) << u << "," << v;
      } else {
        ASSERT_LE(s, 1.0f);
      }
    }
  EXPECT_GT(inside, 300);
  EXPECT_EQ(r.last_stats().signals_drawn, 1);
  // ch0 is untouched by signals.
  EXPECT_EQ(std::count_if(bev.channel(0), bev.channel(0) + kW * kH, [](float x) { return x != 0; }),
            0);
}

TEST(BevSignals, ColoursTheLastMetresByState) {
  const RoadMap map = straight_road();
  BevConfig cfg;
  cfg.signal_length_m = 20.0;
  BevRasterizer r(map, cfg);
  const Pose ego{0.0, -1.6, 0.0};
  Frame f = frame_with_ego(ego);
  f.signals.push_back({"A_0", SignalColor::yellow});
  f.signals.push_back({"A_1", SignalColor::green});
  f.signals.push_back({"nope", SignalColor::red});  // not in the map: skipped
  f.signals.push_back({"S_0", SignalColor::red});   // not drivable: skipped
  const Bev bev = r.dyn(f);
  // A_0's stretch is x in [20, 40] (u in [96, 136]) at v = 112; A_1 at y = -4.8 (v = 118.4).
  EXPECT_EQ(bev.at(Bev::kSignals, 112, 116), 0.6f);
  EXPECT_EQ(bev.at(Bev::kSignals, 112, 98), 0.6f);
  EXPECT_EQ(bev.at(Bev::kSignals, 112, 134), 0.6f);
  EXPECT_EQ(bev.at(Bev::kSignals, 112, 92), 0.0f);   // before the stretch
  EXPECT_EQ(bev.at(Bev::kSignals, 112, 140), 0.0f);  // past the stop line
  EXPECT_EQ(bev.at(Bev::kSignals, 118, 116), 0.3f);
  EXPECT_EQ(bev.at(Bev::kSignals, 104, 116), 0.0f);  // lane B_0 has no signal
  EXPECT_EQ(r.last_stats().signals_drawn, 2);
  EXPECT_EQ(r.last_stats().signals_skipped, 2);
}

// ---- culling ----

TEST(BevCulling, ElementsOutsideTheRasterChangeNothing) {
  const RoadMap base = straight_road();
  RoadMap more = straight_road();
  // Far away, and just beyond the raster's edges: the raster spans ego-frame x in [-28, 84] m
  // and y in [-56, 56] m around the ego at (0, -1.6).
  add_lane(more, "F_0", {{1000, 1000}, {1100, 1000}});
  add_lane(more, "F_1", {{-100, 60.0}, {100, 60.0}});                 // 3.2 m wide: ends 2 px above
  add_lane(more, "F_2", {{90.0, -100}, {90.0, 100}});                 // beyond the right edge
  add_lane(more, ":F_3_0", {{-40.0, -50}, {-40.0, 50}}, true, true);  // behind the left edge
  Crosswalk cw;
  cw.id = ":F_c0";
  cw.centreline = {{500, 500}, {500, 510}};
  more.crosswalks.push_back(cw);
  Junction j;
  j.id = "FJ";
  j.polygon = {{700, 700}, {720, 700}, {720, 720}};
  more.junctions.push_back(j);
  more.finalize();

  const Pose ego{0.0, -1.6, 0.0};
  Frame f = frame_with_ego(ego);
  f.actors.push_back(make_actor("near", ActorKind::vehicle, {15.0, -1.6, 0.0}, 4.0, 2.0));
  f.signals.push_back({"A_0", SignalColor::red});
  Frame f_more = f;
  f_more.actors.push_back(make_actor("far", ActorKind::vehicle, {1050, 1000, 0.3}, 4.0, 2.0));
  f_more.actors.push_back(make_actor("edge", ActorKind::vehicle, {0.0, 60.0, 0.0}, 4.0, 2.0));
  f_more.signals.push_back({"F_0", SignalColor::red});

  BevRasterizer r_base(base), r_more(more);
  const Bev a = r_base.full(f);
  const BevStats sa = r_base.last_stats();
  const Bev b = r_more.full(f_more);
  const BevStats sb = r_more.last_stats();
  EXPECT_TRUE(same_bytes(a, b));
  // The extra elements were culled, not merely clipped away by the drawing.
  EXPECT_EQ(sa.map_elements_drawn, sb.map_elements_drawn);
  EXPECT_EQ(sa.actors_drawn, sb.actors_drawn);
  EXPECT_EQ(sa.signals_drawn, sb.signals_drawn);

  // An element that reaches into the raster is drawn.
  RoadMap crossing = straight_road();
  add_lane(crossing, "G_0", {{60.0, -100}, {60.0, 100}});
  crossing.finalize();
  BevRasterizer r_cross(crossing);
  const Bev c = r_cross.env(ego);
  EXPECT_GT(r_cross.last_stats().map_elements_drawn, sa.map_elements_drawn);
  EXPECT_EQ(c.at(Bev::kRoad, 20, 176), 0.4f);  // x = 60 m -> u = 176, well off the road
  EXPECT_EQ(a.at(Bev::kRoad, 20, 176), 0.0f);
}

TEST(BevCulling, GridAgreesWithDrawingEverythingAtManyPoses) {
  // A rasterizer whose map is cut to the view must draw the same picture as one over the whole
  // map: compare the demo intersection against itself with far-away copies of every element.
  const BevDemoScene scene = make_demo_intersection();
  RoadMap doubled = scene.map;
  const std::size_t lanes = doubled.lanes.size();
  for (std::size_t i = 0; i < lanes; ++i) {
    Lane copy = doubled.lanes[i];
    copy.id = "far" + copy.id;
    for (Vec2& p : copy.centreline) p += Vec2(3000.0, -2000.0);
    doubled.lanes.push_back(copy);
  }
  doubled.finalize();
  BevRasterizer a(scene.map), b(doubled);
  for (int k = 0; k < 12; ++k) {
    const Pose pose{500.0 + 20.0 * std::cos(k), 300.0 + 30.0 * std::sin(2.0 * k), 0.55 * k};
    EXPECT_TRUE(same_bytes(a.env(pose), b.env(pose))) << "pose " << k;
    EXPECT_EQ(a.last_stats().map_elements_drawn, b.last_stats().map_elements_drawn);
  }
}

TEST(BevCulling, MergedLaneBandsDrawTheSamePictureAsSingleLanes) {
  // The rasterizer fills neighbouring lanes of an edge as one band. Renaming the lanes so that
  // they no longer read as "<edge>_<k>" makes it fill them one by one: the picture must match,
  // up to the rounding of a few anti-aliased pixels where band corners meet.
  const BevDemoScene scene = make_demo_intersection();
  RoadMap single = scene.map;
  for (Lane& lane : single.lanes)
    if (!lane.internal) lane.id = "lane-" + lane.id;
  single.finalize();
  BevRasterizer merged(scene.map), separate(single);
  for (const Pose& pose :
       {scene.frame.ego.pose, Pose{500.0, 300.0, 0.7}, Pose{430.0, 290.0, -2.0}}) {
    const Bev a = merged.env(pose), b = separate.env(pose);
    int differ = 0;
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.data.size(); ++i) {
      differ += a.data[i] != b.data[i];
      worst = std::max(worst, std::abs(a.data[i] - b.data[i]));
    }
    EXPECT_LT(merged.last_stats().map_elements_drawn, separate.last_stats().map_elements_drawn);
    EXPECT_LE(differ, 10);
    EXPECT_LE(worst, 0.1f);
  }
}

// ---- determinism and the experience rasterizer ----

TEST(BevDeterminism, SameInputGivesTheSameBytes) {
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer r(scene.map);
  const Bev first = r.full(scene.frame);
  const Bev second = r.full(scene.frame);
  EXPECT_TRUE(same_bytes(first, second));
  BevRasterizer copy = r;  // shares the map data, owns its scratch
  EXPECT_TRUE(same_bytes(first, copy.full(scene.frame)));
  BevRasterizer fresh(make_demo_intersection().map);
  EXPECT_TRUE(same_bytes(first, fresh.full(make_demo_intersection().frame)));
}

TEST(BevExperience, EnvDependsOnlyOnThePose) {
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer r(scene.map);
  const Pose planned{scene.frame.ego.pose.x + 12.0, scene.frame.ego.pose.y + 0.7, 0.2};
  const Bev at_planned = r.env(planned);
  r.full(scene.frame);  // other calls in between leave no trace
  r.env(scene.frame.ego.pose);
  EXPECT_TRUE(same_bytes(at_planned, r.env(planned)));
  // It equals ch0 of a full raster of a frame whose ego is at that pose.
  Frame moved = scene.frame;
  moved.ego.pose = planned;
  const Bev full = r.full(moved);
  EXPECT_EQ(std::memcmp(full.channel(0), at_planned.channel(0), kW * kH * sizeof(float)), 0);
  EXPECT_FALSE(same_bytes(at_planned, r.env(scene.frame.ego.pose)));
}

// ---- tiles (the default static layer) against polygons (the reference) ----

BevConfig with_env_source(BevEnvSource source) {
  BevConfig cfg;
  cfg.env_source = source;
  return cfg;
}

// How a tiles raster differs from the polygons raster of the same pose, over ch0.
struct EnvDiff {
  int pixels = 0;
  int equal = 0;           // bit for bit
  int within_level = 0;    // within 1 / 250 + rounding
  float worst = 0.0f;      // largest |difference|
  int interior = 0;        // pixels whose 3x3 neighbourhood is uniform in the reference
  int interior_equal = 0;  // ... and that the tiles give exactly
};

EnvDiff env_diff(const Bev& tiles, const Bev& polygons) {
  EnvDiff d;
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) {
      const float a = tiles.at(Bev::kRoad, v, u), b = polygons.at(Bev::kRoad, v, u);
      ++d.pixels;
      d.equal += a == b;
      d.within_level += std::abs(a - b) <= 1.01f / kBevLevels;
      d.worst = std::max(d.worst, std::abs(a - b));
      if (u == 0 || v == 0 || u + 1 == kW || v + 1 == kH) continue;
      bool uniform = true;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) uniform &= polygons.at(Bev::kRoad, v + dv, u + du) == b;
      d.interior += uniform;
      d.interior_equal += uniform && a == b;
    }
  return d;
}

TEST(BevTiles, MatchThePolygonsWithinTheDocumentedTolerance) {
  // The tolerance documented in rasterizer.hpp ("Tiles"), at 60 poses over the demo
  // intersection (junction, approaches, any heading): at least 86% of the pixels equal bit for
  // bit (80% in every frame), the interiors (3x3 uniform in the reference) at least 99.99%, and
  // no pixel off by more than one element's intensity (0.8). Measured when written: 88.5%
  // (worst frame 82.9%), interiors 99.997%, worst 0.736.
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer tiles(scene.map), polygons(scene.map, with_env_source(BevEnvSource::polygons));
  ASSERT_TRUE(tiles.uses_tiles());
  ASSERT_FALSE(polygons.uses_tiles());
  EnvDiff total;
  double worst_frame_equal = 1.0;
  for (int k = 0; k < 60; ++k) {
    const Pose pose{500.0 + 60.0 * std::sin(1.3 * k), 300.0 + 60.0 * std::cos(0.7 * k), 0.37 * k};
    const EnvDiff d = env_diff(tiles.env(pose), polygons.env(pose));
    EXPECT_EQ(tiles.last_stats().map_elements_drawn, polygons.last_stats().map_elements_drawn);
    total.pixels += d.pixels;
    total.equal += d.equal;
    total.within_level += d.within_level;
    total.interior += d.interior;
    total.interior_equal += d.interior_equal;
    total.worst = std::max(total.worst, d.worst);
    worst_frame_equal = std::min(worst_frame_equal, d.equal / static_cast<double>(d.pixels));
  }
  const double equal = total.equal / static_cast<double>(total.pixels);
  const double interior = total.interior_equal / static_cast<double>(total.interior);
  EXPECT_GE(equal, 0.86);
  EXPECT_GE(worst_frame_equal, 0.80);
  EXPECT_GE(interior, 0.9999);
  EXPECT_LE(total.worst, 0.8f + 1e-6f);
}

TEST(BevTiles, OnThePixelGridTheyAreThePolygonsBitForBit) {
  // With the ego's centre on a pixel centre of the world grid and the view facing east, every
  // view pixel is a tile pixel, and the tiles (drawn with their margin, cut, stitched in the
  // mosaic) must give the polygons' picture exactly: a seam or an off-by-one between tiles
  // would show here. At poses whose views straddle tile corners (tiles are 64 m at 0.5 m/px;
  // x / ps - 0.5 and -y / ps - 0.5 are whole numbers). Other headings differ at edges even
  // on the grid: OpenCV's anti-aliasing is not rotation-invariant (at yaw pi up to 0.23).
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer tiles(scene.map), polygons(scene.map, with_env_source(BevEnvSource::polygons));
  for (const Pose& pose :
       {Pose{512.25, 287.75, 0.0}, Pose{448.25, 319.75, 0.0}, Pose{470.75, 300.25, 0.0}}) {
    const Bev a = tiles.env(pose), b = polygons.env(pose);
    // OpenCV clips at the view's own border in the reference, so its outermost pixels may
    // differ; everything inside is the same drawing.
    int inner_differ = 0;
    for (int v = 2; v + 2 < kH; ++v)
      for (int u = 2; u + 2 < kW; ++u)
        inner_differ += a.at(Bev::kRoad, v, u) != b.at(Bev::kRoad, v, u);
    EXPECT_EQ(inner_differ, 0) << "at " << pose.x << ", " << pose.y;
  }
}

TEST(BevTiles, RenderEachTileOnceAndShareItWithCopies) {
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer r(scene.map);
  const Pose start = scene.frame.ego.pose;
  const Bev first = r.env(start);
  EXPECT_GT(r.last_stats().tiles_rendered, 0);
  EXPECT_LE(r.last_stats().tiles_rendered, 16);
  r.env(Pose{start.x + 1.5, start.y, start.yaw + 0.02});  // a tick later: nothing new
  EXPECT_EQ(r.last_stats().tiles_rendered, 0);
  // A copy shares the cache: far away it renders what it newly reaches, and the original then
  // finds those tiles cached.
  BevRasterizer copy = r;
  const Pose north{495.2, 345.0, -M_PI / 2};
  copy.env(north);
  const int rendered = copy.last_stats().tiles_rendered;
  r.env(north);
  EXPECT_EQ(r.last_stats().tiles_rendered, 0) << rendered;
  // Whoever rendered a tile, the picture is the same.
  BevRasterizer fresh(scene.map);
  EXPECT_TRUE(same_bytes(fresh.env(start), first));
  EXPECT_TRUE(same_bytes(r.env(start), first));
}

TEST(BevTiles, HoldTheirAccuracyFarFromTheOrigin) {
  // UTM-like coordinates (SUMO networks keep an offset when asked): the tolerance still holds.
  const BevDemoScene scene = make_demo_intersection();
  const Vec2 offset(512000.0, 5403000.0);
  RoadMap far = scene.map;
  for (Lane& lane : far.lanes) {
    for (Vec2& p : lane.centreline) p += offset;
    lane.left_boundary.clear();
    lane.right_boundary.clear();
    lane.polygon.clear();
  }
  for (Junction& j : far.junctions)
    for (Vec2& p : j.polygon) p += offset;
  for (Crosswalk& cw : far.crosswalks)
    for (Vec2& p : cw.centreline) p += offset;
  far.finalize();
  BevRasterizer tiles(far), polygons(far, with_env_source(BevEnvSource::polygons));
  BevRasterizer near_origin(scene.map, with_env_source(BevEnvSource::polygons));
  for (int k = 0; k < 6; ++k) {
    const Pose pose{offset.x() + 500.0 + 9.0 * k, offset.y() + 300.0 - 5.0 * k, 0.9 * k};
    const EnvDiff d = env_diff(tiles.env(pose), polygons.env(pose));
    EXPECT_GE(d.equal, 0.80 * d.pixels) << k;
    EXPECT_GE(d.interior_equal, 0.999 * d.interior) << k;
    // And the reference itself is the same picture as near the origin, to a level.
    const Pose local{pose.x - offset.x(), pose.y - offset.y(), pose.yaw};
    const EnvDiff ref = env_diff(polygons.env(pose), near_origin.env(local));
    EXPECT_GE(ref.within_level, ref.pixels - 50) << k;
  }
}

TEST(BevTiles, LevelsConvertToTheirExactValues) {
  // The SIMD conversion (an FMA-corrected product) and the scalar one (through double) give
  // bev_level_value for every level, at every length (vector bodies and tails).
  std::vector<std::uint8_t> levels(256 + 37);
  for (std::size_t i = 0; i < levels.size(); ++i) levels[i] = static_cast<std::uint8_t>(i * 7 + 3);
  for (int q = 0; q < 256; ++q) levels[q] = static_cast<std::uint8_t>(q);
  for (std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{15},
                        std::size_t{16}, std::size_t{17}, levels.size()}) {
    std::vector<float> values(n);
    bev_detail::levels_to_values(levels.data(), values.data(), n);
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(values[i], static_cast<float>(levels[i]) / 250.0f) << "level " << int(levels[i]);
  }
}

TEST(BevTiles, EverySimdVersionGivesTheGoldenBytes) {
  // FNV-1a of full rasters of the demo intersection at a dozen poses (with this platform's
  // OpenCV 4.6 drawing the tiles and glibc's sin and cos). The kernels pick AVX-512,
  // AVX2 or scalar code at run time; $BEVSIM_BEV_SIMD caps that (ctest runs this test under each,
  // see tests/CMakeLists.txt), and all of them must give these bytes. A change that moves a
  // pixel on purpose updates the golden value.
  const BevDemoScene scene = make_demo_intersection(3, 160, 1);
  BevRasterizer r(scene.map);
  std::uint64_t hash = 1469598103934665603ull;
  Frame f = scene.frame;
  Bev bev;
  for (int k = 0; k < 12; ++k) {
    f.ego.pose = Pose{480.0 + 7.0 * k, 300.0 + 13.0 * std::sin(k), 0.41 * k};
    r.full(f, f.ego.pose, bev);
    const auto* bytes = reinterpret_cast<const unsigned char*>(bev.data.data());
    for (std::size_t i = 0; i < bev.data.size() * sizeof(float); ++i)
      hash = (hash ^ bytes[i]) * 1099511628211ull;
  }
  const char* simd = std::getenv("BEVSIM_BEV_SIMD");
  std::printf("golden hash %016llx (BEVSIM_BEV_SIMD=%s)\n", static_cast<unsigned long long>(hash),
              simd ? simd : "");
  EXPECT_EQ(hash, 0x8f62c744e34ca9e5ull);
}

// ---- the dynamic layer's anti-aliasing ----

TEST(BevDyn, EdgeProfileIsTheDocumentedRamp) {
  // A wide vehicle whose left side sits at sub-pixel offsets: along a column, the pixel whose
  // centre is d px outside the side holds clamp(1.15 - d, 0, 1) of the vehicle's level (to one
  // level and the 8-bit rounding), the interior exactly 1.0.
  BevRasterizer r(RoadMap{});
  for (int k = 0; k < 8; ++k) {
    const double frac = k / 8.0;
    const Pose ego{0.0, 0.0, 0.0};
    Frame f = frame_with_ego(ego);
    f.ego.width = 0.5;  // keep the ego's own footprint away from the column below
    // 20 m long (40 px), 6 m wide: its left side at y = 3 + 0.5 frac m, i.e. v = 106 - frac.
    f.actors.push_back(make_actor("wide", ActorKind::vehicle, {30.0, 0.5 * frac, 0.0}, 20.0, 6.0));
    const Bev bev = r.dyn(f);
    const int u = 116;  // 30 m ahead, the vehicle's middle
    const double side_v = 106.0 - frac;
    for (int v = 100; v <= 110; ++v) {
      const double outside = side_v - v;  // > 0 above the side, outside the vehicle
      const double expected = std::clamp(1.15 - outside, 0.0, 1.0);
      EXPECT_NEAR(bev.at(Bev::kActors, v, u), expected, 1.5 / 250.0 + 1.0 / 256.0)
          << "frac " << frac << " v " << v;
    }
    EXPECT_EQ(bev.at(Bev::kActors, 112, u), 1.0f);
  }
}

// ---- input checks ----

TEST(BevConfigTest, DefaultsAreValidAndBadFieldsAreNamed) {
  EXPECT_NO_THROW(BevConfig{}.validate());
  auto expect_field = [](BevConfig cfg, const std::string& field) {
    try {
      cfg.validate();
      ADD_FAILURE() << "no error for " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("BevConfig." + field), std::string::npos) << e.what();
    }
  };
  BevConfig c;
  // clang-format off
  c = {}; c.width_px = 0; expect_field(c, "width_px");
  c = {}; c.height_px = 100000; expect_field(c, "height_px");
  c = {}; c.pixel_size_m = -0.5; expect_field(c, "pixel_size_m");
  c = {}; c.pixel_size_m = NAN; expect_field(c, "pixel_size_m");
  c = {}; c.ego_u_frac = 1.5; expect_field(c, "ego_u_frac");
  c = {}; c.ego_v_frac = -0.1; expect_field(c, "ego_v_frac");
  c = {}; c.drivable = 0.0f; expect_field(c, "drivable");
  c = {}; c.lane_boundary = 2.0f; expect_field(c, "lane_boundary");
  c = {}; c.crosswalk = NAN; expect_field(c, "crosswalk");
  c = {}; c.vehicle = -1.0f; expect_field(c, "vehicle");
  c = {}; c.vulnerable = 0.0f; expect_field(c, "vulnerable");
  c = {}; c.ego = 1.1f; expect_field(c, "ego");
  c = {}; c.red = 0.0f; expect_field(c, "red");
  c = {}; c.yellow = 3.0f; expect_field(c, "yellow");
  c = {}; c.green = -0.3f; expect_field(c, "green");
  c = {}; c.signal_length_m = 0.0; expect_field(c, "signal_length_m");
  c = {}; c.min_actor_extent_m = -1.0; expect_field(c, "min_actor_extent_m");
  // clang-format on
  c = {};
  c.width_px = 0;
  EXPECT_THROW(BevRasterizer(RoadMap{}, c), Error);
}

TEST(BevInput, NonFiniteInputIsAnError) {
  BevRasterizer r(straight_road());
  EXPECT_THROW(r.env(Pose{NAN, 0.0, 0.0}), Error);
  Frame f = frame_with_ego({0.0, 0.0, 0.0});
  f.actors.push_back(make_actor("bad_car", ActorKind::vehicle, {1.0, INFINITY, 0.0}, 4.0, 2.0));
  try {
    r.dyn(f);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_car"), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.full(f), Error);
}

// ---- pictures ----

std::string tmp_dir() {
  return bevsim::test::test_tmp_dir("bev").string();
}

TEST(BevPicture, ToRgbHighlightsTheEgoAndColoursClasses) {
  const Pose ego{0.0, -1.6, 0.0};
  Frame f = frame_with_ego(ego);
  f.actors.push_back(make_actor("car", ActorKind::vehicle, {10.0, -1.6, 0.0}, 4.0, 2.0));
  f.actors.push_back(make_actor("ped", ActorKind::pedestrian, {0.0, 3.4, 0.0}, 1.0, 1.0));
  f.signals.push_back({"A_1", SignalColor::red});
  BevRasterizer r(straight_road());
  const cv::Mat rgb = to_rgb(r.full(f));
  ASSERT_EQ(rgb.type(), CV_8UC3);
  ASSERT_EQ(rgb.rows, kH);
  ASSERT_EQ(rgb.cols, kW);
  EXPECT_EQ(rgb.at<cv::Vec3b>(112, 56), cv::Vec3b(255, 0, 255));   // ego: magenta
  EXPECT_EQ(rgb.at<cv::Vec3b>(112, 76), cv::Vec3b(255, 150, 40));  // vehicle: blue
  EXPECT_EQ(rgb.at<cv::Vec3b>(102, 56), cv::Vec3b(0, 150, 255));   // pedestrian: orange
  const cv::Vec3b red_lane = rgb.at<cv::Vec3b>(118, 100);          // the last 20 m of A_1
  EXPECT_GT(red_lane[2], 150);                                     // the red signal tints its lane
  EXPECT_LT(red_lane[1], 100);
  const cv::Vec3b road = rgb.at<cv::Vec3b>(105, 20);
  EXPECT_EQ(road[0], road[1]);  // plain road is grey
  EXPECT_EQ(road[1], road[2]);
  EXPECT_EQ(to_rgb(r.full(f), BevConfig{}, 3).rows, 3 * kH);
}

TEST(BevPicture, WritePngRoundTripsAndNamesTheBadPath) {
  const BevDemoScene scene = make_demo_intersection();
  BevRasterizer r(scene.map);
  const cv::Mat rgb = to_rgb(r.full(scene.frame));
  const std::string path = tmp_dir() + "/roundtrip.png";
  write_png(path, rgb);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0.0);
  // A parent that is a regular file cannot hold the PNG.
  const std::string blocker = tmp_dir() + "/not_a_dir";
  std::ofstream(blocker) << "x";
  const std::string bad = blocker + "/frame.png";
  try {
    write_png(bad, rgb);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_png(path, cv::Mat()), Error);
}

// Writes pictures of the demo intersection for people to look at: to $BEVSIM_BEV_PNG_DIR when
// set (e.g. /tmp), else to the test temp folder. Each written PNG is read back and checked: its
// size, that it holds the picture's exact pixels, and that the colours sit where the raster's
// classes are (the ego in magenta at (0.25 W, 0.5 H), vehicles blue, pedestrians orange, signal
// stretches tinted; the env picture grey only), with the ego's left up.
TEST(BevPicture, DemoIntersectionPictures) {
  const char* env_dir = std::getenv("BEVSIM_BEV_PNG_DIR");
  const std::string dir = env_dir ? env_dir : tmp_dir();
  const BevDemoScene scene = make_demo_intersection();
  ASSERT_GE(scene.frame.actors.size(), 50u);
  BevRasterizer r(scene.map);
  const BevConfig& c = r.config();
  constexpr int kScale = 3;
  // Writes the picture of `bev`, reads the file back and checks that nothing was lost.
  auto written = [&](const std::string& name, const Bev& bev) {
    const cv::Mat rgb = to_rgb(bev, c, kScale);
    write_png(dir + "/" + name, rgb);
    const cv::Mat back = cv::imread(dir + "/" + name, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(back.cols, kW * kScale) << name;
    EXPECT_EQ(back.rows, kH * kScale) << name;
    EXPECT_EQ(back.type(), CV_8UC3) << name;
    EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0.0) << name << ": PNG is lossless";
    return back;
  };
  // The picture pixel at the centre of raster pixel (u, v).
  auto px = [&](const cv::Mat& img, int u, int v) {
    return img.at<cv::Vec3b>(v * kScale + 1, u * kScale + 1);
  };
  auto is_grey = [](const cv::Vec3b& p) { return p[0] == p[1] && p[1] == p[2]; };
  // Whether channel `ch` is the same in the 3x3 neighbourhood: an element's interior, whose
  // colour is its class's alone (edges blend with their neighbours).
  auto interior = [](const Bev& bev, int ch, int u, int v) {
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du)
        if (bev.at(ch, v + dv, u + du) != bev.at(ch, v, u)) return false;
    return true;
  };
  const int ego_u = kW / 4, ego_v = kH / 2;
  const cv::Vec3b magenta(255, 0, 255);  // BGR

  const Bev full = r.full(scene.frame);
  const cv::Mat full_png = written("bev-demo-full.png", full);
  EXPECT_EQ(px(full_png, ego_u, ego_v), magenta);
  // Every raster pixel whose class is plain (interior, full intensity) shows its class colour.
  int ego_px = 0, vehicle_px = 0, vulnerable_px = 0, red_px = 0, green_px = 0;
  for (int v = 1; v + 1 < kH; ++v)
    for (int u = 1; u + 1 < kW; ++u) {
      const float a = full.at(Bev::kActors, v, u), s = full.at(Bev::kSignals, v, u);
      if (!interior(full, Bev::kActors, u, v) || !interior(full, Bev::kSignals, u, v)) continue;
      const cv::Vec3b p = px(full_png, u, v);
      if (a == c.ego) {
        ++ego_px;
        EXPECT_EQ(p, magenta) << u << "," << v;
      } else if (a == c.vehicle) {
        ++vehicle_px;
        EXPECT_EQ(p, cv::Vec3b(255, 150, 40)) << "vehicle blue at " << u << "," << v;
      } else if (a == c.vulnerable) {
        ++vulnerable_px;
        EXPECT_EQ(p, cv::Vec3b(0, 150, 255)) << "pedestrian orange at " << u << "," << v;
      } else if (a == 0.0f && s == c.red) {
        ++red_px;
        EXPECT_GT(p[2], p[0] + 60) << "red tint at " << u << "," << v;
      } else if (a == 0.0f && s == c.green) {
        ++green_px;
        EXPECT_GT(p[1], p[2] + 60) << "green tint at " << u << "," << v;
      } else if (a == 0.0f && s == 0.0f) {
        EXPECT_TRUE(is_grey(p)) << "road only at " << u << "," << v;
      }
    }
  // The ego's footprint interior (4.8 x 1.9 m at 0.5 m/px is 36 px, its interior less), and some
  // of every class.
  EXPECT_GT(ego_px, 8);
  EXPECT_LT(ego_px, 40);
  EXPECT_GT(vehicle_px, 100);
  EXPECT_GT(vulnerable_px, 0);
  EXPECT_GT(red_px, 0);
  EXPECT_GT(green_px, 0);
  // The ego is 25 m before its stop line, in the middle lane: its lane's green stretch (the last
  // 20 m) is ahead of it, and the left-turn lane's yellow one on its left, which is up.
  int yellow_up = 0, yellow_down = 0, green_ahead = 0, green_behind = 0;
  for (int u = 0; u < kW; ++u)
    for (int dv = -12; dv <= 12; ++dv) {
      const float s = full.at(Bev::kSignals, ego_v + dv, u);
      if (s == c.yellow && u > ego_u) (dv < 0 ? yellow_up : yellow_down) += 1;
      if (s == c.green && std::abs(dv) <= 2) (u > ego_u ? green_ahead : green_behind) += 1;
    }
  EXPECT_GT(yellow_up, 0);
  EXPECT_EQ(yellow_down, 0);
  EXPECT_GT(green_ahead, 0);
  EXPECT_EQ(green_behind, 0);

  // The env picture has the road only: every pixel grey, no ego.
  const cv::Mat env_png = written("bev-demo-env.png", r.env(scene.frame.ego.pose));
  int coloured = 0;
  for (int v = 0; v < env_png.rows; ++v)
    for (int u = 0; u < env_png.cols; ++u) coloured += !is_grey(env_png.at<cv::Vec3b>(v, u));
  EXPECT_EQ(coloured, 0);

  // From the junction centre facing north-east, and from the north approach facing south: the ego
  // stays at its pixel, and the road under it is drivable.
  Frame centre = scene.frame;
  centre.ego.pose = Pose{500.0, 300.0, M_PI / 4};
  EXPECT_EQ(px(written("bev-demo-centre.png", r.full(centre)), ego_u, ego_v), magenta);
  Frame north = scene.frame;
  north.ego.pose = Pose{495.2, 345.0, -M_PI / 2};
  const Bev north_bev = r.full(north);
  EXPECT_EQ(px(written("bev-demo-north.png", north_bev), ego_u, ego_v), magenta);
  EXPECT_GE(north_bev.at(Bev::kRoad, ego_v, ego_u), c.drivable);
}

}  // namespace
}  // namespace bevsim
