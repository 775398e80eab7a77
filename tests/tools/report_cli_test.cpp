// End to end through the CLI: `bevsim run` on a real scenario under two policies, then
// `bevsim report` over both, with the road map drawn from SUMO under the trajectories.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
using bevsim::test::run_bevsim;
namespace fs = std::filesystem;

const std::string kRoot = BEVSIM_SOURCE_DIR;

std::string tmp(const std::string& name) {
  const std::string p = bevsim::test::test_path("report_cli", name);
  fs::remove_all(p);
  return p;
}

TEST(ReportCli, RunsThenReportsWithTheRoadMap) {
  const std::string cv = tmp("cv"), expert = tmp("expert"), out = tmp("report");
  const std::string scenario = kRoot + "/scenarios/intersection/intersection.yaml";
  ASSERT_EQ(run_bevsim("run " + scenario + " --policy cv --duration 6 --out " + cv, cv + ".log"), 0) << bevsim::read_file(cv + ".log");
  ASSERT_EQ(run_bevsim("run " + scenario + " --policy expert --duration 6 --out " + expert, expert + ".log"), 0)
      << bevsim::read_file(expert + ".log");
  ASSERT_EQ(run_bevsim("report " + cv + "/results.json " + expert + "/results.json --out " + out, out + ".log"), 0)
      << bevsim::read_file(out + ".log");
  for (const char* f : {"report.md", "index.html", "summary.csv", "scenarios.csv", "plots/scenario-intersection-s1.png"})
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
  const std::string md = bevsim::read_file(out + "/report.md");
  EXPECT_NE(md.find("| intersection | 1 | cv | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| intersection | 1 | expert | ok |"), std::string::npos) << md;
  EXPECT_EQ(md.find("map unavailable"), std::string::npos) << md;
  EXPECT_EQ(bevsim::read_file(out + "/scenarios.csv").rfind("policy,scenario,seed,status", 0), 0u);

  // The map was drawn: a good share of the picture is road (the drivable grey 150 or junction 140).
  const cv::Mat picture = cv::imread(out + "/plots/scenario-intersection-s1.png");
  ASSERT_FALSE(picture.empty());
  int road = 0;
  for (int y = 0; y < picture.rows; ++y)
    for (int x = 0; x < picture.cols; ++x) {
      const cv::Vec3b p = picture.at<cv::Vec3b>(y, x);
      road += (p == cv::Vec3b(150, 150, 150)) || (p == cv::Vec3b(140, 140, 140));
    }
  EXPECT_GT(road, picture.rows * picture.cols / 20) << "road pixels: " << road;
}

TEST(ReportCli, BadInputExitsTwoNamingTheFile) {
  const std::string out = tmp("bad");
  EXPECT_EQ(run_bevsim("report /nonexistent/results.json --out " + out, out + ".log"), 2);
  const std::string log = bevsim::read_file(out + ".log");
  EXPECT_NE(log.find("bevsim: error: /nonexistent/results.json: results file not found"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

// A trajectory whose scenario_file names another scenario is not drawn on that one's roads
// (found by the ninth hostile run: the picture showed highway's map under a redlight_queue run).
TEST(ReportCli, ATrajectoryNamingAnotherScenarioGetsNoMap) {
  const std::string run = tmp("other-map"), out = tmp("other-map-report");
  ASSERT_EQ(run_bevsim("run " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --policy cv --duration 2 --out " + run,
                       run + ".log"),
            0)
      << bevsim::read_file(run + ".log");
  const std::string trajectory = run + "/trajectories/redlight_queue-s1.json";
  std::string text = bevsim::read_file(trajectory);
  const std::string own = kRoot + "/scenarios/redlight_queue/redlight_queue.yaml";
  ASSERT_NE(text.find(own), std::string::npos) << text.substr(0, 300);
  text.replace(text.find(own), own.size(), kRoot + "/scenarios/highway/highway.yaml");
  bevsim::write_file_atomic(trajectory, text);
  ASSERT_EQ(run_bevsim("report " + run + "/results.json --out " + out, out + ".log"), 0) << bevsim::read_file(out + ".log");
  const std::string md = bevsim::read_file(out + "/report.md");
  EXPECT_NE(md.find("highway/highway.yaml is scenario `highway`, not `redlight_queue`"), std::string::npos) << md;
}

}  // namespace
