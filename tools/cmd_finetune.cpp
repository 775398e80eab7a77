// bevsim finetune: online fine-tuning of the GPT agent inside the simulator (the paper's second
// stage; docs/DESIGN.md, "Online fine-tuning").
//
// Each step rolls the current weights out closed loop on one scenario of the suite, exactly as
// `bevsim run` does (reactive SUMO traffic, the planner, moveToXY), then trains on what happened:
//   prediction  the paper's loss on the rollout: the executed ego motion is the action token, the
//               next BEV is predicted and scored against the simulated one, with the experience
//               rasterizer's env (the map at the next pose);
//   decision    DAgger: the decision label of every state the policy itself reached is what the
//               idm expert decides from it (its route's lane centre at its car-following speed,
//               stopping for leaders and red lights), so that the model learns to recover from
//               its own mistakes instead of only from the logged expert's states;
//   both        the two, mixed as in pre-training (alpha_deg).
// Every batch mixes rollout samples with pre-training samples from --data (--mix, the share of
// pre-training samples), so that the model does not forget the logs.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

#include "agent/checkpoint.hpp"
#include "agent/dataset.hpp"
#include "agent/gpt.hpp"
#include "agent/gpt_policy.hpp"
#include "agent/idm_policy.hpp"
#include "agent/model_input.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/training.hpp"
#include "tools/training_run.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

struct FinetuneArgs {
  std::string model;
  std::string suite;
  std::string out = "finetuned.pt";
  std::string data;  // pre-training logs for the mix, comma-separated
  long steps = 100;
  bool resume = false;
  std::string objective = "both";
  double mix = 0.5;
  int updates = 4;
  double rollout_s = 20.0;
  int stride = 2;
  long eval_every = 25;
  long save_every = 5;
  double lr = 0.0;  // 0: a third of the model's own
  std::uint64_t seed = 0;
  int torch_threads = 1;
  std::string device = "cpu";
  std::string export_path;
};

std::string curves_path(const std::string& out) {
  return out.substr(0, out.size() - std::char_traits<char>::length(".pt")) + ".finetune.csv";
}

using Label = std::array<float, 2 * agent::kGptWaypoints>;

// The GPT decides; the idm expert labels the same state (DAgger). Labels are kept by tick, the
// ego's route from the first decision.
class RelabellingPolicy final : public Policy {
 public:
  explicit RelabellingPolicy(agent::GptModel& model) : gpt_(model) {}
  std::string name() const override { return "gpt"; }
  void begin_run(const RoadMap& map) override {
    gpt_.begin_run(map);
    idm_.begin_run(map);
    labels_.clear();
    route_.clear();
  }
  Decision decide(const PolicyInput& input) override {
    if (input.tick == 0 && input.ego_route) route_ = *input.ego_route;
    try {
      Decision expert = idm_.decide(input);
      check_decision(expert);
      if (expert.valid) {
        Label label;
        for (int i = 0; i < agent::kGptWaypoints; ++i) {
          label[2 * i] = static_cast<float>(expert.waypoints_ego[i].x());
          label[2 * i + 1] = static_cast<float>(expert.waypoints_ego[i].y());
        }
        labels_[input.tick] = label;
      }
    } catch (const std::exception&) {
      // No label for this tick: the windows that contain it are left out.
    }
    return gpt_.decide(input);
  }
  const std::map<long, Label>& labels() const { return labels_; }
  const std::vector<std::string>& route() const { return route_; }

 private:
  agent::GptPolicy gpt_;
  agent::IdmPolicy idm_;
  std::map<long, Label> labels_;
  std::vector<std::string> route_;
};

// What one rollout gave: its result, its frames (tick by tick) and the DAgger labels.
struct Rollout {
  ScenarioResult result;
  std::vector<Frame> frames;
  std::map<long, Label> labels;
  std::vector<std::string> route;
  std::optional<RoadMap> map;
  std::vector<std::size_t> sample_starts;  // first frames j of the usable windows j..j+K
};

Rollout roll_out(const SuiteItem& item, int seed, agent::GptModel& model, double rollout_s, int k, int stride) {
  Rollout r;
  RelabellingPolicy policy(model);
  RunOptions options;
  options.duration_s = std::min(rollout_s, item.scenario.duration_s);
  options.on_frame = [&](const Frame& frame, const RoadMap& map) {
    if (!r.map) r.map = map;
    r.frames.push_back(frame);
  };
  r.result = run_scenario(item.scenario, seed, policy, options);
  r.labels = policy.labels();
  r.route = policy.route();
  for (std::size_t j = 0; j + static_cast<std::size_t>(k) < r.frames.size(); j += static_cast<std::size_t>(stride)) {
    bool labelled = true;
    for (int i = 0; i < k && labelled; ++i) labelled = r.labels.count(static_cast<long>(j) + i) > 0;
    if (labelled) r.sample_starts.push_back(j);
  }
  return r;
}

double metric_or_nan(const ScenarioResult& r, const char* key) {
  const auto it = r.metrics.find(key);
  return it == r.metrics.end() ? std::nan("") : it->second;
}

// SplitMix64, as the dataset's shuffle: the rollout samples of a step are a pure function of
// (seed, step).
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void apply_objective(agent::GptConfig& config, const std::string& objective, double lr) {
  if (objective == "prediction") config.alpha_deg = 0.0;  // sin 0 = 0: no decision term
  if (objective == "decision") config.alpha_deg = 90.0;   // cos 90 = 0: no prediction term
  config.lr = lr;
  config.warmup_steps = 0;
}

int finetune_command(const FinetuneArgs& args) {
  const StopSignals stop;
  Suite suite = load_suite(args.suite);
  if (suite.items.empty()) throw Error(args.suite + ": the suite has no scenario");
  const std::vector<std::string> logs = split_commas(args.data);
  if (args.mix > 0.0 && logs.empty()) {
    char mix[32];
    std::snprintf(mix, sizeof mix, "%g", args.mix);
    throw Error(std::string("--mix ") + mix + " takes pre-training samples from --data; give the logs, or --mix 0");
  }
  std::vector<NamedPath> files = suite_inputs(suite);
  files.push_back({"--out", args.out, true});
  files.push_back({"--export", args.export_path, true});
  files.push_back({"the curves file", curves_path(args.out), true});
  files.push_back({"--model", args.model});
  for (const std::string& log : logs) files.push_back({"--data", log});
  check_distinct_files(files);
  check_sumo_args_spare(suite, files);
  prepare_output_file(args.out, "--out");
  if (!args.export_path.empty()) prepare_output_file(args.export_path, "--export");
  const std::string csv_path = curves_path(args.out);
  for (const std::string& path : {args.out, csv_path, args.export_path})
    if (!path.empty()) remove_stale_temporaries(path, "finetune");

  agent::GptConfig config = agent::read_checkpoint_file(args.model).config;
  const double lr = args.lr > 0.0 ? args.lr : config.lr / 3.0;
  apply_objective(config, args.objective, lr);
  const int batch = config.batch_size;
  const int pre_per_batch = static_cast<int>(std::lround(args.mix * batch));
  const int roll_per_batch = batch - pre_per_batch;
  agent::GptRuntime runtime;
  runtime.device = args.device;
  runtime.threads = args.torch_threads;

  // The pre-training data, opened before any SUMO run (load_road_map needs libsumo to itself).
  std::optional<agent::Dataset> dataset;
  std::vector<agent::SampleRef> pretrain;
  if (pre_per_batch > 0) {
    agent::DatasetConfig data_config = agent::dataset_config_for(config);
    data_config.val_fraction = 0.0;
    dataset.emplace(agent::Dataset::open(logs, data_config));
    pretrain = dataset->samples(agent::Split::train);
    if (pretrain.size() < static_cast<std::size_t>(pre_per_batch))
      throw Error("--data: " + std::to_string(pretrain.size()) + " samples, fewer than the " +
                  std::to_string(pre_per_batch) + " a batch mixes in");
  }

  const bool resuming = args.resume && std::filesystem::exists(args.out);
  agent::GptTrainer trainer = resuming ? agent::GptTrainer::resume(args.out, config, runtime)
                                       : agent::GptTrainer::from_weights(args.model, config, runtime);
  if (args.resume && !resuming) std::printf("finetune: %s does not exist yet; starting from %s\n", args.out.c_str(), args.model.c_str());
  if (trainer.step() % args.updates != 0)
    throw Error(args.out + ": checkpoint at optimizer step " + std::to_string(trainer.step()) +
                ", not a whole number of steps of --updates " + std::to_string(args.updates) +
                " (resume with the --updates it was made with)");
  std::int64_t step = trainer.step() / args.updates;
  if (resuming) std::printf("finetune: resuming %s at step %lld\n", args.out.c_str(), static_cast<long long>(step));

  const bool csv_exists = resuming && std::filesystem::exists(csv_path);
  if (csv_exists) truncate_curves(csv_path, kFinetuneCurvesHeader, step);
  std::ofstream csv(csv_path, resuming ? std::ios::app : std::ios::trunc);
  if (!csv) throw Error(csv_path + ": cannot write the fine-tuning curves");
  if (!csv_exists) csv << kFinetuneCurvesHeader << "\n";
  auto row = [&](std::int64_t at, const char* kind, const ScenarioResult& r, const agent::GptLosses* l, std::size_t samples) {
    auto num = [](double v) { return std::isfinite(v) ? std::to_string(v) : std::string(); };
    csv << at << "," << kind << "," << r.name << "," << r.seed << "," << r.status << "," << r.ticks << ","
        << num(metric_or_nan(r, "CR@full")) << "," << num(metric_or_nan(r, "ORda@full")) << ","
        << num(metric_or_nan(r, "progress@full")) << "," << (l ? num(l->total) : "") << ","
        << (l ? num(l->decision_mse) : "") << "," << (l ? num(l->prediction_mse) : "") << "," << samples << ","
        << trainer.learning_rate() << "\n";
    csv.flush();
  };

  const int k = config.context_steps;
  const std::size_t n_items = suite.items.size();
  // The closed-loop score of the current weights on every scenario of the suite.
  auto evaluate = [&] {
    double cr = 0.0, orda = 0.0, progress = 0.0;
    int scored = 0;
    for (const SuiteItem& item : suite.items) {
      agent::GptPolicy policy(trainer.model());
      RunOptions options;
      options.duration_s = std::min(args.rollout_s, item.scenario.duration_s);
      const ScenarioResult r = run_scenario(item.scenario, item.seed, policy, options);
      row(step, "eval", r, nullptr, 0);
      if (r.status != "ok") continue;
      cr += metric_or_nan(r, "CR@full");
      orda += metric_or_nan(r, "ORda@full");
      progress += metric_or_nan(r, "progress@full");
      ++scored;
    }
    std::printf("finetune: step %lld eval on %d of %zu scenarios: CR %.3f  ORda %.3f  progress %.1f m\n",
                static_cast<long long>(step), scored, n_items, scored ? cr / scored : 0.0,
                scored ? orda / scored : 0.0, scored ? progress / scored : 0.0);
    std::fflush(stdout);
  };

  std::optional<agent::SampleBuilder> pre_builder;
  if (dataset) pre_builder.emplace(*dataset);
  // Sample i of update u's `per_update` log samples: the same as order_from(pretrain, seed, u,
  // per_update)[i] (epochs of whole batches, each a shuffle seeded by seed + epoch), with the
  // epoch's shuffle of the whole list kept instead of made again for every update.
  std::int64_t shuffled_epoch = -1;
  std::vector<agent::SampleRef> epoch_order;
  auto pretrain_sample = [&](std::int64_t update, int per_update, int i) -> const agent::SampleRef& {
    const std::int64_t per_epoch = static_cast<std::int64_t>(pretrain.size()) / per_update * per_update;
    const std::int64_t at = update * per_update + i, epoch = at / per_epoch;
    if (epoch != shuffled_epoch) {
      epoch_order = agent::shuffled(pretrain, args.seed + static_cast<std::uint64_t>(epoch));
      shuffled_epoch = epoch;
    }
    return epoch_order[static_cast<std::size_t>(at % per_epoch)];
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t start_step = step;
  int stopped_by = 0;
  if (step == 0 && args.eval_every > 0) evaluate();
  while (step < args.steps) {
    if ((stopped_by = StopSignals::received()) != 0) break;
    const SuiteItem& item = suite.items[static_cast<std::size_t>(step) % n_items];
    // Each pass over the suite runs its scenarios with other background seeds.
    const int seed = item.seed + static_cast<int>(static_cast<std::size_t>(step) / n_items);
    Rollout rollout = roll_out(item, seed, trainer.model(), args.rollout_s, k, args.stride);
    std::optional<BevRasterizer> raster;
    std::optional<agent::RouteChannel> route;
    if (!rollout.sample_starts.empty()) {
      raster.emplace(*rollout.map, agent::bev_config_for_size(config.bev_size));
      if (config.route_channel) route.emplace(*rollout.map, rollout.route);
    }
    const bool roll = !rollout.sample_starts.empty() && roll_per_batch > 0;
    if (!roll && pre_per_batch == 0)
      throw Error("finetune: the rollout of " + item.scenario.name + " seed " + std::to_string(seed) +
                  " gave no sample (" + std::to_string(rollout.frames.size()) + " frames, K + 1 = " + std::to_string(k + 1) +
                  " needed" + (rollout.result.status == "ok" ? "" : "; " + rollout.result.error) +
                  "), and --mix 0 leaves nothing else to train on");
    agent::GptLosses sum;
    std::size_t used = 0;
    for (int u = 0; u < args.updates; ++u) {
      const std::int64_t update = step * args.updates + u;
      std::vector<agent::GptSample> samples;
      const int from_rollout = roll ? roll_per_batch : 0;
      for (int i = 0; i < from_rollout; ++i) {
        const std::uint64_t pick = mix64(args.seed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(update * batch + i));
        const std::size_t j = rollout.sample_starts[pick % rollout.sample_starts.size()];
        const std::vector<Frame> window(rollout.frames.begin() + static_cast<long>(j),
                                        rollout.frames.begin() + static_cast<long>(j) + k + 1);
        std::vector<Label> labels;
        for (int t = 0; t < k; ++t) labels.push_back(rollout.labels.at(static_cast<long>(j) + t));
        samples.emplace_back();
        agent::make_relabelled_sample(window, labels, *raster, samples.back(), route ? &*route : nullptr);
        ++used;
      }
      // The rest of the batch from the logs, in an order that depends on the update alone.
      const int from_logs = batch - from_rollout;
      for (int i = 0; i < from_logs; ++i) samples.push_back(pre_builder->build(pretrain_sample(update, from_logs, i)));
      const agent::GptLosses l = trainer.train_step(samples);
      sum.total += l.total / args.updates;
      sum.decision_mse += l.decision_mse / args.updates;
      sum.prediction_mse += l.prediction_mse / args.updates;
    }
    ++step;
    row(step, "rollout", rollout.result, &sum, used);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto shown = [&](const char* key) {
      const double v = metric_or_nan(rollout.result, key);
      char text[32];
      std::snprintf(text, sizeof text, std::isfinite(v) ? "%.2f" : "-", v);
      return std::string(text);
    };
    const double per_step = elapsed / static_cast<double>(step - start_step);
    std::printf("finetune: step %lld/%ld  %s seed %d: %s, %ld ticks, CR %s ORda %s progress %.0f m; loss %.4f "
                "(decision %.4f, prediction %.5f) on %zu rollout samples  %.1f s/step, ETA %.0f s\n",
                static_cast<long long>(step), args.steps, item.scenario.name.c_str(), seed,
                rollout.result.status.c_str(), rollout.result.ticks,
                shown("CR@full").c_str(), shown("ORda@full").c_str(),
                std::isfinite(metric_or_nan(rollout.result, "progress@full")) ? metric_or_nan(rollout.result, "progress@full") : 0.0,
                sum.total, sum.decision_mse, sum.prediction_mse, used, per_step,
                per_step * static_cast<double>(args.steps - step));
    std::fflush(stdout);
    if (step % args.save_every == 0) trainer.save(args.out);
    if (args.eval_every > 0 && step % args.eval_every == 0) evaluate();
  }
  if (!stopped_by) stopped_by = StopSignals::received();
  return finish_training_run(trainer, "finetune", step, start_step, args.steps, stopped_by, args.out, csv_path,
                             args.export_path);
}

const char* const kFinetuneFooter =
    "Each step rolls the current weights out closed loop on the next scenario of the suite (round\n"
    "robin; each pass over the suite adds 1 to every scenario's seed, so the background differs),\n"
    "for --rollout-s seconds at most, exactly as `bevsim run` drives: reactive SUMO traffic, the\n"
    "planner and moveToXY. Then --updates optimizer steps train on it. A batch of the model's\n"
    "batch_size holds round(--mix * batch_size) samples of the --data logs and the rest from the\n"
    "rollout (windows of K + 1 frames, every --stride ticks):\n"
    "  --objective prediction  the paper's loss: the executed motion is the action token and the\n"
    "                          next BEV, with the map at the next pose, is the target;\n"
    "  --objective decision    DAgger: the decision label of each state the policy reached is\n"
    "                          what the idm expert decides from it (the route's lane centre at its\n"
    "                          car-following speed);\n"
    "  --objective both        both terms, weighted by the model's alpha_deg.\n"
    "Curves go to NAME.finetune.csv: one `rollout` row per step (its closed-loop CR, ORda, progress\n"
    "and the mean losses) and `eval` rows, one per scenario, every --eval-every steps (the suite at\n"
    "its own seeds). SIGINT or SIGTERM stops after the step in progress with a checkpoint and exit\n"
    "0; `--resume` continues from --out bit-exactly. The same model, suite, data and --seed give\n"
    "the same weights.";

const CommandRegistration registration(
    "finetune", "Fine-tune the GPT agent online: closed-loop rollouts in SUMO, prediction loss and DAgger labels",
    [](CLI::App& app) {
      auto args = std::make_shared<FinetuneArgs>();
      app.footer(kFinetuneFooter);
      app.add_option("--model,-m", args->model, "the model to start from (a checkpoint or an --export)")->required();
      app.add_option("--suite,-s", args->suite, "scenario suite (or one scenario) to roll out on")->required();
      app.add_option("--out,-o", args->out, "checkpoint NAME.pt (written atomically; curves go to NAME.finetune.csv)")
          ->check(checkpoint_path_validator(".finetune.csv"))
          ->capture_default_str();
      app.add_option("--data,-d", args->data, "pre-training logs (bevsim record) to mix in, comma-separated");
      app.add_option("--steps", args->steps, "fine-tune until this step (one rollout each)")
          ->check(int_range(1, kMaxSteps))->capture_default_str();
      app.add_flag("--resume", args->resume, "continue from --out exactly where it stopped");
      app.add_option("--objective", args->objective, "prediction, decision or both")
          ->check(CLI::IsMember({"prediction", "decision", "both"}))->capture_default_str();
      app.add_option("--mix", args->mix, "share of each batch taken from the --data logs")
          ->check(number_range(0.0, 1.0))->capture_default_str();
      app.add_option("--updates", args->updates, "optimizer steps per rollout")
          ->check(int_range(1, 10000))->capture_default_str();
      app.add_option("--rollout-s", args->rollout_s, "longest rollout, s (a scenario's own duration if shorter)")
          ->check(number_range(1.0, 3600.0, "s"))->capture_default_str();
      app.add_option("--stride", args->stride, "ticks between the rollout windows that may be sampled")
          ->check(int_range(1, 100000))->capture_default_str();
      app.add_option("--eval-every", args->eval_every, "steps between closed-loop evaluations of the suite (0 = none)")
          ->check(int_range(0, kMaxSteps))->capture_default_str();
      app.add_option("--save-every", args->save_every, "steps between checkpoints")
          ->check(int_range(1, kMaxSteps))->capture_default_str();
      app.add_option("--lr", args->lr, "learning rate (0: a third of the model's own)")
          ->check(number_range(0.0, 1.0))->capture_default_str();
      app.add_option("--export", args->export_path, "also write a weights-only copy here (for shipping)");
      app.add_option("--threads", args->torch_threads, "torch threads")->check(int_range(1, 1024))->capture_default_str();
      app.add_option("--seed", args->seed, "seed of the sample choice, in [0, 2^53]")
          ->check(int_range(0, 9007199254740992LL))->capture_default_str();
      app.add_option("--device", args->device, "cpu or cuda (with a CUDA build of libtorch)")->capture_default_str();
      return [args] { return finetune_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
