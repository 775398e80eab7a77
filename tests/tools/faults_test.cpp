// Faults: SIGKILL and SIGINT of `run`, `regress`, `record` and `train` while they work. Each test
// starts the bevsim binary in a process group of its own, signals it once it is busy (workers
// forked, or training steps logged), and checks what tools/workers.hpp and the commands promise:
// no process of the group outlives the kill (workers die with their parent), nothing is left in
// /tmp or next to the outputs, no partial output, and a re-run completes the work.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/log/log.hpp"
#include "sim/world/io.hpp"
#include "tests/support/log_edit.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
namespace fs = std::filesystem;
using bevsim::read_file;
using bevsim::test::run_bevsim;
using Clock = std::chrono::steady_clock;

const std::string kRoot = BEVSIM_SOURCE_DIR;

std::string tmp(const std::string& name) { return bevsim::test::test_path("faults", name); }

// Starts `bevsim <args>` as the leader of a new process group, stdout and stderr into `log`.
// The log is truncated before the fork, so that a poll of it never reads an earlier run's lines.
pid_t spawn_bevsim(const std::vector<std::string>& args, const std::string& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(log + ": cannot open for writing");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<std::string> all = {BEVSIM_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(BEVSIM_BINARY, argv.data());
    ::_exit(127);
  }
  ::close(fd);
  ::setpgid(pid, pid);  // both sides, so that the group exists before either goes on
  return pid;
}

// The live (non-zombie) processes of process group `pgid`.
std::vector<int> group_members(pid_t pgid) {
  std::vector<int> members;
  std::error_code ec;
  for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(it->path() / "stat");
    std::string stat;
    std::getline(in, stat);
    const std::size_t paren = stat.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream fields(stat.substr(paren + 2));
    char state = 0;
    int ppid = 0, pgrp = 0;
    fields >> state >> ppid >> pgrp;
    if (pgrp == pgid && state != 'Z') members.push_back(std::stoi(name));
  }
  return members;
}

// Polls `done` every 20 ms for up to `seconds`.
bool wait_until(const std::function<bool()>& done, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

// Waits for `pid` to end (killing it after `seconds`) and returns its wait status.
int reap(pid_t pid, double seconds) {
  int status = 0;
  const bool ended = wait_until([&] { return ::waitpid(pid, &status, WNOHANG) == pid; }, seconds);
  if (!ended) {
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    ADD_FAILURE() << "bevsim did not end within " << seconds << " s";
  }
  return status;
}

bool log_has(const std::string& log, const std::string& text) {
  std::error_code ec;
  return fs::exists(log, ec) && read_file(log).find(text) != std::string::npos;
}

std::set<std::string> work_folders() {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it("/tmp", ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind("bevsim-work-", 0) == 0) out.insert(it->path().string());
  return out;
}

// Names under `dir` (recursively) that a killed or stopped command must not leave: temporary
// files of atomic writes, part logs, SQLite side files.
std::vector<std::string> leftovers(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::string tail = name.size() > 4 ? name.substr(name.size() - 4) : "";
    if (name.find(".tmp.") != std::string::npos || name.find(".part-") != std::string::npos || tail == "-wal" ||
        tail == "-shm")
      out.push_back(it->path().string());
  }
  return out;
}

// A short suite of 4 runs (2 scenarios x 2 seeds, 8 s each), written next to the test's outputs.
std::string short_suite() {
  const std::string path = tmp("suite.yaml");
  std::ofstream(path) << "name: faults\n"
                      << "scenarios: [" << kRoot << "/scenarios/redlight_queue/redlight_queue.yaml, " << kRoot
                      << "/scenarios/highway/highway.yaml]\n"
                      << "seeds: [1, 2]\n"
                      << "duration_s: 8\n";
  return path;
}

// SIGKILL of the parent alone (not its group), the fault that used to leave orphans.
void expect_no_orphans(pid_t pgid) {
  std::vector<int> left;
  EXPECT_TRUE(wait_until([&] { return (left = group_members(pgid)).empty(); }, 10.0))
      << left.size() << " process(es) of the killed bevsim still run, e.g. pid " << left.front();
}

TEST(Faults, RunSigkillLeavesNoOrphanNorScratchAndARerunCompletes) {
  const std::string suite = short_suite(), out = tmp("run-kill"), log = tmp("run-kill.log");
  fs::remove_all(out);
  const auto before = work_folders();
  const std::vector<std::string> args = {"run", suite, "--policy", "cv", "-j", "2", "--out", out};
  const pid_t pid = spawn_bevsim(args, log);
  ASSERT_TRUE(wait_until([&] { return group_members(pid).size() >= 3; }, 60.0)) << read_file(log);
  ::kill(pid, SIGKILL);
  const int status = reap(pid, 10.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  expect_no_orphans(pid);
  EXPECT_EQ(work_folders(), before) << "a /tmp/bevsim-work-* folder was left";
  EXPECT_FALSE(fs::exists(out + "/results.json")) << "a killed run wrote results";
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
  ASSERT_EQ(run_bevsim("run " + suite + " --policy cv -j 2 --out " + out, log + ".2"), 0) << read_file(log + ".2");
  const auto results = nlohmann::json::parse(read_file(out + "/results.json"));
  EXPECT_EQ(results["scenarios"].size(), 4u);
  EXPECT_EQ(results["summary"]["failed"], 0);
}

TEST(Faults, RunSigintOfTheGroupStopsEveryWorkerAndDiesOfSigint) {
  const std::string suite = short_suite(), out = tmp("run-int"), log = tmp("run-int.log");
  fs::remove_all(out);
  const pid_t pid = spawn_bevsim({"run", suite, "--policy", "cv", "-j", "2", "--out", out}, log);
  ASSERT_TRUE(wait_until([&] { return group_members(pid).size() >= 3; }, 60.0)) << read_file(log);
  ::kill(-pid, SIGINT);  // what Ctrl-C in a terminal does
  const int status = reap(pid, 20.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << "status " << status << ": " << read_file(log);
  EXPECT_TRUE(group_members(pid).empty());
  EXPECT_TRUE(log_has(log, "stopped by Interrupt")) << read_file(log);
  EXPECT_FALSE(fs::exists(out + "/results.json"));
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
}

// Two commands on one output: the second is refused while the first writes it (W4 of the ninth
// hostile run: a second record removed the first one's part logs), and runs once it has ended.
TEST(Faults, ASecondCommandOnTheSameOutIsRefusedWhileTheFirstRuns) {
  const std::string suite = short_suite(), out = tmp("locked"), log = tmp("locked.log");
  const std::string busy = tmp("busy.yaml");  // 30 runs of idm on the highway: seconds of work
  std::ofstream(busy) << "name: busy\nscenarios: [" << kRoot << "/scenarios/highway/highway.yaml]\nseeds: [1";
  for (int seed = 2; seed <= 30; ++seed) std::ofstream(busy, std::ios::app) << ", " << seed;
  std::ofstream(busy, std::ios::app) << "]\n";
  fs::remove_all(out);
  const pid_t pid = spawn_bevsim({"run", busy, "--policy", "idm", "-j", "1", "--out", out}, log);
  ASSERT_TRUE(wait_until([&] { return group_members(pid).size() >= 2; }, 60.0)) << read_file(log);
  for (const char* policy : {"idm", "cv"}) {
    EXPECT_EQ(run_bevsim("run " + suite + " --policy " + policy + " --duration 2 --out " + out, log + ".2"), 2);
    EXPECT_TRUE(log_has(log + ".2", "--out: " + out + ": in use by another bevsim command")) << read_file(log + ".2");
  }
  ::kill(-pid, SIGINT);
  reap(pid, 20.0);
  EXPECT_TRUE(group_members(pid).empty());
  ASSERT_EQ(run_bevsim("run " + suite + " --policy cv --duration 2 --out " + out, log + ".3"), 0) << read_file(log + ".3");
}

TEST(Faults, RegressSigkillAndSigintOfTheParentThenARerunWritesTheBaseline) {
  const std::string suite = short_suite(), out = tmp("regress"), base = tmp("base/baseline.json"),
                    log = tmp("regress.log");
  fs::remove_all(out);
  fs::remove_all(tmp("base"));
  const auto before = work_folders();
  const std::vector<std::string> args = {"regress", suite, "--policy", "cv", "-j", "2", "--baseline", base,
                                         "--update-baseline", "--out", out};
  for (const int signal : {SIGKILL, SIGINT}) {
    const pid_t pid = spawn_bevsim(args, log);
    ASSERT_TRUE(wait_until([&] { return group_members(pid).size() >= 3; }, 60.0)) << read_file(log);
    ::kill(pid, signal);  // the parent only: it must take its workers down itself
    const int status = reap(pid, 20.0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << strsignal(signal) << ": " << read_file(log);
    expect_no_orphans(pid);
    EXPECT_FALSE(fs::exists(base)) << "a baseline from an unfinished run";
    EXPECT_EQ(leftovers(tmp("base")), std::vector<std::string>{});
  }
  EXPECT_EQ(work_folders(), before);
  ASSERT_EQ(run_bevsim("regress " + suite + " --policy cv -j 2 --baseline " + base + " --update-baseline --out " + out,
                       log + ".2"),
            0)
      << read_file(log + ".2");
  EXPECT_EQ(nlohmann::json::parse(read_file(base))["scenarios"].size(), 4u);
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
}

// (scenario, seed) -> number of runs of it in the log.
std::map<std::pair<std::string, std::int64_t>, int> runs_in(const std::string& db) {
  std::map<std::pair<std::string, std::int64_t>, std::set<std::int64_t>> runs;
  for (const bevsim::SceneMeta& s : bevsim::LogReader::open(db).scenes()) runs[{s.scenario, s.seed}].insert(s.run_id);
  std::map<std::pair<std::string, std::int64_t>, int> out;
  for (const auto& [key, ids] : runs) out[key] = static_cast<int>(ids.size());
  return out;
}

const std::string kRecordArgs = " --egos all --min-scene-s 2";

// The uninterrupted recording of the short suite, to compare the resumed ones with.
const bevsim::LogSummary& reference_log() {
  static const bevsim::LogSummary summary = [] {
    const std::string db = tmp("reference.db");
    fs::remove(db);
    EXPECT_EQ(run_bevsim("record " + short_suite() + kRecordArgs + " -j 2 --out " + db, db + ".log"), 0)
        << read_file(db + ".log");
    return bevsim::summarize_log(bevsim::LogReader::open(db));
  }();
  return summary;
}

void expect_same_log(const std::string& db) {
  const bevsim::LogSummary got = bevsim::summarize_log(bevsim::LogReader::open(db));
  const bevsim::LogSummary& want = reference_log();
  EXPECT_EQ(got.scene_count, want.scene_count);
  EXPECT_EQ(got.run_count, want.run_count);
  EXPECT_EQ(got.scene_frames, want.scene_frames);
  for (const auto& [pair, n] : runs_in(db)) EXPECT_EQ(n, 1) << pair.first << " seed " << pair.second << " twice";
}

// Kills `record -j 2` with `signal` once its first result is in, then checks the state it left
// and that `--resume` finishes the log as one uninterrupted record would have written it.
void kill_record_and_resume(int signal, const std::string& name) {
  const std::string suite = short_suite(), db = tmp(name + "/logs.db"), log = tmp(name + ".log");
  fs::remove_all(tmp(name));
  fs::create_directories(tmp(name));
  const pid_t pid = spawn_bevsim({"record", suite, "--egos", "all", "--min-scene-s", "2", "-j", "2", "--out", db}, log);
  ASSERT_TRUE(wait_until([&] { return log_has(log, "[1/4]") && group_members(pid).size() >= 2; }, 120.0))
      << read_file(log);
  ::kill(pid, signal);
  const int status = reap(pid, 20.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << strsignal(signal) << ": " << read_file(log);
  expect_no_orphans(pid);
  if (signal != SIGKILL) {
    // A stop that could clean up did: no part folder, no SQLite side files.
    EXPECT_EQ(leftovers(tmp(name)), std::vector<std::string>{});
    EXPECT_TRUE(log_has(log, "--resume")) << read_file(log);
  }
  // What the log holds is whole runs, each once.
  const auto committed = runs_in(db);
  for (const auto& [pair, n] : committed) EXPECT_EQ(n, 1);
  EXPECT_LT(committed.size(), 4u);
  // Appending again without --resume would duplicate those runs: refused, before any work.
  if (!committed.empty()) {
    EXPECT_EQ(run_bevsim("record " + suite + kRecordArgs + " -j 2 --out " + db, log + ".dup"), 2);
    EXPECT_TRUE(log_has(log + ".dup", "--resume")) << read_file(log + ".dup");
  }
  ASSERT_EQ(run_bevsim("record " + suite + kRecordArgs + " -j 2 --resume --out " + db, log + ".2"), 0)
      << read_file(log + ".2");
  // (Before the checks below open the log: a read-only SQLite reader leaves -wal/-shm behind.)
  EXPECT_EQ(leftovers(tmp(name)), std::vector<std::string>{}) << "the next record removes a killed one's parts";
  expect_same_log(db);
  // Everything is in: a third run has nothing to do.
  ASSERT_EQ(run_bevsim("record " + suite + kRecordArgs + " --resume --out " + db, log + ".3"), 0);
  EXPECT_TRUE(log_has(log + ".3", "nothing to do")) << read_file(log + ".3");
}

TEST(Faults, RecordSigkillKeepsWholeRunsAndResumeCompletesTheLog) { kill_record_and_resume(SIGKILL, "record-kill"); }

TEST(Faults, RecordSigintCleansUpAndResumeCompletesTheLog) { kill_record_and_resume(SIGINT, "record-int"); }

#ifdef BEVSIM_HAVE_GPT
// A small log for the train tests: the red-light queue, recorded once per test process.
const std::string& train_log() {
  static const std::string db = [] {
    const std::string path = tmp("train-data.db");
    fs::remove(path);
    EXPECT_EQ(run_bevsim("record " + kRoot + "/scenarios/redlight_queue/redlight_queue.yaml --egos all "
                         "--min-scene-s 10 --out " + path,
                         path + ".log"),
              0)
        << read_file(path + ".log");
    return path;
  }();
  return db;
}

// Step numbers of the `train` rows of a curves file, in file order.
std::vector<long> train_rows(const std::string& csv) {
  std::vector<long> steps;
  std::istringstream in(read_file(csv));
  std::string line;
  while (std::getline(in, line))
    if (line.find(",train,") != std::string::npos) steps.push_back(std::stol(line));
  return steps;
}

std::vector<long> one_to(long n) {
  std::vector<long> v;
  for (long i = 1; i <= n; ++i) v.push_back(i);
  return v;
}

const std::string kTrainArgs = " --preset tiny --stride 10 --log-every 1 --val-every 1000";

TEST(Faults, TrainSigintSavesACheckpointExitsZeroAndResumes) {
  const std::string data = train_log(), model = tmp("int/model.pt"), log = tmp("train-int.log");
  fs::remove_all(tmp("int"));
  const pid_t pid = spawn_bevsim({"train", "--data", data, "--preset", "tiny", "--stride", "10", "--log-every", "1",
                                  "--val-every", "1000", "--save-every", "1000", "--steps", "100000", "--out", model},
                                 log);
  ASSERT_TRUE(wait_until([&] { return log_has(log, "step      3  train"); }, 120.0)) << read_file(log);
  // Another train into the same --out is refused while this one runs (its lock file is beside
  // the model), and gone once it has ended.
  EXPECT_EQ(run_bevsim("train --data " + data + kTrainArgs + " --steps 5 --out " + model, log + ".other"), 2);
  EXPECT_TRUE(log_has(log + ".other", "--out: " + model + ": in use by another bevsim command"))
      << read_file(log + ".other");
  EXPECT_TRUE(fs::exists(tmp("int/.model.pt.lock")));
  ::kill(pid, SIGINT);
  const int status = reap(pid, 60.0);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(log);
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(log);
  EXPECT_TRUE(log_has(log, "stopped by Interrupt at step")) << read_file(log);
  // The checkpoint holds the step the log names, and the curves end there.
  const std::vector<long> rows = train_rows(tmp("int/model.train.csv"));
  ASSERT_FALSE(rows.empty());
  const long stopped_at = rows.back();
  EXPECT_EQ(rows, one_to(stopped_at));
  EXPECT_TRUE(log_has(log, "saved " + model + " at step " + std::to_string(stopped_at))) << read_file(log);
  EXPECT_EQ(leftovers(tmp("int")), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(tmp("int/.model.pt.lock")));
  const std::string more = std::to_string(stopped_at + 2);
  ASSERT_EQ(run_bevsim("train --data " + data + kTrainArgs + " --steps " + more + " --resume --out " + model, log + ".2"),
            0)
      << read_file(log + ".2");
  EXPECT_TRUE(log_has(log + ".2", "resuming " + model + " at step " + std::to_string(stopped_at)));
  EXPECT_EQ(train_rows(tmp("int/model.train.csv")), one_to(stopped_at + 2));
}

TEST(Faults, TrainSigkillLeavesTheLastCheckpointAndResumeKeepsOneRowPerStep) {
  const std::string data = train_log(), model = tmp("kill/model.pt"), log = tmp("train-kill.log");
  fs::remove_all(tmp("kill"));
  const pid_t pid = spawn_bevsim({"train", "--data", data, "--preset", "tiny", "--stride", "10", "--log-every", "1",
                                  "--val-every", "1000", "--save-every", "2", "--steps", "100000", "--out", model},
                                 log);
  // Past a checkpoint (step 2, 4, ...), with rows logged after it.
  ASSERT_TRUE(wait_until([&] { return log_has(log, "step      5  train"); }, 120.0)) << read_file(log);
  ::kill(pid, SIGKILL);
  reap(pid, 10.0);
  expect_no_orphans(pid);
  const std::vector<long> logged = train_rows(tmp("kill/model.train.csv"));
  ASSERT_GE(logged.size(), 5u);
  const long resumed_from = logged.back() / 2 * 2;  // the last checkpoint before the kill
  const std::string more = std::to_string(logged.back() + 2);
  ASSERT_EQ(run_bevsim("train --data " + data + kTrainArgs + " --save-every 2 --steps " + more + " --resume --out " + model,
                       log + ".2"),
            0)
      << read_file(log + ".2");
  const std::string resumed = read_file(log + ".2");
  const std::size_t at = resumed.find("resuming " + model + " at step ");
  ASSERT_NE(at, std::string::npos) << resumed;
  EXPECT_LE(std::stol(resumed.substr(at + ("resuming " + model + " at step ").size())), resumed_from);
  // One row per step: the rows logged after the last checkpoint were dropped, then trained again.
  EXPECT_EQ(train_rows(tmp("kill/model.train.csv")), one_to(logged.back() + 2));
  EXPECT_EQ(leftovers(tmp("kill")), std::vector<std::string>{}) << "train removes a killed write's temporary file";
}

// finetune: SIGINT during a long run stops after the step in progress, saves a checkpoint at
// that step, exits 0 and leaves nothing behind; --resume continues with one rollout row per step.
TEST(Faults, FinetuneSigintSavesACheckpointExitsZeroAndResumes) {
  const std::string data = train_log(), dir = tmp("ft-int"), log = tmp("ft-int.log");
  fs::remove_all(dir);
  const std::string start = dir + "/start.pt", model = dir + "/model.pt";
  ASSERT_EQ(run_bevsim("train --data " + data + kTrainArgs + " --steps 1 --out " + dir + "/pre.pt --export " + start,
                       log + ".0"),
            0)
      << read_file(log + ".0");
  const std::string suite = kRoot + "/scenarios/redlight_queue/redlight_queue.yaml";
  const pid_t pid = spawn_bevsim({"finetune", "--model", start, "--suite", suite, "--data", data, "--rollout-s", "2",
                                  "--updates", "1", "--eval-every", "0", "--save-every", "1000", "--steps", "100000",
                                  "--out", model},
                                 log);
  ASSERT_TRUE(wait_until([&] { return log_has(log, "finetune: step 2/"); }, 120.0)) << read_file(log);
  ::kill(pid, SIGINT);
  const int status = reap(pid, 60.0);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(log);
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(log);
  EXPECT_TRUE(log_has(log, "stopped by Interrupt at step")) << read_file(log);
  auto rollout_rows = [&] {
    std::vector<long> steps;
    std::istringstream in(read_file(dir + "/model.finetune.csv"));
    std::string line;
    while (std::getline(in, line))
      if (line.find(",rollout,") != std::string::npos) steps.push_back(std::stol(line));
    return steps;
  };
  const std::vector<long> rows = rollout_rows();
  ASSERT_FALSE(rows.empty());
  const long stopped_at = rows.back();
  EXPECT_EQ(rows, one_to(stopped_at));
  EXPECT_TRUE(log_has(log, "saved " + model + " at step " + std::to_string(stopped_at))) << read_file(log);
  EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
  const std::string more = std::to_string(stopped_at + 1);
  ASSERT_EQ(run_bevsim("finetune --model " + start + " --suite " + suite + " --data " + data +
                           " --rollout-s 2 --updates 1 --eval-every 0 --steps " + more + " --resume --out " + model,
                       log + ".2"),
            0)
      << read_file(log + ".2");
  EXPECT_TRUE(log_has(log + ".2", "resuming " + model + " at step " + std::to_string(stopped_at))) << read_file(log + ".2");
  EXPECT_EQ(rollout_rows(), one_to(stopped_at + 1));
}

#endif  // BEVSIM_HAVE_GPT

// The files of a folder (recursively) with their contents.
std::map<std::string, std::string> folder_contents(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) out[fs::relative(entry.path(), dir).string()] = read_file(entry.path().string());
  return out;
}

// predict makes its strips in a scratch folder and swaps them in with prediction.json at the end:
// a predict killed by SIGTERM leaves an earlier prediction in --out whole, with its own pictures,
// and the next predict removes the dead one's scratch folder.
TEST(Faults, PredictSigtermKeepsTheEarlierPredictionWithItsOwnStrips) {
  const std::string out = tmp("predict-term"), log = tmp("predict-term.log");
  fs::remove_all(out);
  const std::vector<std::string> args = {
      "predict", kRoot + "/scenarios/redlight_queue/redlight_queue.yaml", "--model",
      kRoot + "/agent/models/bevgpt-small.pt", "--horizon-s", "1", "--every", "20", "--out", out};
  auto command_line = [](const std::vector<std::string>& words) {
    std::string line;
    for (const std::string& w : words) line += w + " ";
    return line;
  };
  ASSERT_EQ(run_bevsim(command_line(args) + "--actions logged", log + ".1"), 0) << read_file(log + ".1");
  const auto before = folder_contents(out);
  ASSERT_GT(before.size(), 3u) << "prediction.json and some strips";

  std::vector<std::string> model_actions = args;
  model_actions.insert(model_actions.end(), {"--actions", "model"});
  const pid_t pid = spawn_bevsim(model_actions, log);
  ASSERT_TRUE(wait_until([&] { return log_has(log, "3 scene(s)"); }, 120.0)) << read_file(log);
  ::kill(pid, SIGTERM);
  const int status = reap(pid, 10.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << read_file(log);
  EXPECT_EQ(folder_contents(out), before) << "the killed predict changed the earlier prediction";
  // It stopped at the next frame, said so, and took its scratch folder with it.
  EXPECT_TRUE(log_has(log, "predict: stopped by Terminated")) << read_file(log);
  for (const auto& entry : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind("predict-term.part-", 0), 0u)
        << entry.path() << ": the stopped predict left its scratch folder";

  ASSERT_EQ(run_bevsim(command_line(model_actions), log + ".2"), 0) << read_file(log + ".2");
  EXPECT_EQ(nlohmann::json::parse(read_file(out + "/prediction.json"))["actions"], "model");
  // (Only this test's names: other tests write next to it meanwhile.)
  for (const auto& entry : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind("predict-term.part-", 0), 0u)
        << entry.path() << ": the scratch folder of the killed predict is left";
}

// render stops at the next frame on SIGINT: it says so, dies of the signal and leaves no scratch
// folder; --out keeps the frames of the render before.
TEST(Faults, RenderSigintStopsAtTheNextFrameAndLeavesNoScratch) {
  const std::string out = tmp("render-int"), log = tmp("render-int.log"), scenario = tmp("render-long.yaml");
  fs::remove_all(out);
  std::ofstream(scenario) << "name: long\nnetwork: " << kRoot << "/scenarios/redlight_queue/redlight_queue.net.xml\n"
                          << "routes: [" << kRoot << "/scenarios/redlight_queue/queue.trips.xml]\n"
                          << "duration_s: 50\nego: {id: ego}\n";
  ASSERT_EQ(run_bevsim("render " + scenario + " --duration 0.5 --out " + out, log + ".1"), 0) << read_file(log + ".1");
  const auto before = folder_contents(out);
  ASSERT_FALSE(before.empty());
  const pid_t pid = spawn_bevsim({"render", scenario, "--scale", "8", "--out", out}, log);
  ASSERT_TRUE(wait_until([&] { return log_has(log, "10 frames"); }, 60.0)) << read_file(log);
  ::kill(pid, SIGINT);
  const int status = reap(pid, 20.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << "status " << status << ": " << read_file(log);
  EXPECT_TRUE(log_has(log, "render: stopped by Interrupt")) << read_file(log);
  EXPECT_EQ(folder_contents(out), before) << "the stopped render changed the earlier one";
  for (const auto& entry : fs::directory_iterator(fs::path(out).parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind("render-int.part-", 0), 0u)
        << entry.path() << ": the stopped render left its scratch folder";
}

// A run that cannot write one file of --out (here run.json, the last one it writes, is a folder)
// exits 2 naming it and leaves the earlier run's files as they were: --out never holds the
// trajectories and results of one run beside the run.json of another. (A full disk fails the
// same way; the test cannot fill one.)
TEST(Faults, RunThatCannotWriteAFileOfOutLeavesTheEarlierRunWhole) {
  const std::string out = tmp("run-unwritable"), log = tmp("run-unwritable.log");
  fs::remove_all(out);
  const std::string suite = tmp("unwritable.yaml");
  std::ofstream(suite) << "name: unwritable\nscenarios: [" << kRoot
                       << "/scenarios/redlight_queue/redlight_queue.yaml]\nseeds: [1, 2]\nduration_s: 2\n";
  ASSERT_EQ(run_bevsim("run " + suite + " --policy cv --out " + out, log + ".1"), 0) << read_file(log + ".1");
  fs::remove(out + "/run.json");
  fs::create_directory(out + "/run.json");
  const auto before = folder_contents(out);
  EXPECT_EQ(run_bevsim("run " + suite + " --policy expert --out " + out, log), 2) << read_file(log);
  EXPECT_TRUE(log_has(log, out + "/run.json: cannot write: it is a folder")) << read_file(log);
  EXPECT_EQ(folder_contents(out), before) << "the failed run replaced some of the earlier run's files";
  EXPECT_EQ(leftovers(out), std::vector<std::string>{});
}

// A record whose append into --out fails (here a trigger of the log refuses new runs) exits 2
// with SQLite's reason and takes its folder of part logs with it.
TEST(Faults, RecordWhoseAppendFailsLeavesNoPartLogs) {
  const std::string dir = tmp("record-append"), log = tmp("record-append.log");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string db = dir + "/l.db";
  std::ofstream(dir + "/s.yaml") << "name: s\nnetwork: " << kRoot << "/scenarios/redlight_queue/redlight_queue.net.xml\n"
                                 << "routes: [" << kRoot << "/scenarios/redlight_queue/queue.trips.xml]\n"
                                 << "duration_s: 2\nego: {id: ego}\n";
  ASSERT_EQ(run_bevsim("record " + dir + "/s.yaml --min-scene-s 0 --out " + db, log + ".1"), 0) << read_file(log + ".1");
  bevsim::test::exec_sql(db, "CREATE TRIGGER refuse BEFORE INSERT ON run BEGIN SELECT raise(abort, 'no more runs'); END");
  std::ofstream(dir + "/s2.yaml") << read_file(dir + "/s.yaml").replace(0, 7, "name: t");
  EXPECT_EQ(run_bevsim("record " + dir + "/s2.yaml --min-scene-s 0 --out " + db, log), 2) << read_file(log);
  EXPECT_TRUE(log_has(log, "no more runs")) << read_file(log);
  EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
}

}  // namespace
