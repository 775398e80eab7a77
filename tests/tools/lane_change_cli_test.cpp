// Lane changes take time in every recording (issue 12, item 1): `bevsim record` on the scenario
// library's smoke suite and on a generated family (ctest's fixture `family_set`, made with
// `tools/make-scenarios.sh family`) gives logs in which no vehicle steps sideways by more than
// 0.3 m in one tick. The same family with SUMO's instantaneous lane changes
// (`--lanechange.duration 0` in a scenario's sumo_args) breaks that bound, so the check can fail.
//
// "Sideways" for the step from tick k-1 to tick k is the smaller of its parts perpendicular to
// SUMO's heading (the mean over the tick) and perpendicular to the step before it; only steps
// whose heading turns by less than 5 degrees count. An instantaneous lane change keeps the
// heading and jumps a lane width, and is large in both. Neither part alone would do:
//  - during a lane change SUMO reports the heading tilted by up to 7.5 degrees (15 degrees per
//    second times the completion; the motion's own tilt at 29 m/s is 1.6 degrees), so the
//    first part reaches 0.3 m on the highway;
//  - steps right after a junction exit swing the centre (front bumper minus half the length
//    along a heading that snaps from the junction's internal lane to the next lane), so the
//    second part does; the steps of the exit itself turn by more than 5 degrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/log/log.hpp"
#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
using bevsim::test::run_bevsim;

const std::string kRoot = BEVSIM_SOURCE_DIR;
const std::string kFamily = BEVSIM_FAMILY_SET;

struct SidewaysSteps {
  long steps = 0;         // ticks compared (heading change < 5 degrees)
  long over = 0;          // of those, sideways by more than 0.3 m
  long lane_change = 0;   // of those, sideways by 2 cm to 0.3 m: a lane change under way
  double worst_m = 0.0;   // the largest sideways step
};

double sideways_m(const bevsim::Vec2& step, double heading) {
  return std::abs(-std::sin(heading) * step.x() + std::cos(heading) * step.y());
}

SidewaysSteps sideways_steps(const std::string& db) {
  SidewaysSteps out;
  const bevsim::LogReader log = bevsim::LogReader::open(db);
  for (const bevsim::SceneMeta& scene : log.scenes()) {
    const std::vector<bevsim::Frame> frames = log.read_scene_frames(scene.id);
    for (std::size_t k = 1; k < frames.size(); ++k) {
      const bevsim::Pose& a = frames[k - 1].ego.pose;
      const bevsim::Pose& b = frames[k].ego.pose;
      const double turn = bevsim::wrap_angle(b.yaw - a.yaw);
      if (std::abs(turn) >= 5.0 * M_PI / 180.0) continue;
      const bevsim::Vec2 step = b.position() - a.position();
      double sideways = sideways_m(step, a.yaw + turn / 2);
      if (k >= 2) {
        const bevsim::Vec2 before = a.position() - frames[k - 2].ego.pose.position();
        if (before.norm() > 0.05) sideways = std::min(sideways, sideways_m(step, std::atan2(before.y(), before.x())));
      }
      ++out.steps;
      if (sideways > 0.3) ++out.over;
      if (sideways > 0.02 && sideways <= 0.3) ++out.lane_change;
      out.worst_m = std::max(out.worst_m, sideways);
    }
  }
  return out;
}

std::string record(const std::string& suite, const std::string& name) {
  const std::string db = bevsim::test::test_path("lane_change", name + ".db");
  std::filesystem::remove(db);
  const int rc = run_bevsim("record " + suite + " --egos all --duration 60 -j 2 --out " + db, db + ".log");
  EXPECT_EQ(rc, 0) << bevsim::read_file(db + ".log");
  return db;
}

TEST(LaneChanges, TakeTimeOnTheSmokeSuiteAndAGeneratedFamily) {
  for (const std::string& suite : {kRoot + "/scenarios/suites/smoke.yaml", kFamily + "/suite.yaml"}) {
    const SidewaysSteps s = sideways_steps(record(suite, std::filesystem::path(suite).stem().string()));
    EXPECT_GT(s.steps, 10000) << suite;
    EXPECT_EQ(s.over, 0) << suite << ": worst sideways step " << s.worst_m << " m";
    if (suite.rfind(kFamily, 0) == 0) {
      EXPECT_GT(s.lane_change, 100) << "the family changes lanes";
    }
  }
}

TEST(LaneChanges, InstantaneousOnesBreakTheBound) {
  // The family again, each scenario with SUMO's instantaneous lane changes.
  const std::string suite = kFamily + "/suite-instant.yaml";
  std::ofstream out(suite);
  out << "name: family-instant\nscenarios:\n";
  for (const auto& entry : std::filesystem::directory_iterator(kFamily)) {
    const std::string name = entry.path().filename().string();
    const std::filesystem::path yaml = entry.path() / (name + ".yaml");
    if (!entry.is_directory() || !std::filesystem::exists(yaml)) continue;
    std::string text = bevsim::read_file(yaml.string());
    const std::string from = "sumo_args: [--ignore-route-errors, \"true\"]";
    ASSERT_NE(text.find(from), std::string::npos) << yaml;
    text.replace(text.find(from), from.size(),
                 "sumo_args: [--ignore-route-errors, \"true\", --lanechange.duration, \"0\"]");
    std::ofstream(entry.path() / (name + "-instant.yaml")) << text;
    out << "  - " << name << "/" << name << "-instant.yaml\n";
  }
  out.close();
  const SidewaysSteps s = sideways_steps(record(suite, "family-instant"));
  EXPECT_GT(s.over, 10) << "worst sideways step " << s.worst_m << " m";
  EXPECT_GT(s.worst_m, 2.5);  // a lane width in one tick
}

}  // namespace
