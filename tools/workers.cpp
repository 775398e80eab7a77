#include "tools/workers.hpp"

#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>
#include <vector>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"

namespace bevsim::tools {
namespace {

constexpr int kStopSignals[3] = {SIGINT, SIGTERM, SIGHUP};

volatile std::sig_atomic_t g_stop_signal = 0;
int g_stop_depth = 0;

extern "C" void record_stop_signal(int signal) { g_stop_signal = signal; }

// In a fresh worker: the default action for the stop signals (Ctrl-C reaches the whole process
// group; a worker just dies and its parent cleans up).
void default_stop_signals() {
  for (int s : kStopSignals) std::signal(s, SIG_DFL);
}

ScenarioResult failed_result(const SuiteItem& item, const std::string& why) {
  ScenarioResult r;
  r.name = item.scenario.name;
  r.seed = item.seed;
  r.status = "failed";
  r.error = why;
  return r;
}

void print_progress(std::size_t done, std::size_t total, const ScenarioResult& r, double wall_s) {
  std::printf("[%zu/%zu] %-24s seed=%-4d policy=%-8s %-6s ticks=%-5ld ego=%.1fm  %.2fs%s%s\n", done, total,
              r.name.c_str(), r.seed, r.policy.c_str(), r.status.c_str(), r.ticks, r.ego_distance_m, wall_s,
              r.error.empty() ? "" : "  error: ", r.error.c_str());
  // The ego brakes when its policy fails (a documented fallback, counted in policy_failure_share):
  // say so, with the first cause, so that a model that fails at every tick is not taken for one
  // that drives.
  const auto failures = r.counters.find("policy_failures");
  if (failures != r.counters.end() && failures->second > 0) {
    const auto first = std::find_if(r.events.begin(), r.events.end(),
                                    [](const RunEvent& e) { return e.type == "policy_failure"; });
    std::printf("        the policy failed at %.0f decision(s); the ego braked instead%s%s\n", failures->second,
                first == r.events.end() ? "" : ". First: ", first == r.events.end() ? "" : first->detail.c_str());
  }
  std::fflush(stdout);
}

// An anonymous in-memory file that a worker writes its result into: nothing on disk to leave
// behind, whatever kills whom.
int make_result_buffer() {
  const int fd = ::memfd_create("bevsim-worker-result", MFD_CLOEXEC);
  if (fd < 0) throw Error(std::string("cannot create a worker's result buffer (memfd_create): ") + std::strerror(errno));
  return fd;
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

std::string read_all(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw Error(std::string("fstat: ") + std::strerror(errno));
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::pread(fd, text.data() + done, text.size() - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("short read");
    done += static_cast<std::size_t>(n);
  }
  return text;
}

struct Running {
  std::size_t index;
  int result_fd;
  std::chrono::steady_clock::time_point started;
};

// Kills (SIGKILL) and reaps every running worker, and closes their result buffers.
void stop_all(std::map<pid_t, Running>& running) {
  for (const auto& [pid, job] : running) ::kill(pid, SIGKILL);
  for (const auto& [pid, job] : running) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(job.result_fd);
  }
  running.clear();
}

}  // namespace

StopSignals::StopSignals() {
  if (g_stop_depth++ == 0) g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = record_stop_signal;
  sigemptyset(&sa.sa_mask);
  // SA_RESETHAND: the second signal takes the default action. SA_RESTART: no EINTR in the middle
  // of SQLite or file I/O.
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  for (int i = 0; i < 3; ++i) ::sigaction(kStopSignals[i], &sa, &old_[i]);
}

StopSignals::~StopSignals() {
  for (int i = 0; i < 3; ++i) ::sigaction(kStopSignals[i], &old_[i], nullptr);
  --g_stop_depth;
}

int StopSignals::received() { return g_stop_signal; }

void die_of_signal(int signal) {
  std::fflush(nullptr);
  std::signal(signal, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signal);
  ::_exit(128 + signal);
}

bool process_alive(int pid) {
  if (pid <= 0) return false;
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

std::string scratch_tag() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(::getpid());
}

bool stale_scratch(const std::string& tag) {
  const std::size_t dash = tag.rfind('-');
  if (dash == std::string::npos || dash + 1 >= tag.size()) return false;
  const std::string pid_text = tag.substr(dash + 1);
  if (pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9) return false;
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  if (tag.substr(0, dash) != host) return false;  // another machine's (a shared folder): not ours to judge
  const int pid = std::atoi(pid_text.c_str());
  return pid != ::getpid() && !process_alive(pid);
}

int run_until_stopped(const char* command, const char* kept, const std::function<int()>& work) {
  int signal = 0;
  {
    const StopSignals stop;
    try {
      return work();
    } catch (const StopRequested& stopped) {
      signal = stopped.signal;
    }
  }
  std::fprintf(stderr, "\n%s: stopped by %s; %s\n", command, ::strsignal(signal), kept);
  die_of_signal(signal);
}

std::vector<ScenarioResult> run_items(const std::vector<SuiteItem>& items, const ItemRunner& runner,
                                      const WorkerOptions& options) {
  std::vector<ScenarioResult> results(items.size());
  if (options.in_process) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        results[i] = runner(items[i]);
      } catch (const std::exception& e) {
        results[i] = failed_result(items[i], e.what());
      }
      if (options.on_result) options.on_result(i, results[i]);
      if (options.progress)
        print_progress(i + 1, items.size(), results[i],
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return results;
  }

  const StopSignals stop;
  const pid_t parent = ::getpid();
  std::fflush(stdout);
  std::fflush(stderr);
  std::map<pid_t, Running> running;
  std::size_t next = 0, done = 0;
  const int jobs = std::max(1, options.jobs);
  auto interrupted = [&](int signal) {
    const std::size_t stopped = running.size();
    stop_all(running);
    std::fprintf(stderr, "bevsim: stopped by %s: killed %zu running worker(s); %zu of %zu item(s) had finished\n",
                 ::strsignal(signal), stopped, done, items.size());
    if (options.on_interrupt) options.on_interrupt();
    die_of_signal(signal);
  };
  try {
    while (next < items.size() || !running.empty()) {
      if (const int signal = StopSignals::received()) interrupted(signal);
      while (next < items.size() && static_cast<int>(running.size()) < jobs) {
        const int result_fd = make_result_buffer();
        const pid_t pid = ::fork();
        if (pid < 0) {
          ::close(result_fd);
          throw Error("cannot start a worker process (fork failed)");
        }
        if (pid == 0) {
          // The worker: die with the parent, run one item, write its result, and leave without
          // running the parent's destructors or atexit handlers.
          ::prctl(PR_SET_PDEATHSIG, SIGKILL);
          if (::getppid() != parent) ::_exit(4);  // the parent died before prctl took effect
          default_stop_signals();
          int code = 0;
          try {
            const ScenarioResult r = runner(items[next]);
            if (!write_all(result_fd, dump_json(to_json(r, /*with_paths=*/true))))
              throw Error(std::string("cannot hand the result back: ") + std::strerror(errno));
          } catch (const std::exception& e) {
            std::fprintf(stderr, "bevsim worker: %s\n", e.what());
            code = 3;
          }
          std::fflush(stdout);
          std::fflush(stderr);
          ::_exit(code);
        }
        running[pid] = {next, result_fd, std::chrono::steady_clock::now()};
        ++next;
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0 && running.count(pid)) {
        if (const int signal = StopSignals::received()) interrupted(signal);  // its death may be the signal's
        const Running job = running.at(pid);
        running.erase(pid);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.started).count();
        const SuiteItem& item = items[job.index];
        ScenarioResult& r = results[job.index];
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
          try {
            r = scenario_result_from_json(nlohmann::json::parse(read_all(job.result_fd)));
          } catch (const std::exception& e) {
            r = failed_result(item, std::string("worker result unreadable: ") + e.what());
          }
        } else if (WIFSIGNALED(status)) {
          r = failed_result(item, std::string("worker crashed: ") + ::strsignal(WTERMSIG(status)));
        } else {
          r = failed_result(item, "worker failed with exit code " + std::to_string(WEXITSTATUS(status)));
        }
        ::close(job.result_fd);
        ++done;
        if (options.on_result) options.on_result(job.index, r);
        if (options.progress) print_progress(done, items.size(), r, wall);
        continue;
      }
      // Time out workers that hang.
      const auto now = std::chrono::steady_clock::now();
      for (auto it = running.begin(); it != running.end();) {
        const double age = std::chrono::duration<double>(now - it->second.started).count();
        if (options.timeout_s > 0.0 && age > options.timeout_s) {
          ::kill(it->first, SIGKILL);
          ::waitpid(it->first, &status, 0);
          ::close(it->second.result_fd);
          const std::size_t index = it->second.index;
          char why[96];
          std::snprintf(why, sizeof why, "timeout: no result after %.0f s; the worker was killed", options.timeout_s);
          results[index] = failed_result(items[index], why);
          ++done;
          it = running.erase(it);
          if (options.on_result) options.on_result(index, results[index]);
          if (options.progress) print_progress(done, items.size(), results[index], age);
        } else {
          ++it;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  } catch (...) {
    stop_all(running);  // no worker outlives a failed run_items
    throw;
  }
  return results;
}

std::vector<SuiteItem> shard_items(const std::vector<SuiteItem>& items, const std::string& spec) {
  const auto slash = spec.find('/');
  int index = 0, count = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    index = std::stoi(spec.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    count = std::stoi(spec.substr(slash + 1), &used);
    if (used != spec.size() - slash - 1) throw std::invalid_argument("count");
  } catch (const std::out_of_range&) {
    throw Error("--shard: `" + spec + "`: i and n must be at most 2147483647");
  } catch (const std::exception&) {
    throw Error("--shard: expected i/n with integers, e.g. 2/4, not `" + spec + "`");
  }
  if (count < 1 || index < 1 || index > count)
    throw Error("--shard: need 1 <= i <= n, got `" + spec + "`");
  std::vector<SuiteItem> out;
  for (std::size_t k = static_cast<std::size_t>(index - 1); k < items.size(); k += static_cast<std::size_t>(count))
    out.push_back(items[k]);
  return out;
}

HeldSignals::HeldSignals() {
  sigset_t held;
  sigemptyset(&held);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&held, s);
  sigprocmask(SIG_BLOCK, &held, &before_);
}

HeldSignals::~HeldSignals() { sigprocmask(SIG_SETMASK, &before_, nullptr); }

std::string part_folder(const std::string& out) { return out + ".part-" + scratch_tag(); }

int remove_stale_parts(const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path target(out);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".part-";
  std::vector<fs::path> stale;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    // Only a part folder of this version's, tagged with its owner (host and pid) whose process is
    // gone: a plain file that matches the name is the user's, whatever it holds, and stays.
    std::error_code kind;
    if (!it->is_directory(kind) || !stale_scratch(name.substr(prefix.size()))) continue;
    stale.push_back(it->path());
  }
  int removed = 0;
  for (const fs::path& p : stale) {
    std::error_code rm;
    fs::remove_all(p, rm);
    if (!rm) ++removed;
  }
  return removed;
}

PartFolder::PartFolder(const std::string& out, const std::string& what) : path_(part_folder(out)) {
  remove_stale_parts(out);
  prepare_output_dir(path_, what);
}

PartFolder::~PartFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace bevsim::tools
