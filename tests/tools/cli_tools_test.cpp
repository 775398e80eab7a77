// The other subcommands end to end: plan, record, logs info, render, eval-open, train --resume.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
using bevsim::test::run_bevsim;
namespace fs = std::filesystem;

const std::string kRoot = BEVSIM_SOURCE_DIR;

std::string tmp(const std::string& name) { return bevsim::test::test_path("cli_tools", name); }

TEST(CliPlan, StraightLineIsOkAndBadFieldsAreNamed) {
  nlohmann::json in;
  in["initial"] = {{"x", 0.0}, {"y", 0.0}, {"vx", 10.0}, {"vy", 0.0}};
  in["dt"] = 0.1;
  in["limits"] = {{"v_max", 30.0}, {"a_max", 5.0}, {"steer_max", 0.6}, {"wheelbase", 2.7}};
  for (int k = 1; k <= 40; ++k) in["waypoints"].push_back({1.0 * k, 0.0});
  const std::string path = tmp("plan.json"), out = tmp("traj.json");
  std::ofstream(path) << in.dump();
  ASSERT_EQ(run_bevsim("plan --in " + path + " --out " + out, out + ".log"), 0) << bevsim::read_file(out + ".log");
  const auto traj = nlohmann::json::parse(bevsim::read_file(out));
  EXPECT_EQ(traj["status"], "ok");
  ASSERT_EQ(traj["samples"].size(), 41u);
  EXPECT_NEAR(traj["samples"][40]["x"].get<double>(), 40.0, 1e-9);
  EXPECT_NEAR(traj["samples"][20]["v"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(traj["cost"].get<double>(), 0.0, 1e-12);
  in["initial"].erase("vy");
  std::ofstream(path) << in.dump();
  EXPECT_EQ(run_bevsim("plan --in " + path, out + ".bad.log"), 2);
  EXPECT_NE(bevsim::read_file(out + ".bad.log").find("initial.vy"), std::string::npos)
      << bevsim::read_file(out + ".bad.log");
}

// One recorded log of the red-light scenario, shared by the tests below.
const std::string& recorded_log() {
  static const std::string db = [] {
    const std::string path = tmp("queue.db");
    fs::remove(path);
    const int rc = run_bevsim("record " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --out " + path +
                              " --egos all --min-scene-s 10",
                          path + ".log");
    EXPECT_EQ(rc, 0) << bevsim::read_file(path + ".log");
    return path;
  }();
  return db;
}

TEST(CliRecord, EveryVehicleBecomesASceneAndLogsInfoCountsThem) {
  const std::string db = recorded_log();
  const std::string log = tmp("info.log");
  ASSERT_EQ(run_bevsim("logs info " + db, log), 0);
  const std::string info = bevsim::read_file(log);
  EXPECT_NE(info.find("scenes:        7 (from 1 runs)"), std::string::npos) << info;  // 6 queued cars + the ego
  EXPECT_NE(info.find("redlight_queue"), std::string::npos);
  // Only the scenario's ego, appended to the same file: one more scene.
  ASSERT_EQ(run_bevsim("record " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --out " + db +
                       " --egos ego --min-scene-s 10",
                   log),
            0);
  ASSERT_EQ(run_bevsim("logs info " + db, log), 0);
  EXPECT_NE(bevsim::read_file(log).find("scenes:        8 (from 2 runs)"), std::string::npos)
      << bevsim::read_file(log);
  // A file that is not a log is an error that names it.
  const std::string junk = tmp("junk.db");
  std::ofstream(junk) << "not a database at all";
  EXPECT_EQ(run_bevsim("logs info " + junk, log), 2);
  EXPECT_NE(bevsim::read_file(log).find("junk.db"), std::string::npos);
}

TEST(CliRecord, TwoWorkersWriteTheSameScenesAsOne) {
  const std::string one = tmp("smoke-j1.db"), two = tmp("smoke-j2.db");
  fs::remove(one);
  fs::remove(two);
  const std::string args = " " + kRoot + "/scenarios/suites/smoke.yaml --egos all --min-scene-s 10 --duration 12";
  ASSERT_EQ(run_bevsim("record" + args + " --out " + one, one + ".log"), 0) << bevsim::read_file(one + ".log");
  ASSERT_EQ(run_bevsim("record" + args + " -j 2 --out " + two, two + ".log"), 0) << bevsim::read_file(two + ".log");
  ASSERT_EQ(run_bevsim("logs info " + one, one + ".info"), 0);
  ASSERT_EQ(run_bevsim("logs info " + two, two + ".info"), 0);
  // Same summary apart from the header line (file name and creation time).
  auto body = [](const std::string& text) { return text.substr(text.find('\n') + 1); };
  EXPECT_EQ(body(bevsim::read_file(one + ".info")), body(bevsim::read_file(two + ".info")));
  EXPECT_NE(bevsim::read_file(two + ".info").find("(from 4 runs)"), std::string::npos) << bevsim::read_file(two + ".info");
  EXPECT_FALSE(fs::exists(two + ".part-grid3-s1")) << "part files are removed after the merge";
}

TEST(CliRender, WritesFramesAndAVideo) {
  const std::string out = tmp("render");
  fs::remove_all(out);
  ASSERT_EQ(run_bevsim("render " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --out " + out +
                       " --every 50 --duration 10 --video",
                   out + ".log"),
            0)
      << bevsim::read_file(out + ".log");
  int pngs = 0, videos = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    pngs += entry.path().extension() == ".png";
    videos += entry.path().extension() == ".mp4" && fs::file_size(entry.path()) > 1000;
  }
  EXPECT_EQ(pngs, 3);  // t = 0, 5 and 10 s
  EXPECT_EQ(videos, 1);
}

TEST(CliEvalOpen, ConstantVelocityGetsEveryHorizon) {
  const std::string out = tmp("eval-cv");
  ASSERT_EQ(run_bevsim("eval-open --policy cv --data " + recorded_log() + " --split all --stride 20 --out " + out,
                   out + ".log"),
            0)
      << bevsim::read_file(out + ".log");
  const auto doc = nlohmann::json::parse(bevsim::read_file(out + "/results.json"));
  const auto& m = doc["summary"]["metrics"];
  for (const char* key : {"ADE@0.5s", "ADE@1s", "ADE@2s", "ADE@3s", "ADE@4s", "FDE@4s", "ADR@2s", "FDR@3s"})
    ASSERT_TRUE(m.contains(key)) << key;
  // The queue brakes to a stop at the red light, which constant velocity cannot foresee; and
  // errors grow with the horizon.
  EXPECT_GT(m["FDE@4s"].get<double>(), m["FDE@1s"].get<double>());
  EXPECT_GT(m["ADE@4s"].get<double>(), 0.5);
  EXPECT_LE(m["ADR@4s"].get<double>(), m["ADE@4s"].get<double>() + 1e-9);  // distance to the polyline
}

#ifdef BEVSIM_HAVE_GPT
TEST(CliTrain, ResumeContinuesExactlyAsAnUninterruptedRun) {
  const std::string db = recorded_log();
  const std::string a = tmp("train-a/model.pt"), b = tmp("train-b/model.pt");
  const std::string common = " --data " + db + " --preset tiny --val-every 1000 --save-every 1000 --log-every 1 --stride 10";
  ASSERT_EQ(run_bevsim("train" + common + " --out " + a + " --steps 6 --export " + a + ".w", a + ".log"), 0)
      << bevsim::read_file(a + ".log");
  ASSERT_EQ(run_bevsim("train" + common + " --out " + b + " --steps 3", b + ".log"), 0) << bevsim::read_file(b + ".log");
  ASSERT_EQ(run_bevsim("train" + common + " --out " + b + " --steps 6 --resume --export " + b + ".w", b + ".2.log"), 0)
      << bevsim::read_file(b + ".2.log");
  EXPECT_NE(bevsim::read_file(b + ".2.log").find("resuming"), std::string::npos);
  EXPECT_EQ(bevsim::read_file(a + ".w"), bevsim::read_file(b + ".w")) << "resumed weights differ";
  // The curves: one train row per step, in one CSV next to the checkpoint.
  const std::string csv = bevsim::read_file(tmp("train-b/model.train.csv"));
  EXPECT_NE(csv.find("\n6,train,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,train,"), std::string::npos) << csv;
  // A weights-only export cannot be resumed from, and says so.
  EXPECT_EQ(run_bevsim("train" + common + " --out " + a + ".w --steps 8 --resume", a + ".3.log"), 2);
  EXPECT_NE(bevsim::read_file(a + ".3.log").find("weights-only"), std::string::npos)
      << bevsim::read_file(a + ".3.log");
  // The model drives: a closed-loop run with it completes (whatever it scores untrained).
  const std::string run = tmp("gpt-run");
  EXPECT_EQ(run_bevsim("run " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --duration 2 --policy gpt:" + a +
                       ".w --out " + run,
                   run + ".log"),
            0)
      << bevsim::read_file(run + ".log");
  EXPECT_EQ(run_bevsim("run " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --policy gpt:" + tmp("junk.db") +
                       " --out " + run,
                   run + ".bad.log"),
            2);
}
#endif

}  // namespace
