// Driving logs: round trip, append, atomicity under SIGKILL, network hash check, and refusal of
// files that are not (this version of) a bevsim log.
#include <gtest/gtest.h>

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>
#include "tests/support/error_of.hpp"
#include "tests/support/log_edit.hpp"
#include "tests/support/test_tmp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/log/log.hpp"

namespace bevsim {
namespace {

namespace fs = std::filesystem;

std::string fresh_path(const std::string& name) {
  const fs::path dir = bevsim::test::test_tmp_dir("log_test");
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".db")).string();
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
  return path;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Bit-exact comparison, so that -0.0 vs 0.0 or a last-ulp change would fail.
void expect_same_actor(const Actor& got, const Actor& want, const std::string& where) {
  SCOPED_TRACE(where + " actor " + want.id);
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.kind, want.kind);
  EXPECT_EQ(bits(got.pose.x), bits(want.pose.x));
  EXPECT_EQ(bits(got.pose.y), bits(want.pose.y));
  EXPECT_EQ(bits(got.pose.yaw), bits(want.pose.yaw));
  EXPECT_EQ(bits(got.speed), bits(want.speed));
  EXPECT_EQ(bits(got.accel), bits(want.accel));
  EXPECT_EQ(bits(got.length), bits(want.length));
  EXPECT_EQ(bits(got.width), bits(want.width));
}

// A recorded run: `frames[i]` holds everything at tick i, with "ego" as the recorded ego and the
// other actors in shuffled order (the writer must not depend on their order). Actor "veh<k>"
// is present in frames [k, n - 1 - k / 2], so actors enter and leave.
struct Recording {
  RunInfo run;
  std::vector<Frame> frames;
};

Recording make_recording(int n_frames, int n_actors, std::uint32_t seed, double t0 = 12.5) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-5000.0, 5000.0), ang(-M_PI, M_PI), spd(0.0, 30.0),
      acc(-8.0, 3.0);
  Recording r;
  r.run = RunInfo{"merge-03", 42, "scenarios/merge/merge.net.xml", "0123456789abcdef", 0.1};
  const auto random_actor = [&](const std::string& id, ActorKind kind) {
    Actor a;
    a.id = id;
    a.kind = kind;
    a.pose = {pos(rng), pos(rng), ang(rng)};
    a.speed = spd(rng);
    a.accel = acc(rng);
    a.length = kind == ActorKind::vehicle ? 3.0 + spd(rng) / 10.0 : 0.5;
    a.width = kind == ActorKind::vehicle ? 1.6 + spd(rng) / 100.0 : 0.5;
    return a;
  };
  for (int i = 0; i < n_frames; ++i) {
    Frame f;
    f.t = t0 + i * r.run.dt;
    f.ego = random_actor("ego", ActorKind::vehicle);
    for (int k = 0; k < n_actors; ++k)
      if (k <= i && i <= n_frames - 1 - k / 2) {
        const ActorKind kind = k % 7 == 3    ? ActorKind::pedestrian
                               : k % 11 == 5 ? ActorKind::cyclist
                                             : ActorKind::vehicle;
        f.actors.push_back(random_actor((k % 7 == 3 ? "ped" : "veh") + std::to_string(k), kind));
      }
    std::shuffle(f.actors.begin(), f.actors.end(), rng);
    for (int lane = 0; lane < 8; ++lane)
      f.signals.push_back({"J" + std::to_string(lane % 3) + "_in_" + std::to_string(lane),
                           static_cast<SignalColor>((i / 7 + lane) % 3)});
    std::shuffle(f.signals.begin(), f.signals.end(), rng);
    r.frames.push_back(std::move(f));
  }
  // Values that a lossy store would change: signed zero, a denormal, all 17 digits of the
  // farthest position a reader takes (1e10 m), whole numbers.
  r.frames[0].ego.accel = -0.0;
  r.frames[0].ego.pose.yaw = -0.0;
  r.frames[1].ego.pose.x = 4.9e-324;
  r.frames[2].ego.pose.y = -9999999999.9999981;
  r.frames[3].ego.speed = 7.0;
  return r;
}

// What the reader must return for `ego_id` over frames [first, last] of a recording.
std::vector<Frame> expected_view(const Recording& r, const std::string& ego_id, int first,
                                 int last) {
  std::vector<Frame> out;
  for (int i = first; i <= last; ++i) {
    const Frame& src = r.frames[i];
    Frame f;
    f.t = src.t - r.frames[first].t;
    std::vector<Actor> all = src.actors;
    all.push_back(src.ego);
    for (Actor& a : all)
      if (a.id == ego_id)
        f.ego = a;
      else
        f.actors.push_back(a);
    std::sort(f.actors.begin(), f.actors.end(),
              [](const Actor& a, const Actor& b) { return a.id < b.id; });
    f.signals = src.signals;
    std::sort(f.signals.begin(), f.signals.end(),
              [](const SignalState& a, const SignalState& b) { return a.lane_id < b.lane_id; });
    out.push_back(std::move(f));
  }
  return out;
}

void expect_same_frames(const std::vector<Frame>& got, const std::vector<Frame>& want,
                        const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const std::string where = what + " frame " + std::to_string(i);
    EXPECT_EQ(bits(got[i].t), bits(want[i].t)) << where;
    expect_same_actor(got[i].ego, want[i].ego, where + " ego");
    ASSERT_EQ(got[i].actors.size(), want[i].actors.size()) << where;
    for (std::size_t k = 0; k < want[i].actors.size(); ++k)
      expect_same_actor(got[i].actors[k], want[i].actors[k], where);
    ASSERT_EQ(got[i].signals.size(), want[i].signals.size()) << where;
    for (std::size_t k = 0; k < want[i].signals.size(); ++k) {
      EXPECT_EQ(got[i].signals[k].lane_id, want[i].signals[k].lane_id) << where;
      EXPECT_EQ(got[i].signals[k].color, want[i].signals[k].color) << where;
    }
  }
}

void write_run(LogWriter& w, const Recording& r, const std::vector<SceneInfo>& scenes) {
  w.begin_run(r.run);
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    EXPECT_EQ(w.add_frame(r.frames[i]), static_cast<std::int64_t>(i));
  for (const SceneInfo& s : scenes) w.add_scene(s);
  w.commit_run();
}

std::int64_t count_rows(const std::string& path, const std::string& table) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, ("SELECT count(*) FROM " + table).c_str(), -1, &s, nullptr),
            SQLITE_OK);
  EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
  const std::int64_t n = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return n;
}

using bevsim::test::error_of;
using bevsim::test::exec_sql;

TEST(Log, RoundTripIsBitExactForEveryEgoView) {
  const std::string path = fresh_path("round_trip");
  const Recording r = make_recording(120, 60, 1);
  // veh5 is present in [5, 117]; veh20 in [20, 109].
  const std::vector<SceneInfo> scenes = {{"ego", 0, 119}, {"veh5", 10, 80}, {"veh20", 20, 109}};
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, r, scenes);
  }
  const LogReader reader = LogReader::open(path);
  const std::vector<SceneMeta> metas = reader.scenes();
  ASSERT_EQ(metas.size(), 3u);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const SceneMeta& m = metas[i];
    const SceneInfo& s = scenes[i];
    EXPECT_EQ(m.ego_id, s.ego_id);
    EXPECT_EQ(m.scenario, "merge-03");
    EXPECT_EQ(m.seed, 42);
    EXPECT_EQ(m.network_path, r.run.network_path);
    EXPECT_EQ(m.network_hash, r.run.network_hash);
    EXPECT_EQ(bits(m.dt), bits(0.1));
    EXPECT_EQ(m.first_frame, s.first_frame);
    EXPECT_EQ(m.last_frame, s.last_frame);
    EXPECT_EQ(m.frame_count, s.last_frame - s.first_frame + 1);
    EXPECT_EQ(bits(m.duration_s), bits(r.frames[s.last_frame].t - r.frames[s.first_frame].t));
    EXPECT_EQ(m.run_id, metas[0].run_id);
    expect_same_frames(
        reader.read_scene_frames(m.id),
        expected_view(r, s.ego_id, static_cast<int>(s.first_frame), static_cast<int>(s.last_frame)),
        "scene " + s.ego_id);
  }
  EXPECT_EQ(reader.scene(metas[1].id).ego_id, "veh5");
  EXPECT_EQ(reader.bevsim_version(), BEVSIM_VERSION);
  EXPECT_FALSE(reader.created_at().empty());

  // A window of a scene, through the streaming cursor: t stays relative to the scene start.
  FrameCursor cursor = reader.frames(metas[1].id, 30, 5);
  EXPECT_EQ(cursor.remaining(), 5);
  std::vector<Frame> window;
  for (Frame f; cursor.next(f);) window.push_back(f);
  EXPECT_EQ(cursor.remaining(), 0);
  std::vector<Frame> want = expected_view(r, "veh5", 10, 80);
  want = std::vector<Frame>(want.begin() + 30, want.begin() + 35);
  expect_same_frames(window, want, "window");

  // Frames are stored once per run, however many scenes view them.
  EXPECT_EQ(count_rows(path, "frame"), 120);
  // The doubles are REAL values, not text or integers.
  EXPECT_EQ(count_rows(path, "actor_state WHERE typeof(x) <> 'real' OR typeof(accel) <> 'real'"),
            0);
}

TEST(Log, CursorRefusesRangesOutsideTheScene) {
  const std::string path = fresh_path("cursor_range");
  const Recording r = make_recording(10, 3, 2);
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, r, {{"ego", 2, 6}});
  }
  const LogReader reader = LogReader::open(path);
  const std::int64_t id = reader.scenes().at(0).id;
  EXPECT_EQ(reader.frames(id, 5, 0).remaining(), 0);
  EXPECT_THROW(reader.frames(id, 4, 2), Error);
  EXPECT_THROW(reader.frames(id, -1, 1), Error);
  EXPECT_NE(error_of([&] { reader.frames(id + 100); }).find("no scene with id"), std::string::npos);
}

TEST(Log, ReopeningAppends) {
  const std::string path = fresh_path("append");
  const Recording a = make_recording(30, 5, 3);
  Recording b = make_recording(40, 8, 4, 0.0);
  b.run.scenario = "roundabout";
  b.run.seed = 7;
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, a, {{"ego", 0, 29}});
  }
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, b, {{"ego", 0, 39}, {"veh2", 2, 30}});
  }
  const LogReader reader = LogReader::open(path);
  const auto metas = reader.scenes();
  ASSERT_EQ(metas.size(), 3u);
  EXPECT_EQ(metas[0].scenario, "merge-03");
  EXPECT_EQ(metas[1].scenario, "roundabout");
  EXPECT_EQ(metas[1].seed, 7);
  EXPECT_NE(metas[0].run_id, metas[1].run_id);
  EXPECT_LT(metas[0].id, metas[1].id);
  expect_same_frames(reader.read_scene_frames(metas[0].id), expected_view(a, "ego", 0, 29), "a");
  expect_same_frames(reader.read_scene_frames(metas[2].id), expected_view(b, "veh2", 2, 30), "b");
}

TEST(Log, UncommittedRunLeavesNothing) {
  const std::string path = fresh_path("uncommitted");
  const Recording r = make_recording(20, 4, 5);
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, r, {{"ego", 0, 19}});
    w.begin_run(r.run);
    for (const Frame& f : r.frames) w.add_frame(f);
    w.add_scene({"ego", 0, 19});
    // destroyed without commit_run
  }
  {
    LogWriter w = LogWriter::open(path);
    w.begin_run(r.run);
    w.add_frame(r.frames[0]);
    w.abort_run();
    EXPECT_FALSE(w.in_run());
  }
  EXPECT_EQ(LogReader::open(path).scenes().size(), 1u);
  EXPECT_EQ(count_rows(path, "frame"), 20);
  EXPECT_EQ(count_rows(path, "run"), 1);
}

TEST(Log, KilledWriterLeavesOnlyWholeScenesAndTheNextWriterAppends) {
  const std::string path = fresh_path("sigkill");
  const Recording a = make_recording(50, 10, 6);
  const Recording big = make_recording(2000, 50, 7);
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, a, {{"ego", 0, 49}, {"veh4", 4, 40}});
  }

  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child commits one run, then is killed in the middle of the next one, after its
    // frames and a scene went through SQLite (a large part of them into the WAL file).
    close(ready[0]);
    try {
      LogWriter w = LogWriter::open(path);
      write_run(w, a, {{"ego", 0, 49}});
      w.begin_run(big.run);
      for (const Frame& f : big.frames) w.add_frame(f);
      w.add_scene({"ego", 0, 1999});
      w.add_scene({"veh1", 1, 1000});
      const char ok = 1;
      if (write(ready[1], &ok, 1) != 1) _exit(3);
      pause();
    } catch (...) {
      _exit(2);
    }
    _exit(4);
  }
  close(ready[1]);
  char ok = 0;
  ASSERT_EQ(read(ready[0], &ok, 1), 1) << "the child failed before reaching the kill point";
  close(ready[0]);
  // The uncommitted run is on disk, not only in the child's memory: ~10 MB of frames against
  // SQLite's 2 MB page cache.
  EXPECT_GT(fs::file_size(path + "-wal"), 4u << 20);
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));

  {
    const LogReader reader = LogReader::open(path);
    const auto metas = reader.scenes();
    ASSERT_EQ(metas.size(), 3u);  // two from the parent's run, one from the child's first run
    for (const SceneMeta& m : metas) {
      EXPECT_EQ(static_cast<std::int64_t>(reader.read_scene_frames(m.id).size()), m.frame_count);
    }
  }
  EXPECT_EQ(count_rows(path, "frame"), 100);
  EXPECT_EQ(count_rows(path, "run"), 2);

  const Recording c = make_recording(25, 6, 8);
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, c, {{"ego", 0, 24}});
  }
  const LogReader reader = LogReader::open(path);
  const auto metas = reader.scenes();
  ASSERT_EQ(metas.size(), 4u);
  expect_same_frames(reader.read_scene_frames(metas[3].id), expected_view(c, "ego", 0, 24), "c");
  expect_same_frames(reader.read_scene_frames(metas[1].id), expected_view(a, "veh4", 4, 40), "a");
  EXPECT_EQ(count_rows(path, "frame"), 125);
}

TEST(Log, RefusesBadFramesAndScenesWithoutStoringThem) {
  const std::string path = fresh_path("bad_input");
  Recording r = make_recording(6, 4, 9);
  LogWriter w = LogWriter::open(path);
  EXPECT_NE(error_of([&] { w.add_frame(r.frames[0]); }).find("no run is open"), std::string::npos);
  RunInfo bad_run = r.run;
  bad_run.dt = 0.0;
  EXPECT_NE(error_of([&] { w.begin_run(bad_run); }).find("RunInfo.dt"), std::string::npos);

  w.begin_run(r.run);
  EXPECT_THROW(w.begin_run(r.run), Error);
  w.add_frame(r.frames[0]);

  Frame nan_frame = r.frames[1];
  nan_frame.actors.at(1).pose.y = std::nan("");
  const std::string nan_msg = error_of([&] { w.add_frame(nan_frame); });
  EXPECT_NE(nan_msg.find(path), std::string::npos);
  EXPECT_NE(nan_msg.find("'" + nan_frame.actors[1].id + "': y is not finite"), std::string::npos)
      << nan_msg;

  Frame dup = r.frames[1];
  dup.actors.push_back(dup.actors.at(0));
  EXPECT_NE(error_of([&] { w.add_frame(dup); }).find("duplicate actor id"), std::string::npos);
  Frame dup_signal = r.frames[1];
  dup_signal.signals.push_back(dup_signal.signals.at(0));
  EXPECT_NE(error_of([&] { w.add_frame(dup_signal); }).find("duplicate signal lane"),
            std::string::npos);
  Frame stale = r.frames[1];
  stale.t = r.frames[0].t;
  EXPECT_NE(error_of([&] { w.add_frame(stale); }).find("not after"), std::string::npos);

  // The refused frames stored nothing: the next good frame is index 1 and reads back intact.
  // veh0 is removed from frame 2, so a scene with ego veh0 over [0, 3] has a hole.
  Frame hole = r.frames[2];
  hole.actors.erase(std::remove_if(hole.actors.begin(), hole.actors.end(),
                                   [](const Actor& a) { return a.id == "veh0"; }),
                    hole.actors.end());
  r.frames[2] = hole;
  EXPECT_EQ(w.add_frame(r.frames[1]), 1);
  EXPECT_EQ(w.add_frame(r.frames[2]), 2);
  EXPECT_EQ(w.add_frame(r.frames[3]), 3);
  EXPECT_NE(error_of([&] { w.add_scene({"veh0", 0, 3}); }).find("missing"), std::string::npos);
  EXPECT_NE(error_of([&] { w.add_scene({"nobody", 0, 1}); }).find("missing"), std::string::npos);
  EXPECT_NE(error_of([&] { w.add_scene({"ego", 0, 4}); }).find("not inside"), std::string::npos);
  EXPECT_NE(error_of([&] { w.add_scene({"ego", 2, 1}); }).find("not inside"), std::string::npos);
  EXPECT_THROW(w.add_scene({"", 0, 1}), Error);
  w.add_scene({"veh0", 0, 1});
  w.add_scene({"ego", 0, 3});
  w.commit_run();

  const LogReader reader = LogReader::open(path);
  const auto metas = reader.scenes();
  ASSERT_EQ(metas.size(), 2u);
  expect_same_frames(reader.read_scene_frames(metas[1].id), expected_view(r, "ego", 0, 3), "r");
}

TEST(Log, CheckNetworkRefusesAChangedFile) {
  const std::string path = fresh_path("network");
  const std::string net = (bevsim::test::test_tmp_dir("log_test") / "tiny.net.xml").string();
  write_file_atomic(net, "<net version=\"1.9\"><edge id=\"e0\"/></net>\n");
  Recording r = make_recording(5, 2, 10);
  r.run.network_path = net;
  r.run.network_hash = file_hash(net);
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, r, {{"ego", 0, 4}});
  }
  const SceneMeta scene = LogReader::open(path).scenes().at(0);
  EXPECT_NO_THROW(LogReader::check_network(scene, net));
  write_file_atomic(net, "<net version=\"1.9\"><edge id=\"e1\"/></net>\n");
  const std::string msg = error_of([&] { LogReader::check_network(scene, net); });
  EXPECT_NE(msg.find(net), std::string::npos) << msg;
  EXPECT_NE(msg.find("differs"), std::string::npos) << msg;
  EXPECT_THROW(LogReader::check_network(scene, net + ".missing"), Error);
}

TEST(Log, RefusesMissingCorruptAndForeignFiles) {
  const std::string missing = fresh_path("missing");
  EXPECT_NE(error_of([&] { LogReader::open(missing); }).find("no such file"), std::string::npos);

  // Random bytes: neither the reader nor the writer accepts it, and the writer leaves it as is.
  const std::string garbage = fresh_path("garbage");
  std::string bytes(16384, '\0');
  std::mt19937 rng(11);
  for (char& c : bytes) c = static_cast<char>(rng());
  write_file_atomic(garbage, bytes);
  std::string msg = error_of([&] { LogReader::open(garbage); });
  EXPECT_NE(msg.find(garbage), std::string::npos);
  EXPECT_NE(msg.find("not a bevsim log"), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { LogWriter::open(garbage); }).find("not a bevsim log"),
            std::string::npos);
  EXPECT_EQ(read_file(garbage), bytes);

  // A valid SQLite header followed by garbage.
  const std::string damaged = fresh_path("damaged_header");
  write_file_atomic(damaged, std::string("SQLite format 3", 16) + bytes);
  EXPECT_THROW(LogReader::open(damaged), Error);
  EXPECT_THROW(LogWriter::open(damaged), Error);

  // A healthy SQLite database that is not a bevsim log.
  const std::string foreign = fresh_path("foreign");
  exec_sql(foreign, "CREATE TABLE foo(a, b); INSERT INTO foo VALUES (1, 2);");
  msg = error_of([&] { LogReader::open(foreign); });
  EXPECT_NE(msg.find("not a bevsim log"), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { LogWriter::open(foreign); }).find("not a bevsim log"),
            std::string::npos);
  EXPECT_EQ(count_rows(foreign, "sqlite_master"), 1);  // the writer added no tables
}

TEST(Log, CorruptPagesGiveAnErrorNotACrash) {
  const std::string path = fresh_path("corrupt_pages");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(300, 20, 12), {{"ego", 0, 299}});
  }  // the last connection's close checkpoints the WAL into the main file
  ASSERT_FALSE(fs::exists(path + "-wal"));
  std::string bytes = read_file(path);
  ASSERT_GT(bytes.size(), 3 * 4096u);
  std::mt19937 rng(13);
  for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(rng());
  write_file_atomic(path, bytes);
  const std::string msg = error_of([&] {
    const LogReader reader = LogReader::open(path);
    for (const SceneMeta& m : reader.scenes()) reader.read_scene_frames(m.id);
  });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(Log, RefusesAnotherFormatVersion) {
  const std::string path = fresh_path("version");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(3, 2, 14), {{"ego", 0, 2}});
  }
  exec_sql(path, "UPDATE meta SET value = '999' WHERE key = 'format_version'");
  const std::string msg = error_of([&] { LogReader::open(path); });
  EXPECT_NE(msg.find("format version 999"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { LogWriter::open(path); }).find("format version 999"), std::string::npos);
}

// ---- types: STRICT tables on write, type checks on read ------------------------------------

// The result code of running `sql` on `path` (SQLITE_OK when it was accepted).
int try_sql(const std::string& path, const std::string& sql, std::string* message = nullptr) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  if (message) *message = sqlite3_errmsg(db);
  sqlite3_close(db);
  return rc;
}

TEST(LogTypes, StrictTablesRefuseAValueOfTheWrongType) {
  const std::string path = fresh_path("strict");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(5, 3, 21), {{"ego", 0, 4}});
  }
  std::string why;
  EXPECT_NE(try_sql(path, "UPDATE actor_state SET x = 'abc'", &why), SQLITE_OK);
  EXPECT_NE(why.find("typeof(x)"), std::string::npos) << why;
  EXPECT_NE(try_sql(path, "UPDATE actor_state SET kind = 'car'", &why), SQLITE_OK);
  EXPECT_NE(why.find("cannot store TEXT value in INTEGER column"), std::string::npos) << why;
  EXPECT_NE(try_sql(path, "UPDATE frame SET t = 5"), SQLITE_OK)
      << "an integer is not a REAL either";
  EXPECT_NE(try_sql(path, "UPDATE scene SET frame_count = 'many'"), SQLITE_OK);
  EXPECT_NE(try_sql(path, "UPDATE run SET dt = x'00'"), SQLITE_OK);
  // What the writer stores passes, and -0.0 still reads back as -0.0 (see RoundTripIsBitExact).
  EXPECT_EQ(try_sql(path, "UPDATE actor_state SET x = x + 0.0"), SQLITE_OK);
}

TEST(LogTypes, AnOldLogWithTextInARealColumnIsAnErrorNamingIt) {
  const std::string path = fresh_path("loose_text");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(6, 2, 22), {{"ego", 0, 5}});
  }
  bevsim::test::make_pre_strict_log(path);
  const LogReader reader = LogReader::open(path);
  const std::int64_t scene = reader.scenes().at(0).id;
  EXPECT_EQ(reader.read_scene_frames(scene).size(), 6u) << "an old log without bad values reads";
  exec_sql(path, "UPDATE actor_state SET x = 5 WHERE actor_id = 'ego' AND frame_id = 2");
  EXPECT_EQ(reader.read_scene_frames(scene).at(1).ego.pose.x, 5.0) << "an integer is a number";
  exec_sql(path, "UPDATE actor_state SET y = 'abc' WHERE actor_id = 'ego' AND frame_id = 3");
  std::string msg = error_of([&] { reader.read_scene_frames(scene); });
  EXPECT_NE(
      msg.find(
          path +
          ": corrupt log: scene 1: frame id 3, actor 'ego': actor_state.y is TEXT, not a number"),
      std::string::npos)
      << msg;
  exec_sql(path, "UPDATE actor_state SET y = 0.5; UPDATE frame SET t = x'01' WHERE id = 4");
  msg = error_of([&] { reader.read_scene_frames(scene); });
  EXPECT_NE(msg.find("frame id 4: frame.t is BLOB, not a number"), std::string::npos) << msg;
  // A strict log refuses to take the bad rows of a loose one.
  exec_sql(path, "UPDATE frame SET t = 'late' WHERE id = 4");
  const std::string main_log = fresh_path("strict_main");
  LogWriter main = LogWriter::open(main_log);
  msg = error_of([&] { main.append_log(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_EQ(count_rows(main_log, "frame"), 0) << "all or nothing";
}

// Two scenes of one ego over the same frames would count them twice: the writer refuses the
// second (and the readers refuse such a log, tests/tools/bad_input_test.cpp).
TEST(Log, OverlappingScenesOfOneEgoAreRefused) {
  const std::string path = fresh_path("overlap");
  LogWriter w = LogWriter::open(path);
  const Recording r = make_recording(20, 2, 23);
  w.begin_run(r.run);
  for (const Frame& f : r.frames) w.add_frame(f);
  w.add_scene({"ego", 0, 9});
  w.add_scene({"ego", 10, 19});  // after it: fine
  w.add_scene({"veh0", 5, 9});   // another ego: fine
  const std::string msg = error_of([&] { w.add_scene({"ego", 9, 12}); });
  EXPECT_NE(msg.find("add_scene(ego 'ego'): frames [9, 12] overlap the ego's scene over [0, 9]"), std::string::npos)
      << msg;
}

TEST(LogTypes, ScenesOutsideTheirRunAndMissingFramesAreErrors) {
  const std::string path = fresh_path("tampered");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(20, 2, 23), {{"ego", 0, 19}, {"veh0", 5, 9}});
  }
  EXPECT_EQ(summarize_log(LogReader::open(path)).scene_frames, 25);
  exec_sql(path, "UPDATE scene SET frame_count = 10000000 WHERE id = 2");
  std::string msg = error_of([&] { summarize_log(LogReader::open(path)); });
  EXPECT_NE(
      msg.find(path +
               ": corrupt log: scene 2: frame_count 10000000 does not match its frames [5, 9]"),
      std::string::npos)
      << msg;
  exec_sql(path,
           "UPDATE scene SET frame_count = 5 WHERE id = 2; DELETE FROM frame WHERE idx >= 10");
  msg = error_of([&] { summarize_log(LogReader::open(path)); });
  EXPECT_NE(msg.find("corrupt log: run 1 (scenario merge-03, seed 42) should have 20 frames"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("but 10 are stored; its scenes 1,2 cannot be read"), std::string::npos) << msg;
}

TEST(LogRoutes, ScenesKeepTheirRoutesThroughReopeningAndAppending) {
  const std::string path = fresh_path("routes");
  const Recording a = make_recording(30, 5, 11);
  const std::vector<std::string> route = {"e1", "-e2", ":J0_0_0x", "e3"};
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, a, {{"ego", 0, 29, route}, {"veh2", 2, 20}});
  }
  const auto metas = LogReader::open(path).scenes();
  ASSERT_EQ(metas.size(), 2u);
  EXPECT_EQ(metas[0].route, route);
  EXPECT_TRUE(metas[1].route.empty());
  EXPECT_EQ(LogReader::open(path).scene(metas[0].id).route, route);

  // A part appended into another log keeps its routes on the renumbered scenes.
  const std::string main_path = fresh_path("routes_main");
  {
    LogWriter w = LogWriter::open(main_path);
    write_run(w, make_recording(20, 3, 12, 0.0), {{"ego", 0, 19, {"x"}}});
    w.append_log(path);
  }
  const auto merged = LogReader::open(main_path).scenes();
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].route, std::vector<std::string>{"x"});
  EXPECT_EQ(merged[1].route, route);
  EXPECT_TRUE(merged[2].route.empty());
}

TEST(LogRoutes, ALogFromBeforeRoutesReadsWithoutThemAndGetsTheTableOnAppend) {
  const std::string path = fresh_path("routes_old");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(20, 3, 13), {{"ego", 0, 19, {"a"}}});
  }
  test::exec_sql(path, "DROP TABLE scene_route");
  ASSERT_EQ(LogReader::open(path).scenes().size(), 1u);
  EXPECT_TRUE(LogReader::open(path).scenes()[0].route.empty());
  {
    LogWriter w = LogWriter::open(path);  // adds the table, changes nothing else
    write_run(w, make_recording(20, 3, 14, 0.0), {{"ego", 0, 19, {"b", "c"}}});
  }
  const auto metas = LogReader::open(path).scenes();
  ASSERT_EQ(metas.size(), 2u);
  EXPECT_TRUE(metas[0].route.empty());
  EXPECT_EQ(metas[1].route, (std::vector<std::string>{"b", "c"}));
}

TEST(LogRoutes, BadRoutesAreRefusedOnWriteAndNamedOnRead) {
  const std::string path = fresh_path("routes_bad");
  LogWriter w = LogWriter::open(path);
  const Recording a = make_recording(10, 2, 15);
  w.begin_run(a.run);
  for (const Frame& f : a.frames) w.add_frame(f);
  EXPECT_NE(error_of([&] { w.add_scene({"ego", 0, 9, {"a b"}}); }).find("route edge `a b`"), std::string::npos);
  EXPECT_NE(error_of([&] { w.add_scene({"ego", 0, 9, {""}}); }).find("route edge ``"), std::string::npos);
  w.add_scene({"ego", 0, 9, {"a", "b"}});
  w.commit_run();
  test::exec_sql(path, "UPDATE scene_route SET edges = 'a  b'");
  const std::string msg = error_of([&] { LogReader::open(path).scenes(); });
  EXPECT_NE(msg.find("corrupt log: scene 1: scene_route.edges `a  b`"), std::string::npos) << msg;
}

TEST(Log, AClosedLogIsOneFileAndReadingItLeavesNoneBeside) {
  const std::string path = fresh_path("one_file");
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(10, 2, 21), {{"ego", 0, 9}});
    EXPECT_TRUE(fs::exists(path + "-wal")) << "a writer works in WAL mode";
  }
  EXPECT_FALSE(fs::exists(path + "-wal"));
  EXPECT_FALSE(fs::exists(path + "-shm"));
  {
    const LogReader reader = LogReader::open(path);
    EXPECT_EQ(reader.scenes().size(), 1u);
    EXPECT_EQ(reader.read_scene_frames(reader.scenes()[0].id).size(), 10u);
  }
  EXPECT_FALSE(fs::exists(path + "-wal")) << "a reader (logs info, train) leaves nothing beside the log";
  EXPECT_FALSE(fs::exists(path + "-shm"));
  // The next writer appends as before.
  {
    LogWriter w = LogWriter::open(path);
    write_run(w, make_recording(10, 2, 22, 0.0), {{"ego", 0, 9}});
  }
  EXPECT_EQ(LogReader::open(path).scenes().size(), 2u);
}

}  // namespace
}  // namespace bevsim
