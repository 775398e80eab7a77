// The pre-training dataset: labels, motions and rasters against hand computations on a hand-made
// log over the intersection network, the split by scene, deterministic shuffling, the threaded
// loader's order, and the no-future-leak property of the decision inputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "agent/dataset.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/log/log.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace bevsim::agent {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kK = 4;           // context steps in these tests
constexpr int kPx = 64;         // BEV size in these tests (1.75 m/px)
constexpr int kRunFrames = 60;  // frames per hand-made run

const std::string& network_path() {
  static const std::string path =
      std::string(BEVSIM_SOURCE_DIR) + "/scenarios/intersection/intersection.net.xml";
  return path;
}

std::string fresh_path(const std::string& name) {
  const fs::path dir = bevsim::test::test_tmp_dir("dataset_test");
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".db")).string();
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
  return path;
}

Actor make_actor(const std::string& id, ActorKind kind, double x, double y, double yaw,
                 double speed) {
  Actor a;
  a.id = id;
  a.kind = kind;
  a.pose = {x, y, yaw};
  a.speed = speed;
  if (kind != ActorKind::vehicle) a.length = a.width = 0.6;
  return a;
}

// Run frame i of a hand-made run on the intersection network: the ego drives east on
// left0A0_1 weaving a little (so that the ego frame rotates), "veh2" follows it from frame 5 on,
// "veh1" comes the other way, a pedestrian waits at the crosswalk, and the ego's lane signal turns
// green at frame 30. With `perturb_after` >= 0, every state after that frame is moved.
Frame run_frame(int i, double phase, int perturb_after = -1) {
  Frame f;
  f.t = 3.0 + 0.1 * i;
  const double s = 0.8 * i;
  f.ego = make_actor("ego", ActorKind::vehicle, 40.0 + s, 145.2 + 1.5 * std::sin(0.05 * i + phase),
                     0.15 * std::sin(0.07 * i + phase), 8.0 + 0.02 * i);
  f.actors.push_back(
      make_actor("ped1", ActorKind::pedestrian, 137.0, 139.0 + 0.05 * i, M_PI / 2, 0.5));
  f.actors.push_back(make_actor("veh1", ActorKind::vehicle, 250.0 - 0.6 * i, 154.8, M_PI, 6.0));
  if (i >= 5)
    f.actors.push_back(
        make_actor("veh2", ActorKind::vehicle, 28.0 + s, 145.2, 0.02 * (i - 5), 7.5));
  f.signals.push_back({"left0A0_1", i < 30 ? SignalColor::red : SignalColor::green});
  if (perturb_after >= 0 && i > perturb_after) {
    std::vector<Actor*> everyone{&f.ego};
    for (Actor& a : f.actors) everyone.push_back(&a);
    for (Actor* a : everyone) {
      a->pose.x += 3.0;
      a->pose.y -= 2.0;
      a->pose.yaw = wrap_angle(a->pose.yaw + 0.3);
      a->speed += 1.5;
    }
    f.actors.push_back(
        make_actor("veh9", ActorKind::vehicle, f.ego.pose.x + 12.0, f.ego.pose.y, 0.0, 5.0));
    f.signals[0].color = SignalColor::yellow;
  }
  return f;
}

struct RunSpec {
  RunSpec(std::string scenario_, std::int64_t seed_, double phase_, int perturb_after_ = -1,
          std::string network_hash_ = "", double dt_ = 0.1)
      : scenario(std::move(scenario_)),
        seed(seed_),
        phase(phase_),
        perturb_after(perturb_after_),
        network_hash(std::move(network_hash_)),
        dt(dt_) {}
  std::string scenario;
  std::int64_t seed;
  double phase;              // shifts the ego's weaving, so that runs differ
  int perturb_after;         // >= 0: every state after this run frame is moved
  std::string network_hash;  // empty: the real hash
  double dt;                 // s
};

// Writes runs to a new log, each with three scenes: ego [0, n-1], veh1 [0, n-1], veh2 [5, n-1].
std::string write_log(const std::string& name, const std::vector<RunSpec>& runs) {
  const std::string path = fresh_path(name);
  LogWriter writer = LogWriter::open(path);
  for (const RunSpec& spec : runs) {
    RunInfo info{spec.scenario, spec.seed, network_path(),
                 spec.network_hash.empty() ? file_hash(network_path()) : spec.network_hash,
                 spec.dt};
    writer.begin_run(info);
    for (int i = 0; i < kRunFrames; ++i) {
      Frame f = run_frame(i, spec.phase, spec.perturb_after);
      f.t = 3.0 + spec.dt * i;
      writer.add_frame(f);
    }
    writer.add_scene({"ego", 0, kRunFrames - 1});
    writer.add_scene({"veh1", 0, kRunFrames - 1});
    writer.add_scene({"veh2", 5, kRunFrames - 1});
    writer.commit_run();
  }
  return path;
}

DatasetConfig small_config() {
  DatasetConfig config;
  config.context_steps = kK;
  config.bev_size = kPx;
  config.val_fraction = 0.0;
  return config;
}

// The pose of `id` at run frame i, as the test wrote it.
Pose pose_of(const std::string& id, int i, double phase) {
  const Frame f = run_frame(i, phase);
  if (f.ego.id == id) return f.ego.pose;
  for (const Actor& a : f.actors)
    if (a.id == id) return a.pose;
  ADD_FAILURE() << id << " not in run frame " << i;
  return {};
}

double speed_of(const std::string& id, int i, double phase) {
  const Frame f = run_frame(i, phase);
  if (f.ego.id == id) return f.ego.speed;
  for (const Actor& a : f.actors)
    if (a.id == id) return a.speed;
  return NAN;
}

// (x, y) of world point p in the body frame of `origin`, written out by hand.
std::pair<double, double> in_frame_of(const Pose& origin, const Pose& p) {
  const double dx = p.x - origin.x, dy = p.y - origin.y;
  const double c = std::cos(origin.yaw), s = std::sin(origin.yaw);
  return {c * dx + s * dy, -s * dx + c * dy};
}

std::size_t scene_index(const Dataset& d, const std::string& scenario, const std::string& ego) {
  for (std::size_t i = 0; i < d.scenes().size(); ++i)
    if (d.scenes()[i].meta.scenario == scenario && d.scenes()[i].meta.ego_id == ego) return i;
  ADD_FAILURE() << "no scene " << scenario << "/" << ego;
  return 0;
}

bool same_floats(const std::vector<float>& a, std::size_t a0, const std::vector<float>& b,
                 std::size_t b0, std::size_t n) {
  return a0 + n <= a.size() && b0 + n <= b.size() &&
         std::memcmp(a.data() + a0, b.data() + b0, n * sizeof(float)) == 0;
}

bool same_sample(const GptSample& a, const GptSample& b) {
  return a.bev == b.bev && a.motion == b.motion && a.waypoints == b.waypoints &&
         a.next_bev == b.next_bev && a.next_env == b.next_env;
}

class DatasetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = new std::string(
        write_log("main", {{"intersection-01", 1, 0.0}, {"intersection-02", 2, 0.7}}));
    dataset_ = new Dataset(Dataset::open({*log_}, small_config()));
    const RoadMap map = load_road_map(network_path());
    raster_ = new BevRasterizer(map, bev_config_for_size(kPx));
  }
  static void TearDownTestSuite() {
    delete raster_;
    delete dataset_;
    delete log_;
  }
  static std::string* log_;
  static Dataset* dataset_;
  static BevRasterizer* raster_;
};
std::string* DatasetTest::log_ = nullptr;
Dataset* DatasetTest::dataset_ = nullptr;
BevRasterizer* DatasetTest::raster_ = nullptr;

TEST(BevConfigForSize, KeepsThe112MetreFieldOfView) {
  const BevConfig big = bev_config_for_size(224);
  EXPECT_EQ(big.width_px, 224);
  EXPECT_EQ(big.height_px, 224);
  EXPECT_DOUBLE_EQ(big.pixel_size_m, 0.5);
  EXPECT_DOUBLE_EQ(bev_config_for_size(64).pixel_size_m, 1.75);
  EXPECT_DOUBLE_EQ(bev_config_for_size(64).ego_u_frac, 0.25);
  EXPECT_NO_THROW(bev_config_for_size(64).validate());
  EXPECT_THROW(bev_config_for_size(4), Error);
}

TEST(DatasetConfig, ValidateNamesTheField) {
  DatasetConfig c;
  c.stride = 0;
  try {
    c.validate();
    FAIL() << "stride 0 accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("DatasetConfig.stride"));
  }
  c = DatasetConfig{};
  c.val_fraction = 1.5;
  EXPECT_THROW(c.validate(), Error);
  c = DatasetConfig{};
  c.context_steps = 0;
  EXPECT_THROW(c.validate(), Error);
}

TEST_F(DatasetTest, EnumeratesEveryEndFrameWithFullHistoryAndFuture) {
  const Dataset& d = *dataset_;
  ASSERT_EQ(d.scenes().size(), 6u);
  EXPECT_TRUE(d.samples(Split::val).empty());
  std::map<std::size_t, std::vector<std::int64_t>> ends;
  for (const SampleRef& r : d.samples(Split::train)) ends[r.scene].push_back(r.end);
  const std::size_t veh2 = scene_index(d, "intersection-01", "veh2");
  const std::size_t ego = scene_index(d, "intersection-01", "ego");
  // ego: 60 frames, t in [K-1, 59-40] = [3, 19]; veh2: 55 frames, t in [3, 14].
  ASSERT_EQ(ends[ego].size(), 17u);
  EXPECT_EQ(ends[ego].front(), kK - 1);
  EXPECT_EQ(ends[ego].back(), kRunFrames - 1 - 40);
  ASSERT_EQ(ends[veh2].size(), 12u);
  EXPECT_EQ(ends[veh2].back(), 54 - 40);

  DatasetConfig strided = small_config();
  strided.stride = 5;
  const Dataset s = Dataset::open({*log_}, strided);
  std::vector<std::int64_t> ego_ends;
  for (const SampleRef& r : s.samples(Split::train))
    if (r.scene == ego) ego_ends.push_back(r.end);
  EXPECT_EQ(ego_ends, (std::vector<std::int64_t>{3, 8, 13, 18}));
}

TEST_F(DatasetTest, WaypointsAreTheLoggedFutureInTheEgoFrame) {
  SampleBuilder builder(*dataset_);
  // veh2's scene starts at run frame 5, so scene frame j is run frame j + 5.
  for (const auto& [scenario, ego, first, phase] :
       {std::make_tuple("intersection-01", "ego", 0, 0.0),
        std::make_tuple("intersection-02", "veh2", 5, 0.7)}) {
    SCOPED_TRACE(std::string(scenario) + "/" + ego);
    const std::int64_t t = 9;
    const GptSample s = builder.build({scene_index(*dataset_, scenario, ego), t});
    ASSERT_EQ(s.steps(), kK);
    ASSERT_EQ(s.waypoints.size(), static_cast<std::size_t>(kK * 40 * 2));
    for (int k = 0; k < kK; ++k) {
      const int j = first + static_cast<int>(t) - kK + 1 + k;  // run frame of step k
      const Pose now = pose_of(ego, j, phase);
      for (int i = 0; i < 40; ++i) {
        const auto [x, y] = in_frame_of(now, pose_of(ego, j + 1 + i, phase));
        EXPECT_NEAR(s.waypoints[(k * 40 + i) * 2], x, 1e-4) << "k " << k << " i " << i;
        EXPECT_NEAR(s.waypoints[(k * 40 + i) * 2 + 1], y, 1e-4) << "k " << k << " i " << i;
      }
    }
    // The weaving makes the ego frame differ from the world frame: the labels are not plain
    // world offsets (this would pass with a missing rotation otherwise).
    const Pose p0 = pose_of(ego, first + static_cast<int>(t), phase);
    const Pose p40 = pose_of(ego, first + static_cast<int>(t) + 40, phase);
    if (std::abs(p0.yaw) > 0.01) {
      EXPECT_GT(std::abs(s.waypoints[((kK - 1) * 40 + 39) * 2 + 1] - (p40.y - p0.y)), 0.05);
    }
  }
}

TEST_F(DatasetTest, MotionIsTheNextPoseInTheEgoFrameAndTheNextSpeed) {
  SampleBuilder builder(*dataset_);
  const std::int64_t t = 15;
  const GptSample s = builder.build({scene_index(*dataset_, "intersection-01", "ego"), t});
  for (int k = 0; k < kK; ++k) {
    const int j = static_cast<int>(t) - kK + 1 + k;
    const Pose now = pose_of("ego", j, 0.0), next = pose_of("ego", j + 1, 0.0);
    const auto [dx, dy] = in_frame_of(now, next);
    EXPECT_NEAR(s.motion[k * 4 + 0], dx, 1e-5);
    EXPECT_NEAR(s.motion[k * 4 + 1], dy, 1e-5);
    EXPECT_NEAR(s.motion[k * 4 + 2], next.yaw - now.yaw, 1e-6);
    EXPECT_NEAR(s.motion[k * 4 + 3], speed_of("ego", j + 1, 0.0), 1e-5);
    EXPECT_GT(s.motion[k * 4 + 0], 0.7);  // 0.8 m a tick forward: this is one tick, not 4 s
    EXPECT_LT(s.motion[k * 4 + 0], 0.9);
  }
}

TEST_F(DatasetTest, RastersAreTheRasterizersAtEachFramesPose) {
  const LogReader reader = LogReader::open(*log_);
  const std::size_t scene = scene_index(*dataset_, "intersection-01", "veh2");
  const std::vector<Frame> frames = reader.read_scene_frames(dataset_->scenes()[scene].meta.id);
  SampleBuilder builder(*dataset_);
  const std::int64_t t = 12;
  const GptSample s = builder.build({scene, t});
  const std::size_t plane = kPx * kPx, bev_floats = 3 * plane;
  ASSERT_EQ(s.bev.size(), kK * bev_floats);
  ASSERT_EQ(s.next_bev.size(), kK * bev_floats);
  ASSERT_EQ(s.next_env.size(), kK * plane);
  for (int k = 0; k < kK; ++k) {
    SCOPED_TRACE(k);
    const Frame& now = frames[t - kK + 1 + k];
    const Frame& next = frames[t - kK + 2 + k];
    ASSERT_EQ(now.ego.id, "veh2");
    const Bev bev = raster_->full(now, now.ego.pose);
    const Bev next_bev = raster_->full(next, next.ego.pose);
    const Bev next_env = raster_->env(next.ego.pose);
    EXPECT_TRUE(same_floats(s.bev, k * bev_floats, bev.data, 0, bev_floats));
    EXPECT_TRUE(same_floats(s.next_bev, k * bev_floats, next_bev.data, 0, bev_floats));
    EXPECT_TRUE(same_floats(s.next_env, k * plane, next_env.data, 0, plane));
    // Not vacuous: the road and the actors are in view, and consecutive frames differ.
    EXPECT_GT(*std::max_element(next_env.channel(Bev::kRoad), next_env.channel(Bev::kRoad) + plane),
              0.3f);
    EXPECT_GT(*std::max_element(bev.channel(Bev::kActors), bev.channel(Bev::kActors) + plane),
              0.9f);
    EXPECT_FALSE(same_floats(s.bev, k * bev_floats, next_bev.data, 0, bev_floats));
  }
}

TEST_F(DatasetTest, NoDecisionInputDependsOnStatesAfterTheEndFrame) {
  const int t = 15;  // ego scene starts at run frame 0, so scene frame t is run frame t
  const std::string clean = write_log("leak_clean", {{"intersection-01", 1, 0.0}});
  const std::string moved = write_log("leak_moved", {{"intersection-01", 1, 0.0, t}});
  const Dataset a = Dataset::open({clean}, small_config());
  const Dataset b = Dataset::open({moved}, small_config());
  const GptSample sa = SampleBuilder(a).build({scene_index(a, "intersection-01", "ego"), t});
  const GptSample sb = SampleBuilder(b).build({scene_index(b, "intersection-01", "ego"), t});
  // The inputs of the decision at t: BEVs of frames <= t and the motions a_{t-K+1} .. a_{t-1}.
  EXPECT_EQ(sa.bev, sb.bev);
  EXPECT_TRUE(same_floats(sa.motion, 0, sb.motion, 0, (kK - 1) * 4));
  // What is allowed to (and here must) change: a_t, the labels and the next-frame targets.
  EXPECT_FALSE(same_floats(sa.motion, (kK - 1) * 4, sb.motion, (kK - 1) * 4, 4));
  EXPECT_NE(sa.waypoints, sb.waypoints);
  EXPECT_NE(sa.next_bev, sb.next_bev);
  // The earlier steps' labels reach past t too (j + 40 > t).
  EXPECT_FALSE(same_floats(sa.waypoints, 0, sb.waypoints, 0, 80));
}

TEST(DatasetSplit, IsByScenePureAndStable) {
  const std::string log_a = write_log("split_a", {{"intersection-01", 1, 0.0},
                                                  {"intersection-02", 2, 0.3},
                                                  {"merge-01", 1, 0.5},
                                                  {"merge-02", 7, 0.9}});
  const std::string log_b =
      write_log("split_b", {{"intersection-05", 3, 0.2}, {"roundabout", 4, 0.4}});
  DatasetConfig config = small_config();
  config.val_fraction = 0.5;
  const Dataset one = Dataset::open({log_a}, config);
  const Dataset two = Dataset::open({log_b, log_a}, config);

  using Identity = std::tuple<std::string, std::int64_t, std::string>;
  auto sides = [](const Dataset& d) {
    std::map<Identity, std::set<Split>> by_scene;
    for (Split split : {Split::train, Split::val})
      for (const SampleRef& r : d.samples(split)) {
        const SceneMeta& m = d.scenes()[r.scene].meta;
        by_scene[{m.scenario, m.seed, m.ego_id}].insert(split);
        EXPECT_EQ(d.scenes()[r.scene].split, split);
      }
    return by_scene;
  };
  const auto s1 = sides(one), s2 = sides(two);
  ASSERT_EQ(s1.size(), 12u);
  std::size_t val_scenes = 0;
  for (const auto& [id, set] : s1) {
    EXPECT_EQ(set.size(), 1u) << std::get<0>(id) << "/" << std::get<2>(id) << " is on both sides";
    val_scenes += set.count(Split::val);
    // Adding log_b did not move the scene.
    ASSERT_TRUE(s2.count(id));
    EXPECT_EQ(s2.at(id), set);
    EXPECT_EQ(split_of_scene(std::get<0>(id), std::get<1>(id), std::get<2>(id), config),
              *set.begin());
  }
  EXPECT_GT(val_scenes, 0u);
  EXPECT_LT(val_scenes, 12u);

  // A held-out family goes to val entirely, whatever the hash says.
  DatasetConfig held = small_config();
  held.val_families = {"merge"};
  const Dataset h = Dataset::open({log_a}, held);
  for (Split split : {Split::train, Split::val})
    for (const SampleRef& r : h.samples(split))
      EXPECT_EQ(split == Split::val, scenario_family(h.scenes()[r.scene].meta.scenario) == "merge");
  EXPECT_EQ(h.samples(Split::val).size(),
            h.samples(Split::train).size());  // 2 runs each, same lengths
}

TEST(DatasetSplit, HashSplitFollowsTheFractionAndTheSplitSeed) {
  DatasetConfig config;
  config.val_fraction = 0.25;
  int val = 0, moved = 0;
  DatasetConfig other = config;
  other.split_seed = 99;
  for (int i = 0; i < 2000; ++i) {
    const std::string ego = "veh" + std::to_string(i);
    const Split s = split_of_scene("town-03", 11, ego, config);
    val += s == Split::val;
    moved += s != split_of_scene("town-03", 11, ego, other);
  }
  EXPECT_GT(val, 400);  // 2000 * 0.25 = 500
  EXPECT_LT(val, 600);
  EXPECT_GT(moved, 300);  // another split seed is another split
  config.val_fraction = 0.0;
  EXPECT_EQ(split_of_scene("town-03", 11, "veh1", config), Split::train);
  config.val_fraction = 1.0;
  EXPECT_EQ(split_of_scene("town-03", 11, "veh1", config), Split::val);
}

TEST(DatasetShuffle, IsADeterministicPermutationBySeed) {
  std::vector<SampleRef> refs;
  for (std::size_t s = 0; s < 5; ++s)
    for (std::int64_t t = 0; t < 20; ++t) refs.push_back({s, t});
  const auto a = shuffled(refs, 42), b = shuffled(refs, 42), c = shuffled(refs, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, refs);
  auto sorted = a;
  std::sort(sorted.begin(), sorted.end(), [](const SampleRef& x, const SampleRef& y) {
    return std::tie(x.scene, x.end) < std::tie(y.scene, y.end);
  });
  EXPECT_EQ(sorted, refs);
  // Pinned so that a change of generator (which would silently change every training run's
  // order) shows up here.
  const auto small = shuffled({{0, 0}, {0, 1}, {0, 2}, {0, 3}}, 7);
  std::vector<std::int64_t> ends;
  for (const SampleRef& r : small) ends.push_back(r.end);
  EXPECT_EQ(ends, (std::vector<std::int64_t>{1, 2, 0, 3}));  // checked with a Python SplitMix64
}

TEST_F(DatasetTest, LoaderOrderDoesNotDependOnThreads) {
  const std::vector<SampleRef> all = shuffled(dataset_->samples(Split::train), 5);
  const std::vector<SampleRef> order(all.begin(), all.begin() + 14);
  SampleBuilder builder(*dataset_);
  std::vector<GptSample> want;
  for (const SampleRef& r : order) want.push_back(builder.build(r));

  for (const LoaderOptions options :
       {LoaderOptions{1, 0}, LoaderOptions{3, 2}, LoaderOptions{3, 0}}) {
    SCOPED_TRACE(::testing::Message()
                 << options.threads << " threads, prefetch " << options.prefetch);
    DatasetLoader loader(*dataset_, order, options);
    EXPECT_EQ(loader.size(), order.size());
    const std::vector<GptSample> first = loader.next_batch(5);
    ASSERT_EQ(first.size(), 5u);
    EXPECT_EQ(loader.position(), 5u);
    std::vector<GptSample> got = first;
    // Handing samples back must not change later ones: their buffers are reused, not merged.
    for (GptSample s : first) loader.recycle(std::move(s));
    while (std::optional<GptSample> s = loader.next()) {
      got.push_back(*s);
      if (options.threads > 1) loader.recycle(std::move(*s));
    }
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_TRUE(same_sample(got[i], want[i])) << "sample " << i;
    EXPECT_FALSE(loader.next().has_value());
    EXPECT_TRUE(loader.next_batch(3).empty());
  }
}

TEST_F(DatasetTest, LoaderStopsEarlyAndReportsBadSamplesInOrder) {
  {
    DatasetLoader loader(*dataset_, dataset_->samples(Split::train), LoaderOptions{3, 4});
    ASSERT_TRUE(loader.next().has_value());
  }  // destroyed with most samples unread: must join without hanging
  const SampleRef good = dataset_->samples(Split::train)[0];
  const SampleRef bad{good.scene, 1000};  // past the end of the scene
  DatasetLoader loader(*dataset_, {good, bad, good}, LoaderOptions{2, 0});
  EXPECT_TRUE(loader.next().has_value());
  try {
    loader.next();
    FAIL() << "a bad sample was returned";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("dataset sample 1"));
    EXPECT_THAT(e.what(), HasSubstr("end frame 1000"));
  }
  EXPECT_TRUE(loader.next().has_value());  // the loader goes on after the bad one
  EXPECT_FALSE(loader.next().has_value());
}

TEST(DatasetErrors, RefusesAChangedNetworkNamingLogSceneAndNetwork) {
  const std::string log =
      write_log("bad_hash", {{"intersection-01", 1, 0.0, -1, "0000000000000000"}});
  try {
    Dataset::open({log}, small_config());
    FAIL() << "a network with another hash was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(log));
    EXPECT_THAT(e.what(), HasSubstr("scene 1"));
    EXPECT_THAT(e.what(), HasSubstr(network_path()));
  }
}

TEST(DatasetErrors, RefusesOtherTicksMissingLogsAndBadWindows) {
  const std::string log = write_log("dt02", {{"intersection-01", 1, 0.0, -1, "", 0.2}});
  try {
    Dataset::open({log}, small_config());
    FAIL() << "dt 0.2 accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(log));
    EXPECT_THAT(e.what(), HasSubstr("dt"));
  }
  EXPECT_THROW(Dataset::open({fresh_path("missing")}, small_config()), Error);
  EXPECT_THROW(Dataset::open({}, small_config()), Error);

  const RoadMap map = load_road_map(network_path());
  BevRasterizer raster(map, bev_config_for_size(kPx));
  std::vector<Frame> window(kK + 39);
  for (int i = 0; i < kK + 39; ++i) window[i] = run_frame(i, 0.0);
  GptSample out;
  EXPECT_THROW(make_gpt_sample(window, kK, raster, out), Error);
  window.push_back(run_frame(kK + 39, 0.0));
  EXPECT_NO_THROW(make_gpt_sample(window, kK, raster, out));
  EXPECT_EQ(out.steps(), kK);
}

}  // namespace
}  // namespace bevsim::agent
