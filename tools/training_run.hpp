// The end of a `train` or `finetune` run and their shared option rules. Header-only, since only
// the commands built with libtorch include it (without it there is no GptTrainer to link).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include <CLI/CLI.hpp>

#include "agent/gpt.hpp"

namespace bevsim::tools {

// The largest --steps (and --*-every) accepted: far beyond any run, far below overflow.
constexpr long long kMaxSteps = 1000000000000LL;

// --out must be NAME.pt, so that two checkpoints never share a curves file NAME<suffix> (model.pt
// and model.ckpt would both have written model.train.csv).
inline CLI::Validator checkpoint_path_validator(const std::string& curves_suffix) {
  return CLI::Validator(
      [curves_suffix](const std::string& out) {
        const bool pt = out.size() > 3 && out.compare(out.size() - 3, 3, ".pt") == 0 && out[out.size() - 4] != '/';
        return pt ? std::string() : "`" + out + "` does not end in .pt (its curves go to NAME" + curves_suffix + ")";
      },
      "NAME.pt");
}

// Saves the checkpoint and, unless a signal stopped the run, the export; prints what it did.
// `step` is the run's own step (optimizer steps for train, rollouts for finetune), `start_step`
// where this process began. A run stopped before its first step leaves --out as it was.
inline int finish_training_run(const agent::GptTrainer& trainer, const char* command, std::int64_t step,
                               std::int64_t start_step, long steps, int stopped_by, const std::string& out,
                               const std::string& csv_path, const std::string& export_path) {
  if (stopped_by && step == start_step) {
    std::printf("%s: stopped by %s before a step was trained; %s is unchanged\n", command, ::strsignal(stopped_by),
                out.c_str());
    return 0;
  }
  trainer.save(out);
  std::printf("%s: saved %s at step %lld; curves in %s\n", command, out.c_str(), static_cast<long long>(step),
              csv_path.c_str());
  if (stopped_by) {
    std::printf("%s: stopped by %s at step %lld of %ld; `--resume` continues from there%s\n", command,
                ::strsignal(stopped_by), static_cast<long long>(step), steps,
                export_path.empty() ? "" : " (no --export was written)");
    return 0;
  }
  if (!export_path.empty()) {
    trainer.save(export_path, /*with_training_state=*/false);
    std::printf("%s: exported the weights to %s\n", command, export_path.c_str());
  }
  return 0;
}

}  // namespace bevsim::tools
