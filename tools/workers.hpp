// Runs suite items in worker processes: libsumo holds one simulation per process, so
// parallel runs are processes, never threads. Each item runs in a fresh forked child (which
// also isolates crashes); a child that crashes or outlives its timeout is killed and the item
// is reported as failed, and the suite carries on. Results come back in item order, so the
// output does not depend on the worker count.
//
// Faults: a worker dies with its parent (PR_SET_PDEATHSIG), even when the parent is killed with
// SIGKILL, and stays in the parent's process group, so `kill -- -PGID` (or Ctrl-C in a terminal)
// reaches all of them. A worker hands its result back through an anonymous in-memory file
// (memfd), so a killed run leaves nothing in /tmp. SIGINT, SIGTERM or SIGHUP stop the run
// cleanly: the parent kills and reaps its workers, calls `on_interrupt` and then dies of the same
// signal (the shell sees 130 for SIGINT), without writing any output of its own.
#pragma once

#include <csignal>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sim/world/results.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim::tools {

// The work of one item, run inside the worker process.
using ItemRunner = std::function<ScenarioResult(const SuiteItem& item)>;

struct WorkerOptions {
  int jobs = 1;              // worker processes at a time
  double timeout_s = 600.0;  // per item, wall clock; <= 0 = none
  bool progress = true;      // one line per finished item on stdout
  bool in_process = false;   // run in this process, one after another (for --gui, MPI ranks)
  // Called in the parent as each item's result arrives (in completion order; `index` into the
  // items), e.g. to commit finished work as it comes. May throw; run_items then stops its
  // workers and rethrows.
  std::function<void(std::size_t index, const ScenarioResult& result)> on_result;
  // Called in the parent after SIGINT/SIGTERM/SIGHUP, once every worker is dead, to remove the
  // caller's partial files; the process then dies of the signal.
  std::function<void()> on_interrupt;
};

std::vector<ScenarioResult> run_items(const std::vector<SuiteItem>& items, const ItemRunner& runner,
                                      const WorkerOptions& options);

// The deterministic slice `index` of `count` (1-based index, as in `--shard 2/4`): every count-th
// item starting at index-1, in suite order. Throws bevsim::Error for a bad spec.
std::vector<SuiteItem> shard_items(const std::vector<SuiteItem>& items, const std::string& spec);

// While one is alive, SIGINT, SIGTERM and SIGHUP only record that a stop was asked for, so that
// a command can stop at a clean point (train saves a checkpoint). The handler resets itself: a
// second signal of the same kind kills the process at once, for a user who will not wait.
// Nests (run_items makes one inside a command's). Not thread-safe to construct; the flag itself
// may be read from any thread.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // 0, or the signal that asked to stop.
  static int received();

 private:
  struct sigaction old_[3];
};

// Holds off SIGINT, SIGTERM and SIGHUP while it lives; one that arrives meanwhile is delivered
// when it ends. For a short burst of writes that must land together (the files of a report, the
// swap of predict's pictures), so that a stopped command leaves all of them or none.
class HeldSignals {
 public:
  HeldSignals();
  ~HeldSignals();
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

 private:
  sigset_t before_;
};

// Thrown by stop_point() once a StopSignals has seen a signal, so that the work unwinds (scratch
// folders go with their scopes) to the command, which says so and dies of the signal
// (run_until_stopped).
struct StopRequested {
  int signal;
};
inline void stop_point() {
  if (const int signal = StopSignals::received()) throw StopRequested{signal};
}
// Runs `work` with SIGINT, SIGTERM and SIGHUP turned into StopRequested at its stop points; on
// one, prints "<command>: stopped by <signal>; <kept>" and dies of the signal.
int run_until_stopped(const char* command, const char* kept, const std::function<int()>& work);

// Flushes stdio, then ends the process by `signal` with its default action (so that a calling
// shell sees a death by SIGINT and stops too), or exits 128 + signal if that returns.
[[noreturn]] void die_of_signal(int signal);

// Whether process `pid` of this host is alive (or exists and belongs to someone else).
bool process_alive(int pid);

// "<host>-<pid>" of this process: the tag of scratch files that a later run may delete once this
// process is dead (`stale_scratch`).
std::string scratch_tag();
// Whether a scratch tag "<host>-<pid>" names a process of this host that is no longer alive.
bool stale_scratch(const std::string& tag);

// The scratch folder of this process for an output `out` (a file or a folder), next to it:
// `<out>.part-<host>-<pid>`. What goes there is moved into place when the work is whole.
std::string part_folder(const std::string& out);

// Removes what killed processes left next to `out`: part folders `<out>.part-<host>-<pid>`
// whose process is dead (on this host). Plain files that match `<out>.part-*` are left alone:
// they may be anybody's. Returns how many it removed.
int remove_stale_parts(const std::string& out);

// This process's part folder for `out`, made empty when it is created (after removing those of
// dead processes) and removed with everything left in it when it goes out of scope, however the
// command ends. For outputs that are made aside and moved into place when whole.
class PartFolder {
 public:
  PartFolder(const std::string& out, const std::string& what);
  ~PartFolder();
  PartFolder(const PartFolder&) = delete;
  PartFolder& operator=(const PartFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace bevsim::tools
