// Lane changes take time in every recording (issue 12, item 1): `bevsim record` on the scenario
// library's smoke suite and on a generated family (ctest's fixture `family_set`, made with
// `tools/make-scenarios.sh family`) gives logs in which no vehicle steps sideways by more than
// 0.3 m in one tick. The same family with SUMO's instantaneous lane changes
// (`--lanechange.duration 0` in a scenario's sumo_args) breaks that bound, so the check can fail.
//
// "Sideways" is measured on the front bumper, the point that SUMO moves along its lanes. The
// logged centre trails it at half the length (sim/sumo/sumo_world.hpp), so the centre's own step
// is along its heading by construction and an instantaneous lane change would show in it only
// as a turn. The sideways part of the front's step from tick k-1 to tick k is its part
// perpendicular to the front's step before it, counted where the steps before and after it
// point the same way (they turn by less than 5 degrees): an instantaneous lane change jumps a
// lane width between two parallel steps. The corners of SUMO's junction lanes, where the
// front's path turns by up to 15 degrees in a tick and stays turned, are not lane changes.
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
  long steps = 0;         // steps compared (between two parallel ones)
  long over = 0;          // of those, sideways by more than 0.3 m
  long lane_change = 0;   // of those, sideways by 2 cm to 0.3 m: a lane change under way
  double worst_m = 0.0;   // the largest sideways step
};

double sideways_m(const bevsim::Vec2& step, double heading) {
  return std::abs(-std::sin(heading) * step.x() + std::cos(heading) * step.y());
}

bevsim::Vec2 front_bumper(const bevsim::Actor& a) { return a.pose.position() + 0.5 * a.length * a.pose.heading(); }

SidewaysSteps sideways_steps(const std::string& db) {
  SidewaysSteps out;
  const bevsim::LogReader log = bevsim::LogReader::open(db);
  for (const bevsim::SceneMeta& scene : log.scenes()) {
    const std::vector<bevsim::Frame> frames = log.read_scene_frames(scene.id);
    for (std::size_t k = 2; k + 1 < frames.size(); ++k) {
      const bevsim::Vec2 before = front_bumper(frames[k - 1].ego) - front_bumper(frames[k - 2].ego);
      const bevsim::Vec2 step = front_bumper(frames[k].ego) - front_bumper(frames[k - 1].ego);
      const bevsim::Vec2 after = front_bumper(frames[k + 1].ego) - front_bumper(frames[k].ego);
      if (before.norm() < 0.05 || after.norm() < 0.05) continue;
      const double before_heading = std::atan2(before.y(), before.x());
      const double turn = bevsim::wrap_angle(std::atan2(after.y(), after.x()) - before_heading);
      if (std::abs(turn) >= 5.0 * M_PI / 180.0) continue;
      const double sideways = sideways_m(step, before_heading);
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
