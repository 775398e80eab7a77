// Every policy on real OpenStreetMap networks (scenarios/osm/, imported with netconvert, with
// randomTrips traffic; ctest's fixture `osm_set` makes them with `tools/make-scenarios.sh osm`).
// OSM junctions have internal lanes shorter than a car, on which SUMO 1.15 used to abort the
// closed-loop pass (MSVehicle::getBackPositionOnLane); none may abort or fail now.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
using bevsim::test::run_bevsim;

const std::string kRoot = BEVSIM_SOURCE_DIR;
const std::string kSuite = std::string(BEVSIM_OSM_SET) + "/suite.yaml";

// Runs the OSM set for `duration_s` with `policy` and returns its results.json.
nlohmann::json run_osm(const std::string& policy, const std::string& extra, const std::string& name) {
  const std::string out = bevsim::test::test_path("osm_cli", name);
  const int rc = run_bevsim("run " + kSuite + " --policy " + policy + " --duration 40 -j 2 " + extra + " --out " + out,
                            out + ".log");
  EXPECT_EQ(rc, 0) << bevsim::read_file(out + ".log");
  if (!std::filesystem::exists(out + "/results.json")) return {};
  return nlohmann::json::parse(bevsim::read_file(out + "/results.json"));
}

double metric(const nlohmann::json& scenario, const std::string& key) {
  return scenario["metrics"].value(key, std::numeric_limits<double>::quiet_NaN());
}

void expect_every_scenario_ran(const nlohmann::json& doc, const std::string& policy) {
  ASSERT_TRUE(doc.contains("scenarios")) << policy;
  EXPECT_GE(doc["scenarios"].size(), 6u);
  for (const auto& s : doc["scenarios"]) {
    EXPECT_EQ(s["status"], "ok") << policy << " " << s["name"] << ": " << s.value("error", "");
    EXPECT_GT(s["ticks"].get<int>(), 0) << policy << " " << s["name"];
  }
}

class OsmPolicy : public testing::TestWithParam<const char*> {};

TEST_P(OsmPolicy, RunsEveryMapWithoutAnAbort) {
  std::string policy = GetParam();
  if (policy == "gpt") policy = "gpt:" + kRoot + "/agent/models/bevgpt-small.pt";
  expect_every_scenario_ran(run_osm(policy, "", GetParam()), policy);
}

INSTANTIATE_TEST_SUITE_P(Policies, OsmPolicy, testing::Values("expert", "idm", "cv", "gpt"));

// `track` with a replayed background on the OSM maps: no abort and no collision. Where the
// planner accepts the reference's motion it retraces it (L2 near 0); at the sharp corners of
// OSM junctions and at SUMO's sideways slides while standing it does not (docs/DESIGN.md,
// "What the planner cannot follow"), so L2 and ORda are measured, not bounded, here.
TEST(Osm, TrackWithReplayedBackgroundRunsWithoutACollision) {
  const nlohmann::json doc = run_osm("track", "--background replay", "track-replay");
  expect_every_scenario_ran(doc, "track");
  int retraced = 0;
  for (const auto& s : doc["scenarios"]) {
    EXPECT_EQ(metric(s, "CR@full"), 0.0) << s["name"];
    if (metric(s, "L2@full") < 0.5) ++retraced;
  }
  EXPECT_GE(retraced, 3) << "most maps are retraced";
}

}  // namespace
