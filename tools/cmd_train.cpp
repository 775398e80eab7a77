// bevsim train: pre-train the GPT agent on driving logs with the paper's loss.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "agent/dataset.hpp"
#include "agent/gpt.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/training.hpp"
#include "tools/training_run.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

struct TrainArgs {
  std::string data;         // comma-separated log databases
  std::string preset = "small";
  std::string config;       // optional model YAML (overrides the preset)
  std::string out = "model.pt";
  long steps = 1000;
  long val_every = 100;
  long save_every = 100;
  long log_every = 10;
  int val_samples = 32;
  int stride = 4;
  double val_fraction = 0.1;
  std::vector<std::string> val_families;
  int loader_threads = 1;
  int torch_threads = 1;
  std::uint64_t seed = 0;
  std::string device = "cpu";
  bool resume = false;
  std::string export_path;
};

// The curves of model.pt are model.train.csv. --out must end in .pt so that two checkpoints never
// share a curves file (model.pt and model.ckpt would both have written model.train.csv).
std::string curves_path(const std::string& out) {
  return out.substr(0, out.size() - std::char_traits<char>::length(".pt")) + ".train.csv";
}

int train_command(const TrainArgs& args) {
  // SIGINT/SIGTERM from here on stop at the next step boundary, with a checkpoint.
  const StopSignals stop;
  // The outputs are checked before any work: a read-only folder fails now, not at the first save,
  // and no output may be an input or another output.
  std::vector<NamedPath> files = {
      {"--out", args.out, true},
      {"--export", args.export_path, true},
      {"the curves file", curves_path(args.out), true},
      {"--config", args.config}};
  for (const std::string& log : split_commas(args.data)) files.push_back({"--data", log});
  check_distinct_files(files);
  prepare_output_file(args.out, "--out");
  if (!args.export_path.empty()) prepare_output_file(args.export_path, "--export");
  const std::string csv_path = curves_path(args.out);
  for (const std::string& path : {args.out, csv_path, args.export_path})
    if (!path.empty()) remove_stale_temporaries(path, "train");

  agent::GptConfig config = args.config.empty() ? agent::GptConfig::preset(args.preset)
                                                : agent::load_gpt_config(args.config);
  config.validate();
  agent::GptRuntime runtime;
  runtime.device = args.device;
  runtime.threads = args.torch_threads;

  agent::DatasetConfig data_config = agent::dataset_config_for(config);
  data_config.stride = args.stride;
  data_config.val_fraction = args.val_fraction;
  data_config.val_families = args.val_families;
  const std::vector<std::string> logs = split_commas(args.data);
  if (logs.empty()) throw Error("--data: give one or more log databases, separated by commas");
  const agent::Dataset dataset = agent::Dataset::open(logs, data_config);
  const auto& train = dataset.samples(agent::Split::train);
  const auto& val = dataset.samples(agent::Split::val);
  if (train.size() < static_cast<std::size_t>(config.batch_size))
    throw Error("--data: " + std::to_string(train.size()) + " training samples, fewer than one batch (scenes shorter "
                "than K + 4 s, or all held out)");
  std::printf("train: %zu scenes, %zu train samples, %zu val samples; preset %s, K=%d, %dx%d BEV, batch %d\n",
              dataset.scenes().size(), train.size(), val.size(), config.preset_name.c_str(), config.context_steps,
              config.bev_size, config.bev_size, config.batch_size);

  const bool resuming = args.resume && std::filesystem::exists(args.out);
  agent::GptTrainer trainer =
      resuming ? agent::GptTrainer::resume(args.out, config, runtime) : agent::GptTrainer(config, runtime);
  if (args.resume && !resuming) std::printf("train: %s does not exist yet; starting fresh\n", args.out.c_str());
  if (resuming) std::printf("train: resuming %s at step %lld\n", args.out.c_str(), static_cast<long long>(trainer.step()));

  const bool csv_exists = resuming && std::filesystem::exists(csv_path);
  if (csv_exists) truncate_curves(csv_path, kTrainCurvesHeader, trainer.step());
  std::ofstream csv(csv_path, resuming ? std::ios::app : std::ios::trunc);
  if (!csv) throw Error(csv_path + ": cannot write the training log");
  if (!csv_exists) csv << kTrainCurvesHeader << "\n";

  // A fixed validation subset, the same at every evaluation.
  std::vector<agent::GptSample> val_batch;
  if (!val.empty()) {
    agent::SampleBuilder builder(dataset);
    const std::vector<agent::SampleRef> val_order = agent::shuffled(val, args.seed ^ 0x5eedull);
    for (std::size_t i = 0; i < val_order.size() && static_cast<int>(i) < args.val_samples; ++i)
      val_batch.push_back(builder.build(val_order[i]));
  }
  auto evaluate = [&] {
    if (val_batch.empty()) return;
    agent::GptLosses sum;
    const std::size_t b = static_cast<std::size_t>(config.batch_size);
    int batches = 0;
    for (std::size_t i = 0; i < val_batch.size(); i += b) {
      const std::vector<agent::GptSample> chunk(val_batch.begin() + static_cast<long>(i),
                                                val_batch.begin() + static_cast<long>(std::min(i + b, val_batch.size())));
      const agent::GptLosses l = trainer.evaluate(chunk);
      sum.total += l.total;
      sum.decision_mse += l.decision_mse;
      sum.prediction_mse += l.prediction_mse;
      ++batches;
    }
    std::printf("step %6lld  val    total %.5f  decision %.5f  prediction %.6f\n",
                static_cast<long long>(trainer.step()), sum.total / batches, sum.decision_mse / batches,
                sum.prediction_mse / batches);
    csv << trainer.step() << ",val," << sum.total / batches << "," << sum.decision_mse / batches << ","
        << sum.prediction_mse / batches << "," << trainer.learning_rate() << ",\n";
    csv.flush();
  };

  agent::LoaderOptions loader_options;
  loader_options.threads = args.loader_threads;
  auto loader = std::make_unique<agent::DatasetLoader>(dataset, order_from(train, args.seed, trainer.step(), config.batch_size),
                                                       loader_options);
  const auto t0 = std::chrono::steady_clock::now();
  auto window_start = t0;
  long window_samples = 0;
  agent::GptLosses window;
  int window_steps = 0;
  if (trainer.step() == 0) evaluate();
  const std::int64_t start_step = trainer.step();
  int stopped_by = 0;
  while (trainer.step() < args.steps) {
    if ((stopped_by = StopSignals::received()) != 0) break;
    std::vector<agent::GptSample> batch = loader->next_batch(static_cast<std::size_t>(config.batch_size));
    if (batch.empty()) {  // the epoch is done: the next one, reshuffled
      loader = std::make_unique<agent::DatasetLoader>(
          dataset, order_from(train, args.seed, trainer.step(), config.batch_size), loader_options);
      batch = loader->next_batch(static_cast<std::size_t>(config.batch_size));
    }
    const agent::GptLosses l = trainer.train_step(batch);
    if (!std::isfinite(l.total)) throw Error("train: the loss became " + std::to_string(l.total) + " at step " +
                                             std::to_string(trainer.step()) + "; lower the learning rate");
    window.total += l.total;
    window.decision_mse += l.decision_mse;
    window.prediction_mse += l.prediction_mse;
    ++window_steps;
    window_samples += static_cast<long>(batch.size());
    const std::int64_t step = trainer.step();
    if (step % args.log_every == 0 || step == args.steps) {
      const auto now = std::chrono::steady_clock::now();
      const double secs = std::chrono::duration<double>(now - window_start).count();
      const double rate = window_samples / std::max(secs, 1e-9);
      const double elapsed = std::chrono::duration<double>(now - t0).count();
      std::printf("step %6lld  train  total %.5f  decision %.5f  prediction %.6f  lr %.2e  %.2f samples/s  %.0f s\n",
                  static_cast<long long>(step), window.total / window_steps, window.decision_mse / window_steps,
                  window.prediction_mse / window_steps, trainer.learning_rate(), rate, elapsed);
      std::fflush(stdout);
      csv << step << ",train," << window.total / window_steps << "," << window.decision_mse / window_steps << ","
          << window.prediction_mse / window_steps << "," << trainer.learning_rate() << "," << rate << "\n";
      csv.flush();
      window = {};
      window_steps = 0;
      window_samples = 0;
      window_start = now;
    }
    if (step % args.val_every == 0) evaluate();
    if (step % args.save_every == 0) trainer.save(args.out);
  }
  if (!stopped_by) stopped_by = StopSignals::received();
  return finish_training_run(trainer, "train", trainer.step(), start_step, args.steps, stopped_by, args.out, csv_path,
                             args.export_path);
}

const char* const kTrainFooter =
    "SIGINT or SIGTERM stops at the next step: train saves a checkpoint, prints the step and exits 0\n"
    "(a second signal stops at once; the last checkpoint stays valid, as each is written\n"
    "atomically). `--resume` continues from --out and trims NAME.train.csv to the checkpoint's\n"
    "step, so the curves have one row per step.";

const CommandRegistration registration(
    "train", "Pre-train the GPT agent on driving logs (paper loss, AdamW, linear warm-up)", [](CLI::App& app) {
      auto args = std::make_shared<TrainArgs>();
      app.footer(kTrainFooter);
      app.add_option("--data,-d", args->data, "log databases from `bevsim record`, comma-separated")->required();
      CLI::Option* preset =
          app.add_option("--preset", args->preset, "model preset: tiny, small or paper")->capture_default_str();
      // A config names its own preset (`preset:`, small when absent): a --preset beside it would be
      // dropped without a word.
      app.add_option("--config", args->config, "model YAML: `preset:` plus overrides of any field")
          ->excludes(preset);
      app.add_option("--out,-o", args->out, "checkpoint NAME.pt (written atomically; curves go to NAME.train.csv)")
          ->check(checkpoint_path_validator(".train.csv"))
          ->capture_default_str();
      app.add_option("--steps", args->steps, "train until this optimizer step")
          ->check(int_range(1, kMaxSteps))->capture_default_str();
      app.add_flag("--resume", args->resume, "continue from --out exactly where it stopped");
      app.add_option("--export", args->export_path, "also write a weights-only copy here (for shipping)");
      app.add_option("--val-every", args->val_every, "steps between validation passes")
          ->check(int_range(1, kMaxSteps))->capture_default_str();
      app.add_option("--save-every", args->save_every, "steps between checkpoints")
          ->check(int_range(1, kMaxSteps))->capture_default_str();
      app.add_option("--log-every", args->log_every, "steps between progress lines")
          ->check(int_range(1, kMaxSteps))->capture_default_str();
      app.add_option("--val-samples", args->val_samples, "validation sequences per pass (0 = no validation)")
          ->check(int_range(0, 1000000))->capture_default_str();
      app.add_option("--stride", args->stride, "use every n-th end frame of a scene")
          ->check(int_range(1, 1000000))->capture_default_str();
      app.add_option("--val-fraction", args->val_fraction, "share of scenes held out for validation")
          ->check(number_range(0.0, 1.0))->capture_default_str();
      app.add_option("--val-family", args->val_families, "scenario families held out entirely (repeatable)");
      app.add_option("--loader-threads", args->loader_threads, "threads that rasterize samples")
          ->check(int_range(1, 256))->capture_default_str();
      app.add_option("--threads", args->torch_threads, "torch threads")->check(int_range(1, 1024))->capture_default_str();
      app.add_option("--seed", args->seed, "shuffling seed, in [0, 2^53]")
          ->check(int_range(0, 9007199254740992LL))
          ->capture_default_str();
      app.add_option("--device", args->device, "cpu or cuda (with a CUDA build of libtorch)")->capture_default_str();
      return [args] { return train_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
