// The other subcommands end to end: plan, record, logs info, render, eval-open, train --resume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <vector>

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
  in["limits"] = {{"v_max", 30.0}, {"accel", 5.0}, {"steer_max", 0.6}, {"wheelbase", 2.7}};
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
  // The same (scenario, seed) again would duplicate every scene: refused, naming the run.
  EXPECT_EQ(run_bevsim("record " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --out " + db +
                       " --egos ego --min-scene-s 10",
                   log),
            2);
  EXPECT_NE(bevsim::read_file(log).find("redlight_queue seed 1"), std::string::npos) << bevsim::read_file(log);
  // Another scenario's ego only, appended to the same file: one more scene.
  ASSERT_EQ(run_bevsim("record " + kRoot + "/scenarios/intersection/intersection.yaml --out " + db +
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

// `record --resume` does not take a run recorded with other settings, or on another version of
// the scenario's network, for this one: it names the run and both, and records nothing.
TEST(CliRecord, ResumeRefusesARunRecordedWithOtherSettingsOrOnAChangedNetwork) {
  const std::string dir = tmp("changed-net");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* file : {"highway.yaml", "highway.net.xml", "vehicles.trips.xml"})
    fs::copy_file(kRoot + "/scenarios/highway/" + file, dir + "/" + file);
  const std::string db = dir + "/log.db";
  const std::string base = " " + dir + "/highway.yaml --egos ego --min-scene-s 2 --out " + db;
  const std::string args = base + " --duration 3";
  ASSERT_EQ(run_bevsim("record" + args, db + ".1.log"), 0) << bevsim::read_file(db + ".1.log");
  const auto size_before = fs::file_size(db);
  // Unchanged: nothing to do.
  ASSERT_EQ(run_bevsim("record" + args + " --resume", db + ".2.log"), 0) << bevsim::read_file(db + ".2.log");
  EXPECT_NE(bevsim::read_file(db + ".2.log").find("nothing to do"), std::string::npos);
  // Other settings: refused too, naming the run and both settings.
  EXPECT_EQ(run_bevsim("record" + base + " --resume --duration 4", db + ".4.log"), 2);
  const std::string other = bevsim::read_file(db + ".4.log");
  EXPECT_NE(other.find("holds highway seed 1 recorded with duration_s 3.0, but this record has 4.0"),
            std::string::npos)
      << other;
  // An edited routes file (one more comment line) makes another run, as --duration does.
  const std::string trips = bevsim::read_file(dir + "/vehicles.trips.xml");
  std::ofstream(dir + "/vehicles.trips.xml", std::ios::app) << "<!-- edited -->\n";
  EXPECT_EQ(run_bevsim("record" + args + " --resume", db + ".5.log"), 2);
  const std::string edited = bevsim::read_file(db + ".5.log");
  EXPECT_NE(edited.find("holds highway seed 1, recorded before its scenario file, routes or additional files "
                        "changed (" + dir + "/highway.yaml)"),
            std::string::npos)
      << edited;
  bevsim::write_file_atomic(dir + "/vehicles.trips.xml", trips);
  // The same network file with one more comment line hashes differently.
  std::ofstream(dir + "/highway.net.xml", std::ios::app) << "<!-- edited -->\n";
  EXPECT_EQ(run_bevsim("record" + args + " --resume", db + ".3.log"), 2);
  const std::string log = bevsim::read_file(db + ".3.log");
  EXPECT_NE(log.find("holds highway seed"), std::string::npos) << log;
  EXPECT_NE(log.find("recorded on a network with content hash"), std::string::npos) << log;
  EXPECT_NE(log.find(dir + "/highway.net.xml now hashes"), std::string::npos) << log;
  EXPECT_EQ(fs::file_size(db), size_before);
}

// record cleans up only its own part folders of dead processes: files that happen to match
// `<out>.part-*` are the user's, even a SQLite database, and stay.
TEST(CliRecord, LeavesTheUsersFilesThatLookLikePartLogs) {
  const std::string dir = tmp("part-names");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string db = dir + "/log.db";
  std::ofstream(db + ".part-notes-wal") << "my notes\n";
  std::ofstream(db + ".part-1") << std::string("SQLite format 3\0", 16) << "not really";
  ASSERT_EQ(run_bevsim("record " + kRoot + "/scenarios/highway/highway.yaml --egos ego --min-scene-s 2 --duration 3 --out " + db,
                       db + ".log"),
            0)
      << bevsim::read_file(db + ".log");
  EXPECT_EQ(bevsim::read_file(db + ".part-notes-wal"), "my notes\n");
  EXPECT_TRUE(fs::exists(db + ".part-1"));
  EXPECT_EQ(bevsim::read_file(db + ".log").find("removed"), std::string::npos) << bevsim::read_file(db + ".log");
}

TEST(CliRender, WritesFramesAndAVideo) {
  const std::string out = tmp("render");
  fs::remove_all(out);
  ASSERT_EQ(run_bevsim("render " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --out " + out +
                       " --every 50 --duration 10 --video",
                   out + ".log"),
            0)
      << bevsim::read_file(out + ".log");
  // Frames at t = 0, 5 and 10 s, each the BEV picture at scale 3 (672 px square) with the ego in
  // magenta at (0.25 W, 0.5 H), road grey around it, and the scene changing between frames.
  std::vector<std::string> pngs;
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.path().extension() == ".png") pngs.push_back(entry.path().filename().string());
  std::sort(pngs.begin(), pngs.end());
  ASSERT_EQ(pngs,
            (std::vector<std::string>{"frame_000000.png", "frame_000050.png", "frame_000100.png"}));
  std::vector<cv::Mat> frames;
  for (const std::string& name : pngs) {
    const cv::Mat img = cv::imread(out + "/" + name, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(img.type(), CV_8UC3) << name;
    ASSERT_EQ(img.cols, 672) << name;
    ASSERT_EQ(img.rows, 672) << name;
    EXPECT_EQ(img.at<cv::Vec3b>(112 * 3 + 1, 56 * 3 + 1), cv::Vec3b(255, 0, 255))
        << name << ": the ego";
    int coloured = 0;
    for (int v = 0; v < img.rows; v += 3)
      for (int u = 0; u < img.cols; u += 3) {
        const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
        coloured += !(p[0] == p[1] && p[1] == p[2]);
      }
    EXPECT_GT(coloured, 20) << name << ": actors and signals";
    frames.push_back(img);
  }
  EXPECT_GT(cv::norm(frames[0], frames[2], cv::NORM_L1), 0.0)
      << "the queue moves between t = 0 and 10 s";
  // The video holds the same frames at the same size.
  cv::VideoCapture video(out + "/redlight_queue.mp4");
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH)), 672);
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_HEIGHT)), 672);
  int video_frames = 0;
  for (cv::Mat f; video.read(f);) ++video_frames;
  EXPECT_EQ(video_frames, 3);

  // A second, shorter render into the same folder replaces the first one's frames: none of them
  // stays behind, a file of the user's does, and no scratch folder is left.
  std::ofstream(out + "/notes.txt") << "mine\n";
  ASSERT_EQ(run_bevsim("render " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --out " + out +
                           " --every 50 --duration 3",
                       out + ".2.log"),
            0)
      << bevsim::read_file(out + ".2.log");
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(out)) left.push_back(entry.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"frame_000000.png", "notes.txt"}))
      << "neither the frames nor the video of the first render stay";
  for (const auto& entry : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find("render.part-"), std::string::npos) << entry.path();
}

// Open-loop metrics of one policy on the recorded queue: every horizon, finite, growing with the
// horizon, ADR (to the polyline) never above ADE (to the point), and the same decisions for
// every policy.
nlohmann::json eval_open(const std::string& policy, const std::string& out, const std::string& extra = "") {
  const int rc = run_bevsim("eval-open --policy " + policy + " --data " + recorded_log() +
                                " --split all --stride 20 --out " + out + extra,
                            out + ".log");
  EXPECT_EQ(rc, 0) << bevsim::read_file(out + ".log");
  const auto doc = nlohmann::json::parse(bevsim::read_file(out + "/results.json"));
  const auto& m = doc["summary"]["metrics"];
  for (const char* metric : {"ADE", "FDE", "ADR", "FDR"}) {
    double previous = -1.0;
    for (const char* h : {"0.5s", "1s", "2s", "3s", "4s"}) {
      const std::string key = std::string(metric) + "@" + h;
      EXPECT_TRUE(m.contains(key) && m[key].is_number()) << policy << " " << key;
      const double v = m.value(key, -1.0);
      EXPECT_GE(v, 0.0) << policy << " " << key;
      EXPECT_LT(v, 100.0) << policy << " " << key;
      if (std::string(metric) == "FDE") {
        EXPECT_GE(v, previous) << policy << " " << key << " grows with the horizon";
      }
      previous = v;
    }
  }
  for (const char* h : {"0.5s", "1s", "2s", "3s", "4s"}) {
    const std::string at = std::string("@") + h;
    EXPECT_LE(m.value("ADR" + at, 0.0), m.value("ADE" + at, 0.0) + 1e-9) << policy << at;
    EXPECT_LE(m.value("FDR" + at, 0.0), m.value("FDE" + at, 0.0) + 1e-9) << policy << at;
  }
  EXPECT_GT(doc["summary"]["decisions"].get<int>(), 10) << policy;
  EXPECT_EQ(doc["scenarios"].size(), doc["summary"]["scenarios"].get<std::size_t>());
  return doc;
}

TEST(CliEvalOpen, EveryPolicyGetsEveryHorizonOnTheSameDecisions) {
  const auto cv = eval_open("cv", tmp("eval-cv"));
  const auto idm = eval_open("idm", tmp("eval-idm"));
  const auto& cm = cv["summary"]["metrics"];
  const auto& im = idm["summary"]["metrics"];
  // Constant velocity is exact over the first ticks of a steady drive and cannot foresee the
  // queue braking to a stop at the red light; IDM brakes for it.
  EXPECT_LT(cm["ADE@0.5s"].get<double>(), 1.0);
  EXPECT_GT(cm["FDE@4s"].get<double>(), 1.0);
  EXPECT_EQ(cv["summary"]["failed_decisions"], 0);
  EXPECT_LT(im["FDE@4s"].get<double>(), cm["FDE@4s"].get<double>()) << "idm stops behind the queue";
  EXPECT_EQ(idm["summary"]["decisions"], cv["summary"]["decisions"]);
#ifdef BEVSIM_HAVE_GPT
  const auto gpt = eval_open("gpt:" + kRoot + "/agent/models/bevgpt-small.pt", tmp("eval-gpt"));
  EXPECT_EQ(gpt["policy"], "gpt");
  EXPECT_EQ(gpt["summary"]["decisions"], cv["summary"]["decisions"]);
  EXPECT_NE(gpt["summary"]["metrics"], cm) << "the model's own decisions, not a copy of cv's";
#endif
  // The same decisions: each policy scored the same scenes with the same number of decisions
  // (the GPT, K = 8, reads the last 8 of the same 16 frames of history).
  std::vector<nlohmann::json> others = {idm};
#ifdef BEVSIM_HAVE_GPT
  others.push_back(gpt);
#endif
  for (const auto& other : others) {
    ASSERT_EQ(other["scenarios"].size(), cv["scenarios"].size()) << other["policy"];
    for (std::size_t i = 0; i < cv["scenarios"].size(); ++i) {
      EXPECT_EQ(other["scenarios"][i]["name"], cv["scenarios"][i]["name"]) << other["policy"];
      EXPECT_EQ(other["scenarios"][i]["ticks"], cv["scenarios"][i]["ticks"]) << other["policy"];
    }
    EXPECT_EQ(other["summary"]["context"], 16);
  }
}

// --max-samples takes a seeded sample across all scenes, not the first decisions in scene order.
TEST(CliEvalOpen, MaxSamplesIsASeededSampleAcrossScenes) {
  const auto all = eval_open("cv", tmp("sample-all"));
  const long decisions = all["summary"]["decisions"].get<long>();
  const long n = decisions / 4;
  ASSERT_GT(n, 10);
  const auto a = eval_open("cv", tmp("sample-a"), " --max-samples " + std::to_string(n) + " --seed 1");
  const auto again = eval_open("cv", tmp("sample-again"), " --max-samples " + std::to_string(n) + " --seed 1");
  const auto b = eval_open("cv", tmp("sample-b"), " --max-samples " + std::to_string(n) + " --seed 2");
  EXPECT_EQ(a["summary"]["decisions"], n);
  EXPECT_EQ(a, again) << "the same seed, the same sample";
  EXPECT_NE(a["scenarios"], b["scenarios"]) << "another seed, another sample";
  // The first n decisions in scene order would cover about a quarter of the scenes; a sample
  // across them covers far more.
  long first_n_scenes = 0, covered = 0;
  for (const auto& s : all["scenarios"]) {
    if (covered >= n) break;
    covered += s["ticks"].get<long>();
    ++first_n_scenes;
  }
  EXPECT_GT(a["scenarios"].size(), static_cast<std::size_t>(first_n_scenes) * 2)
      << "sampled " << a["scenarios"].size() << " scenes; the first " << n << " decisions lie in " << first_n_scenes;
}

#ifdef BEVSIM_HAVE_GPT
// The rows of a finetune curves file of one kind ("rollout" or "eval"), as their CSV fields.
std::vector<std::vector<std::string>> finetune_rows(const std::string& csv, const std::string& kind) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(bevsim::read_file(csv));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (fields.size() > 1 && fields[1] == kind) rows.push_back(fields);
  }
  return rows;
}

TEST(CliFinetune, ResumeIsBitExactAndEveryStepIsAClosedLoopRolloutInTheCurves) {
  const std::string db = recorded_log();
  const std::string start = tmp("ft/start.pt");
  ASSERT_EQ(run_bevsim("train --data " + db + " --preset tiny --steps 2 --val-samples 0 --out " + tmp("ft/pre.pt") +
                           " --export " + start,
                       start + ".log"),
            0)
      << bevsim::read_file(start + ".log");
  const std::string suite = kRoot + "/scenarios/redlight_queue/redlight_queue.yaml";
  const std::string common = "finetune --model " + start + " --suite " + suite + " --data " + db +
                             " --rollout-s 3 --updates 2 --save-every 1000";
  const std::string a = tmp("ft/a.pt"), b = tmp("ft/b.pt");
  ASSERT_EQ(run_bevsim(common + " --eval-every 2 --out " + a + " --steps 4 --export " + tmp("ft/a_w.pt"), a + ".log"), 0)
      << bevsim::read_file(a + ".log");
  ASSERT_EQ(run_bevsim(common + " --eval-every 2 --out " + b + " --steps 2", b + ".log"), 0) << bevsim::read_file(b + ".log");
  ASSERT_EQ(run_bevsim(common + " --eval-every 2 --out " + b + " --steps 4 --resume --export " + tmp("ft/b_w.pt"), b + ".2.log"), 0)
      << bevsim::read_file(b + ".2.log");
  EXPECT_NE(bevsim::read_file(b + ".2.log").find("resuming " + b + " at step 2"), std::string::npos);
  EXPECT_EQ(bevsim::read_file(tmp("ft/a_w.pt")), bevsim::read_file(tmp("ft/b_w.pt"))) << "resumed weights differ";
  EXPECT_NE(bevsim::read_file(tmp("ft/a_w.pt")), bevsim::read_file(start)) << "fine-tuning changed nothing";
  // The progress line names the step, the scenario and an ETA.
  EXPECT_NE(bevsim::read_file(a + ".log").find("finetune: step 3/4  redlight_queue seed 3"), std::string::npos)
      << bevsim::read_file(a + ".log");
  EXPECT_NE(bevsim::read_file(a + ".log").find("ETA"), std::string::npos);
  // One rollout row per step, the same in the resumed curves; each a scored closed-loop run with
  // rollout samples and finite losses; eval rows at steps 0, 2 and 4.
  const auto rows_a = finetune_rows(tmp("ft/a.finetune.csv"), "rollout");
  const auto rows_b = finetune_rows(tmp("ft/b.finetune.csv"), "rollout");
  ASSERT_EQ(rows_a.size(), 4u) << bevsim::read_file(tmp("ft/a.finetune.csv"));
  EXPECT_EQ(rows_a, rows_b);
  for (std::size_t i = 0; i < rows_a.size(); ++i) {
    const auto& r = rows_a[i];
    ASSERT_EQ(r.size(), 14u);
    EXPECT_EQ(std::stol(r[0]), static_cast<long>(i + 1));
    EXPECT_EQ(r[4], "ok");
    EXPECT_EQ(std::stol(r[5]), 30);        // 3 s of 0.1 s ticks
    EXPECT_FALSE(r[6].empty());            // CR
    EXPECT_GT(std::stol(r[12]), 0);        // samples from the rollout
    EXPECT_GT(std::stod(r[9]), 0.0);       // total loss
  }
  // Each pass over the one-scenario suite adds 1 to its seed.
  EXPECT_EQ(rows_a[0][3], "1");
  EXPECT_EQ(rows_a[1][3], "2");
  std::vector<std::string> eval_steps;
  for (const auto& r : finetune_rows(tmp("ft/a.finetune.csv"), "eval")) eval_steps.push_back(r[0]);
  EXPECT_EQ(eval_steps, (std::vector<std::string>{"0", "2", "4"}));
  // --objective prediction trains the paper's loss alone: total = 100 x prediction MSE.
  const std::string p = tmp("ft/p.pt");
  ASSERT_EQ(run_bevsim(common + " --out " + p + " --steps 1 --objective prediction --eval-every 0", p + ".log"), 0)
      << bevsim::read_file(p + ".log");
  const auto rows_p = finetune_rows(tmp("ft/p.finetune.csv"), "rollout");
  ASSERT_EQ(rows_p.size(), 1u);
  EXPECT_NEAR(std::stod(rows_p[0][9]), 100.0 * std::stod(rows_p[0][11]), 1e-4 * std::stod(rows_p[0][9]));
  // The fine-tuned weights drive: a closed-loop run with them is scored.
  const std::string run = tmp("ft/run");
  ASSERT_EQ(run_bevsim("run " + suite + " --duration 2 --policy gpt:" + tmp("ft/a_w.pt") + " --out " + run, run + ".log"), 0)
      << bevsim::read_file(run + ".log");
}

TEST(CliTrain, ResumeContinuesExactlyAsAnUninterruptedRun) {
  const std::string db = recorded_log();
  const std::string a = tmp("train-a/model.pt"), b = tmp("train-b/model.pt");
  const std::string a_weights = tmp("train-a/weights.pt"), b_weights = tmp("train-b/weights.pt");
  const std::string common = " --data " + db + " --preset tiny --val-every 1000 --save-every 1000 --log-every 1 --stride 10";
  ASSERT_EQ(run_bevsim("train" + common + " --out " + a + " --steps 6 --export " + a_weights, a + ".log"), 0)
      << bevsim::read_file(a + ".log");
  ASSERT_EQ(run_bevsim("train" + common + " --out " + b + " --steps 3", b + ".log"), 0) << bevsim::read_file(b + ".log");
  ASSERT_EQ(run_bevsim("train" + common + " --out " + b + " --steps 6 --resume --export " + b_weights, b + ".2.log"), 0)
      << bevsim::read_file(b + ".2.log");
  EXPECT_NE(bevsim::read_file(b + ".2.log").find("resuming"), std::string::npos);
  EXPECT_EQ(bevsim::read_file(a_weights), bevsim::read_file(b_weights)) << "resumed weights differ";
  // The curves: one train row per step, in one CSV next to the checkpoint.
  const std::string csv = bevsim::read_file(tmp("train-b/model.train.csv"));
  EXPECT_NE(csv.find("\n6,train,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,train,"), std::string::npos) << csv;
  // Rows that are not of a curves file (garbage a resume finds there) are dropped, not kept under
  // a fresh header.
  {
    std::ofstream(tmp("train-b/model.train.csv"), std::ios::app) << "garbage\n1,2,3\n";
    ASSERT_EQ(run_bevsim("train" + common + " --out " + b + " --steps 7 --resume", b + ".3.log"), 0)
        << bevsim::read_file(b + ".3.log");
    const std::string trimmed = bevsim::read_file(tmp("train-b/model.train.csv"));
    EXPECT_EQ(trimmed.find("\n1,2,3\n"), std::string::npos) << trimmed;
    EXPECT_EQ(trimmed.find("garbage"), std::string::npos) << trimmed;
    EXPECT_NE(trimmed.find("\n7,train,"), std::string::npos) << trimmed;
  }
  // A weights-only export cannot be resumed from, and says so.
  EXPECT_EQ(run_bevsim("train" + common + " --out " + a_weights + " --steps 8 --resume", a + ".3.log"), 2);
  EXPECT_NE(bevsim::read_file(a + ".3.log").find("weights-only"), std::string::npos)
      << bevsim::read_file(a + ".3.log");
  // The uninterrupted run's curves: one train row for each of the 6 steps, once, with a finite
  // positive loss.
  const std::string csv_a = bevsim::read_file(tmp("train-a/model.train.csv"));
  for (int step = 1; step <= 6; ++step) {
    const std::string row = "\n" + std::to_string(step) + ",train,";
    const std::size_t at = csv_a.find(row);
    ASSERT_NE(at, std::string::npos) << row << " in\n" << csv_a;
    EXPECT_EQ(csv_a.find(row, at + 1), std::string::npos) << "step " << step << " twice";
    const double loss = std::stod(csv_a.substr(at + row.size()));
    EXPECT_TRUE(std::isfinite(loss) && loss > 0.0) << row << loss;
  }
  // The checkpoint loads and drives: a closed-loop run with the exported weights completes, ticks
  // every 0.1 s of its 2 s, and is scored (whatever it scores untrained).
  const std::string run = tmp("gpt-run");
  ASSERT_EQ(run_bevsim(
                "run " + kRoot +
                    "/scenarios/redlight_queue/redlight_queue.yaml --duration 2 --policy gpt:" + a_weights +
                    " --out " + run,
                run + ".log"),
            0)
      << bevsim::read_file(run + ".log");
  const auto result = nlohmann::json::parse(bevsim::read_file(run + "/results.json"));
  ASSERT_EQ(result["scenarios"].size(), 1u);
  const auto& s = result["scenarios"][0];
  EXPECT_EQ(s["status"], "ok") << s.dump();
  EXPECT_EQ(s["policy"], "gpt");
  EXPECT_GE(s["ticks"].get<int>(), 19);
  EXPECT_TRUE(s["metrics"].contains("L2@full") && s["metrics"]["L2@full"].is_number()) << s.dump();
  EXPECT_EQ(s["counters"].value("policy_failures", 0.0), 0.0)
      << "every decision came from the model";
  EXPECT_EQ(run_bevsim("run " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --policy gpt:" + tmp("junk.db") +
                       " --out " + run,
                   run + ".bad.log"),
            2);
  EXPECT_NE(bevsim::read_file(run + ".bad.log").find("junk.db"), std::string::npos)
      << bevsim::read_file(run + ".bad.log");
}
#endif

// A file name may have 255 bytes; the temporary name of an atomic write, which adds
// `.tmp.<pid>`, must not make such a name fail ("File name too long").
TEST(CliMerge, WritesAnOutputWhoseNameHasTheLongestLegalLength) {
  const std::string dir = tmp("long-name");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = dir + "/" + std::string(250, 'a') + ".json";  // 255 bytes
  const std::string input = kRoot + "/tests/tools/fixtures/bad/results.json";
  ASSERT_EQ(run_bevsim("merge " + input + " --out " + out, dir + "/merge.log"), 0) << bevsim::read_file(dir + "/merge.log");
  EXPECT_EQ(nlohmann::json::parse(bevsim::read_file(out))["scenarios"].size(),
            nlohmann::json::parse(bevsim::read_file(input))["scenarios"].size());
}

}  // namespace
