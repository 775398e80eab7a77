// What `train` and `finetune` share: the order of pre-training samples as a function of the step
// (so that a resumed run sees what an uninterrupted one would), the clean-up of temporaries a
// killed run left, and curves files trimmed to a checkpoint's step on --resume.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agent/dataset.hpp"

namespace bevsim::tools {

// The first lines of the curves files, which `bevsim report` also reads (tools/report/).
inline constexpr const char* kTrainCurvesHeader = "step,split,total,decision_mse,prediction_mse,lr,samples_per_s";
inline constexpr const char* kFinetuneCurvesHeader =
    "step,kind,scenario,seed,status,ticks,cr,orda,progress_m,total,decision_mse,prediction_mse,rollout_samples,lr";

// The rest of step `step`'s epoch: an epoch is floor(n / batch) whole batches of a shuffle seeded
// by (seed + epoch). The order is a pure function of the seed and the step.
std::vector<agent::SampleRef> order_from(const std::vector<agent::SampleRef>& samples, std::uint64_t seed,
                                         std::int64_t step, int batch);

// Temporary files `<path>.tmp.<pid>` that write_file_atomic leaves when its process is killed
// mid-write (a checkpoint takes a while to write): removed when that process is dead, each with
// a line "<command>: removed ...".
void remove_stale_temporaries(const std::string& path, const std::string& command);

// The curves of a resumed run: `header`, then the rows whose first field (the step) is at most
// `step`, as an uninterrupted run would have them (a killed run may have logged steps after its
// last checkpoint). Rewritten atomically.
void truncate_curves(const std::string& csv_path, const std::string& header, std::int64_t step);

}  // namespace bevsim::tools
