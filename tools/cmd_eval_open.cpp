// bevsim eval-open: open-loop decision metrics (ADE/FDE/ADR/FDR at 0.5..4 s) of a policy on
// logged frames. Every policy is evaluated on the same frames: the end frames of the dataset's
// samples with --context frames of history (16 by default, for every policy; a GPT reads the
// last K of them) and 4 s of logged future, of the chosen split. No policy sees a frame after
// the decision. Routes are navigation, not the future: idm and a GPT with the route channel get
// the scene's route as recorded (SUMO's route of the vehicle); in a log without routes idm's
// route is the edges driven so far, extended straight on.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>

#include "agent/baselines.hpp"
#include "agent/dataset.hpp"
#include "agent/idm_policy.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/route.hpp"
#include "sim/score/metrics.hpp"
#include "sim/sumo/sumo_world.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#ifdef BEVSIM_HAVE_GPT
#include "agent/gpt.hpp"
#endif

namespace bevsim::tools {
namespace {

struct EvalArgs {
  std::string policy = "cv";
  std::string data;
  std::string split = "val";
  std::string out = "eval";
  int context = 16;
  int stride = 10;
  double val_fraction = 0.1;
  std::vector<std::string> val_families;
  long max_samples = 0;
  std::uint64_t seed = 0;
  std::string device = "cpu";
};

// Predicts the 40 waypoints at the window's decision frame (index K-1) for one policy.
class OpenLoopPredictor {
 public:
  OpenLoopPredictor(const std::string& spec, const std::string& device) : spec_(spec) {
    if (spec == "cv" || spec == "idm") return;
    if (spec.rfind("gpt:", 0) == 0) {
#ifdef BEVSIM_HAVE_GPT
      agent::GptRuntime runtime;
      runtime.device = device;
      model_ = std::make_unique<agent::GptModel>(agent::GptModel::load(spec.substr(4), runtime));
      return;
#else
      (void)device;
      throw Error("--policy: this bevsim was built without libtorch (BEVSIM_WITH_TORCH=OFF)");
#endif
    }
    throw Error("--policy: eval-open takes cv, idm or gpt:<model.pt>, not `" + spec + "`");
  }

  int bev_size(int fallback) const {
#ifdef BEVSIM_HAVE_GPT
    if (model_) return model_->config().bev_size;
#endif
    return fallback;
  }
  int context(int fallback) const {
#ifdef BEVSIM_HAVE_GPT
    if (model_) return model_->config().context_steps;
#endif
    return fallback;
  }

  bool route_channel() const {
#ifdef BEVSIM_HAVE_GPT
    if (model_) return model_->config().route_channel != 0;
#endif
    return false;
  }

  bool is_gpt() const {
#ifdef BEVSIM_HAVE_GPT
    return model_ != nullptr;
#else
    return false;
#endif
  }

  // `window` holds k frames of history then the logged future; `sample` is the GPT's input at
  // the same decision (its own K frames), unused by the other policies.
  std::vector<Vec2> predict(const std::vector<Frame>& window, int k, const agent::GptSample& sample,
                            const RoadMap& map, const std::vector<std::string>& scene_route) {
    const std::size_t now = static_cast<std::size_t>(k - 1);
    if (spec_ == "cv") {
      agent::ConstantVelocityPolicy cv;
      return decide(cv, window, now, map, {});
    }
    if (spec_ == "idm") {
      // The navigation route: the scene's own (SUMO's route of the vehicle, as the closed loop
      // gives it, and as the GPT's route channel reads it). A log recorded before routes were
      // stored has none: then the edges the logged ego has driven along up to the decision,
      // straight on from there (the logged future would tell it which way the ego turns).
      constexpr double kRouteAheadM = 300.0;
      std::vector<Vec2> driven;
      for (std::size_t i = 0; i <= now && scene_route.empty(); ++i) driven.push_back(window[i].ego.pose.position());
      const std::vector<std::string> route =
          !scene_route.empty() ? scene_route : extend_route_straight(map, route_from_positions(map, driven), kRouteAheadM);
      agent::IdmPolicy idm;
      idm.begin_run(map);
      return decide(idm, window, now, map, route);
    }
#ifdef BEVSIM_HAVE_GPT
    // The decision at s_K sees BEV_1..K and motions a_1..a_{K-1}; the causal mask keeps a_K out.
    const int model_k = model_->config().context_steps;
    const agent::GptOutputs out = model_->forward(sample.bev.data(), sample.motion.data(), model_k);
    std::vector<Vec2> w;
    const float* last = out.waypoints.data() + static_cast<std::size_t>(model_k - 1) * 2 * agent::kGptWaypoints;
    for (int i = 0; i < agent::kGptWaypoints; ++i) {
      w.emplace_back(last[2 * i], last[2 * i + 1]);
      if (!w.back().allFinite())
        throw Error("--policy " + spec_ + ": the model's waypoint " + std::to_string(i) +
                    " is not finite (NaN or inf); its weights or inputs are broken");
    }
    return w;
#else
    (void)sample;
    return {};
#endif
  }

 private:
  std::vector<Vec2> decide(Policy& policy, const std::vector<Frame>& window, std::size_t now,
                                  const RoadMap& map, const std::vector<std::string>& route) {
    std::deque<Frame> history(window.begin(), window.begin() + static_cast<long>(now) + 1);
    PolicyInput input;
    input.history = &history;
    input.map = &map;
    input.ego_route = &route;
    Decision d;
    try {
      d = policy.decide(input);
      check_decision(d);
    } catch (const std::exception& e) {
      d.valid = false;
    }
    if (d.valid) return d.waypoints_ego;
    // As in the closed loop, a failed decision becomes braking along the current heading.
    ++failures_;
    std::vector<Vec2> braking;
    double v = window[now].ego.speed, s = 0.0;
    for (int i = 0; i < kDecisionSteps; ++i) {
      const double v_next = std::max(0.0, v - kBrakingDecel * kDecisionDt);
      s += 0.5 * (v + v_next) * kDecisionDt;
      v = v_next;
      braking.emplace_back(s, 0.0);
    }
    return braking;
  }

 public:
  long failures() const { return failures_; }

 private:
  static constexpr double kBrakingDecel = 4.0;  // m/s^2
  long failures_ = 0;

  std::string spec_;
#ifdef BEVSIM_HAVE_GPT
  std::unique_ptr<agent::GptModel> model_;
#endif
};

int eval_command(const EvalArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  if (args.split != "val" && args.split != "all" && args.split != "train")
    throw Error("--split: must be val, train or all, not `" + args.split + "`");
  check_policy_options(args.policy, 1);
  OpenLoopPredictor predictor(args.policy, args.device);
  const int model_k = predictor.context(0);  // 0: not a GPT
  if (model_k > args.context)
    throw Error("--context: " + std::to_string(args.context) + " is shorter than the model's K = " +
                std::to_string(model_k) + "; every policy is scored on the decisions that --context allows, so give "
                "--context " + std::to_string(model_k) + " or more");
  {
    std::vector<NamedPath> files = run_output_files(args.out);
    if (args.policy.rfind("gpt:", 0) == 0) files.push_back({"the model", args.policy.substr(4)});
    for (const std::string& log : split_commas(args.data)) files.push_back({"--data", log});
    check_distinct_files(files);
  }
  prepare_output_dir(args.out, "--out");
  agent::DatasetConfig config;
  config.context_steps = args.context;
  config.bev_size = predictor.bev_size(224);
  config.stride = args.stride;
  config.val_fraction = args.val_fraction;
  config.val_families = args.val_families;
  const std::vector<std::string> logs = split_commas(args.data);
  if (logs.empty()) throw Error("--data: give one or more log databases, separated by commas");
  const agent::Dataset dataset = agent::Dataset::open(logs, config);
  // The GPT's inputs come from the same logs with its own K: the same scenes, and every end frame
  // of `dataset` is one of its end frames too (K <= --context).
  std::optional<agent::Dataset> model_dataset;
  if (model_k > 0 && (model_k != args.context || predictor.route_channel())) {
    agent::DatasetConfig model_config = config;
    model_config.context_steps = model_k;
    model_config.route_channel = predictor.route_channel();
    model_dataset.emplace(agent::Dataset::open(logs, model_config));
  }
  std::vector<agent::SampleRef> refs;
  for (agent::Split split : {agent::Split::train, agent::Split::val})
    if (args.split == "all" || args.split == to_string(split))
      refs.insert(refs.end(), dataset.samples(split).begin(), dataset.samples(split).end());
  std::sort(refs.begin(), refs.end(), [](const agent::SampleRef& a, const agent::SampleRef& b) {
    return a.scene != b.scene ? a.scene < b.scene : a.end < b.end;
  });
  if (args.max_samples > 0 && refs.size() > static_cast<std::size_t>(args.max_samples)) {
    // A seeded sample across all scenes (the first N in scene order would be a few scenes of one
    // network), evaluated in scene order.
    refs = agent::shuffled(std::move(refs), args.seed);
    refs.resize(static_cast<std::size_t>(args.max_samples));
    std::sort(refs.begin(), refs.end(), [](const agent::SampleRef& a, const agent::SampleRef& b) {
      return a.scene != b.scene ? a.scene < b.scene : a.end < b.end;
    });
  }
  if (refs.empty())
    throw Error("--data: no samples in split `" + args.split + "` (see --split, --val-fraction and --val-family; a "
                "sample needs a scene of at least --context + 40 frames, here " + std::to_string(config.context_steps + 40) +
                ")");

  agent::SampleBuilder builder(dataset);
  agent::SampleBuilder model_builder(model_dataset ? *model_dataset : dataset);
  std::map<std::size_t, RoadMap> maps;
  std::vector<MetricMap> per_decision;
  std::map<std::size_t, std::vector<MetricMap>> per_scene;
  agent::GptSample sample;
  for (std::size_t i = 0; i < refs.size(); ++i) {
    const agent::SampleRef& ref = refs[i];
    const std::vector<Frame> window = builder.window(ref);
    if (predictor.is_gpt()) model_builder.build(ref, sample);  // rasterizing is for the GPT alone
    const agent::DatasetScene& scene = dataset.scenes()[ref.scene];
    auto it = maps.find(scene.network);
    if (it == maps.end()) it = maps.emplace(scene.network, load_road_map(dataset.network_paths()[scene.network])).first;
    OpenLoopInput in;
    in.predicted = predictor.predict(window, config.context_steps, sample, it->second, scene.meta.route);
    in.truth = agent::logged_future_ego(window, static_cast<std::size_t>(config.context_steps - 1));
    const MetricMap m = open_loop_metrics(in);
    per_decision.push_back(m);
    per_scene[ref.scene].push_back(m);
    if ((i + 1) % 100 == 0 || i + 1 == refs.size())
      std::fprintf(stderr, "\reval-open: %zu/%zu decisions", i + 1, refs.size());
  }
  std::fprintf(stderr, "\n");

  nlohmann::json doc;
  doc["format"] = "bevsim-results-1";
  doc["suite"] = "eval-open:" + args.split;
  doc["policy"] = args.policy.rfind("gpt:", 0) == 0 ? "gpt" : args.policy;
  nlohmann::json scenarios = nlohmann::json::array();
  for (const auto& [scene_index, maps_of_scene] : per_scene) {
    const agent::DatasetScene& scene = dataset.scenes()[scene_index];
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [k, s] : summarize(maps_of_scene))
      if (s.valid) metrics[k] = round_metric(s.value);
    scenarios.push_back({{"name", scene.meta.scenario + ":" + scene.meta.ego_id}, {"seed", scene.meta.seed},
                         {"policy", doc["policy"]}, {"status", "ok"}, {"error", ""},
                         {"ticks", maps_of_scene.size()}, {"metrics", metrics}});
  }
  doc["scenarios"] = scenarios;
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& [k, s] : summarize(per_decision))
    if (s.valid) summary[k] = round_metric(s.value);
  doc["summary"] = {{"scenarios", per_scene.size()},
                    {"decisions", per_decision.size()},
                    {"context", args.context},
                    {"failed_decisions", predictor.failures()},  // scored as braking
                    {"metrics", summary}};
  AtomicFileSet files;  // both files replace an earlier evaluation's, or neither does
  files.add(args.out + "/results.json", dump_json(doc));
  nlohmann::json run = provenance();
  run["command"] = "eval-open";
  run["input"] = args.data;
  run["policy"] = args.policy;
  if (args.policy.rfind("gpt:", 0) == 0) run["model_hash"] = file_hash(args.policy.substr(4));
  run["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  files.add(args.out + "/run.json", dump_json(run));
  files.commit();
  if (predictor.failures() > 0)
    std::printf("eval-open: %ld decisions failed and were scored as braking\n", predictor.failures());
  std::printf("eval-open %s: %zu decisions in %zu scenes; ADE@2s %.3f FDE@2s %.3f ADE@4s %.3f FDE@4s %.3f\n",
              args.policy.c_str(), per_decision.size(), per_scene.size(), summary.value("ADE@2s", -1.0),
              summary.value("FDE@2s", -1.0), summary.value("ADE@4s", -1.0), summary.value("FDE@4s", -1.0));
  std::printf("wrote %s/results.json\n", args.out.c_str());
  return 0;
}

const CommandRegistration registration(
    "eval-open", "Open-loop decision metrics (ADE/FDE/ADR/FDR per horizon) of a policy on logged frames",
    [](CLI::App& app) {
      auto args = std::make_shared<EvalArgs>();
      app.add_option("--policy,-p", args->policy, "cv, idm or gpt:<model.pt>")->capture_default_str();
      app.add_option("--data,-d", args->data, "log databases, comma-separated")->required();
      app.add_option("--split", args->split, "val, train or all")->capture_default_str();
      app.add_option("--out,-o", args->out, "output folder")->capture_default_str();
      app.add_option("--context", args->context,
                     "frames of history before each decision, the same for every policy, so that all are "
                     "scored on the same decisions (a GPT reads the last K; must be >= its K)")
          ->check(int_range(1, 1000))
          ->capture_default_str();
      app.add_option("--stride", args->stride, "evaluate every n-th frame of a scene")
          ->check(int_range(1, 1000000))
          ->capture_default_str();
      app.add_option("--val-fraction", args->val_fraction, "as in `bevsim train`")
          ->check(number_range(0.0, 1.0))
          ->capture_default_str();
      app.add_option("--val-family", args->val_families, "as in `bevsim train`");
      app.add_option("--max-samples", args->max_samples,
                     "evaluate at most this many decisions, a seeded sample across scenes (0 = all)")
          ->check(int_range(0, 1000000000));
      app.add_option("--seed", args->seed, "seed of the --max-samples sample, in [0, 2^53]")
          ->check(int_range(0, 9007199254740992LL))
          ->capture_default_str();
      add_device_option(app, args->device, "torch device for gpt policies");
      return [args] { return eval_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
