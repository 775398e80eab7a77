// Runs suite items in worker processes: libsumo holds one simulation per process, so
// parallel runs are processes, never threads. Each item runs in a fresh forked child (which
// also isolates crashes); a child that crashes or outlives its timeout is killed and the item
// is reported as failed, and the suite carries on. Results come back in item order, so the
// output does not depend on the worker count.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/world/results.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim::tools {

struct WorkerOptions {
  int jobs = 1;              // worker processes at a time
  double timeout_s = 600.0;  // per item, wall clock; <= 0 = none
  bool progress = true;      // one line per finished item on stdout
  bool in_process = false;   // run in this process, one after another (for --gui)
};

// The work of one item, run inside the worker process.
using ItemRunner = std::function<ScenarioResult(const SuiteItem& item)>;

std::vector<ScenarioResult> run_items(const std::vector<SuiteItem>& items, const ItemRunner& runner,
                                      const WorkerOptions& options);

// The deterministic slice `index` of `count` (1-based index, as in `--shard 2/4`): every count-th
// item starting at index-1, in suite order. Throws bevsim::Error for a bad spec.
std::vector<SuiteItem> shard_items(const std::vector<SuiteItem>& items, const std::string& spec);

}  // namespace bevsim::tools
