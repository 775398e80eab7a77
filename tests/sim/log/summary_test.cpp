// `bevsim logs info`: scenario families and the summary of a log.
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <filesystem>

#include "sim/log/log.hpp"

namespace bevsim {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioFamily, StripsATrailingSeparatorAndDigits) {
  EXPECT_EQ(scenario_family("merge-03"), "merge");
  EXPECT_EQ(scenario_family("town_12"), "town");
  EXPECT_EQ(scenario_family("four-way_stop-7"), "four-way_stop");
  EXPECT_EQ(scenario_family("roundabout"), "roundabout");
  EXPECT_EQ(scenario_family("lane2"), "lane2");    // digits without a separator
  EXPECT_EQ(scenario_family("merge-"), "merge-");  // a separator without digits
  EXPECT_EQ(scenario_family("merge-0a"), "merge-0a");
  EXPECT_EQ(scenario_family("-3"), "-3");  // nothing before the separator
  EXPECT_EQ(scenario_family(""), "");
}

// A run of `n` frames 0.1 s apart with actors "a" and "b" throughout.
void write_run(LogWriter& w, const std::string& scenario, int n,
               const std::vector<SceneInfo>& scenes) {
  w.begin_run(RunInfo{scenario, 1, "net.xml", "00", 0.1});
  for (int i = 0; i < n; ++i) {
    Frame f;
    f.t = i * 0.1;
    f.ego.id = "a";
    Actor b;
    b.id = "b";
    f.actors.push_back(b);
    w.add_frame(f);
  }
  for (const SceneInfo& s : scenes) w.add_scene(s);
  w.commit_run();
}

TEST(LogSummary, CountsScenesHoursAndFramesPerFamily) {
  const fs::path dir = bevsim::test::test_tmp_dir("log_summary_test");
  fs::create_directories(dir);
  const std::string path = (dir / "summary.db").string();
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, "merge-01", 301, {{"a", 0, 300}, {"b", 0, 100}});
    write_run(w, "merge_02", 51, {{"a", 0, 50}});
    write_run(w, "roundabout", 11, {{"b", 5, 10}});
    write_run(w, "no-scenes-1", 11, {});
  }
  const LogSummary s = summarize_log(LogReader::open(path));
  EXPECT_EQ(s.scene_count, 4);
  EXPECT_EQ(s.run_count, 3);
  EXPECT_EQ(s.scene_frames, 301 + 101 + 51 + 6);
  // Durations: 30 s + 10 s + 5 s + 0.5 s.
  EXPECT_NEAR(s.driving_hours, 45.5 / 3600.0, 1e-12);
  ASSERT_EQ(s.families.size(), 2u);
  const auto& merge = s.families.at("merge");
  EXPECT_EQ(merge.scenes, 3);
  EXPECT_EQ(merge.frames, 301 + 101 + 51);
  EXPECT_NEAR(merge.hours, 45.0 / 3600.0, 1e-12);
  EXPECT_EQ(s.families.at("roundabout").frames, 6);
}

}  // namespace
}  // namespace bevsim
