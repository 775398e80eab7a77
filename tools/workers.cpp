#include "tools/workers.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"

namespace bevsim::tools {
namespace {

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
  std::fflush(stdout);
}

struct Running {
  std::size_t index;
  std::chrono::steady_clock::time_point started;
};

}  // namespace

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
      if (options.progress)
        print_progress(i + 1, items.size(), results[i],
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return results;
  }

  char dir_template[] = "/tmp/bevsim-work-XXXXXX";
  if (!::mkdtemp(dir_template)) throw Error("cannot create a temporary folder for worker results");
  const std::string work_dir = dir_template;
  auto result_file = [&](std::size_t i) { return work_dir + "/item-" + std::to_string(i) + ".json"; };

  std::fflush(stdout);
  std::fflush(stderr);
  std::map<pid_t, Running> running;
  std::size_t next = 0, done = 0;
  const int jobs = std::max(1, options.jobs);
  while (next < items.size() || !running.empty()) {
    while (next < items.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = ::fork();
      if (pid < 0) throw Error("cannot start a worker process (fork failed)");
      if (pid == 0) {
        // The worker: run one item, write its result, and leave without running the parent's
        // destructors or atexit handlers.
        int code = 0;
        try {
          const ScenarioResult r = runner(items[next]);
          write_file_atomic(result_file(next), dump_json(to_json(r, /*with_paths=*/true)));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "bevsim worker: %s\n", e.what());
          code = 3;
        }
        std::fflush(stdout);
        std::fflush(stderr);
        ::_exit(code);
      }
      running[pid] = {next, std::chrono::steady_clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const Running job = running.at(pid);
      running.erase(pid);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.started).count();
      const SuiteItem& item = items[job.index];
      ScenarioResult& r = results[job.index];
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        try {
          r = scenario_result_from_json(nlohmann::json::parse(read_file(result_file(job.index))));
        } catch (const std::exception& e) {
          r = failed_result(item, std::string("worker result unreadable: ") + e.what());
        }
      } else if (WIFSIGNALED(status)) {
        r = failed_result(item, std::string("worker crashed: ") + ::strsignal(WTERMSIG(status)));
      } else {
        r = failed_result(item, "worker failed with exit code " + std::to_string(WEXITSTATUS(status)));
      }
      ++done;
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
        const std::size_t index = it->second.index;
        char why[96];
        std::snprintf(why, sizeof why, "timeout: no result after %.0f s; the worker was killed", options.timeout_s);
        results[index] = failed_result(items[index], why);
        ++done;
        if (options.progress) print_progress(done, items.size(), results[index], age);
        it = running.erase(it);
      } else {
        ++it;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::error_code ec;
  std::filesystem::remove_all(work_dir, ec);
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

}  // namespace bevsim::tools
