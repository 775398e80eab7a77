// bevsim predict: long-horizon driving-scenario prediction (the paper's third task). For each
// scenario and seed, SUMO drives the ego (the reference pass); from frames t0 = K-1, K-1+every, ...
// the model rolls the BEV out autoregressively for --horizon-s (agent/prediction.hpp), and each
// step is scored against the simulated BEV next to two baselines on the same frames: copy-last
// (the t0 dynamics held still) and constant velocity (the actors of t0 moved at their own
// velocity and re-rasterized). Outputs: DIR/prediction.json, a PNG strip per scene in
// DIR/strips/, and with --video an MP4 per scene in DIR/videos/. They are made in a scratch folder
// next to DIR and replace an earlier run's whole at the end (publish).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "agent/dataset.hpp"
#include "agent/gpt.hpp"
#include "agent/prediction.hpp"
#include "planner/planner.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/results.hpp"
#include "sim/world/scenario.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {
namespace fs = std::filesystem;
using agent::kPredictionHorizonsS;

struct PredictArgs {
  std::string input;
  std::string model;
  std::string out = "prediction";
  std::string actions = "logged";
  double horizon_s = 6.0;
  int every = 100;  // ticks between t0s
  bool video = false;
  int seed = -1;
  double duration_s = 0.0;
  std::string device = "cpu";
};

const char* const kMethods[] = {"model", "copy_last", "cv"};

// The ego one tick later along the planner's execution of a decision (ego frame of `now`), with
// the limits of a default passenger car: the logs do not carry the vType.
class PlannedEgoStep {
 public:
  explicit PlannedEgoStep(double dt) : dt_(dt) { limits_ = limits_for(VehicleDynamics{}); }
  Actor operator()(const Actor& now, const std::array<float, 2 * agent::kGptWaypoints>& decision) {
    planner::PlanRequest request;
    request.p0 = now.pose.position();
    request.v0 = now.speed * now.pose.heading();
    request.theta0 = now.pose.yaw;
    request.limits = limits_;
    for (int i = 0; i < agent::kGptWaypoints; ++i)
      request.waypoints.push_back(world_from_body(now.pose, Vec2(decision[2 * i], decision[2 * i + 1])));
    Actor next = now;
    const planner::PlanResult plan = planner_.plan(request);
    if (!plan.valid()) {  // the runner's fallback: brake along the heading
      next.speed = std::max(0.0, now.speed - VehicleDynamics{}.decel * dt_);
      const Vec2 step = 0.5 * (now.speed + next.speed) * dt_ * now.pose.heading();
      next.pose.x += step.x();
      next.pose.y += step.y();
      return next;
    }
    const planner::FlatState s = plan.trajectory.evaluate(dt_);
    next.pose = {s.x, s.y, s.theta};
    next.speed = s.v;
    next.accel = s.a;
    return next;
  }

 private:
  double dt_;
  planner::Limits limits_;
  planner::Planner planner_;
};

// BEV = env at the pose + the (2, H, W) dynamics, as a colour picture.
cv::Mat picture(BevRasterizer& raster, const Pose& pose, const float* dyn, int scale) {
  Bev bev = raster.env(pose);
  const std::size_t plane = static_cast<std::size_t>(bev.height) * bev.width;
  std::copy(dyn, dyn + 2 * plane, bev.data.begin() + static_cast<std::ptrdiff_t>(plane));
  return to_rgb(bev, raster.config(), scale);
}

void label(cv::Mat& image, const std::string& text) {
  cv::putText(image, text, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

// One scene: the rollout from t0, the two baselines, and their scores per horizon.
struct SceneOutcome {
  nlohmann::json metrics;  // method -> key -> value
};

class Predictor {
 public:
  // Pictures go to `scratch` (strips/, videos/), moved into --out by publish() when all is done.
  Predictor(const PredictArgs& args, agent::GptModel& model, std::string scratch)
      : args_(args), model_(model), scratch_(std::move(scratch)) {}

  SceneOutcome scene(const ReferenceRun& run, BevRasterizer& raster, std::size_t t0, double dt,
                     const std::string& stem) {
    const int K = model_.config().context_steps;
    const int steps = static_cast<int>(std::lround(args_.horizon_s / dt));
    // Logged actions read the ego of later frames, and nothing else of them.
    const agent::PredictionInputs inputs = agent::prediction_inputs(run.frames, t0, K, steps);
    PlannedEgoStep planned(dt);
    const bool model_actions = args_.actions == "model";
    agent::EgoStep ego_step = [&](int h, const Actor& now, const std::array<float, 2 * agent::kGptWaypoints>& d) {
      return model_actions ? planned(now, d) : inputs.logged_ego[static_cast<std::size_t>(h - 1)];
    };
    agent::StepModel step_model = [&](const float* bev, const float* motion, int n) {
      const agent::GptOutputs o = model_.forward(bev, motion, n);
      agent::ModelStep s;
      const std::size_t dyn = model_.config().dyn_floats();
      std::copy(o.waypoints.end() - 2 * agent::kGptWaypoints, o.waypoints.end(), s.waypoints.begin());
      s.next_dyn.assign(o.next_dyn.end() - static_cast<std::ptrdiff_t>(dyn), o.next_dyn.end());
      return s;
    };
    agent::RolloutOptions options;
    options.context_steps = K;
    options.steps = steps;
    options.needs_decision = model_actions;
    std::optional<agent::RouteChannel> route;  // the ego's SUMO route, for a route-channel model
    if (model_.config().route_channel) route.emplace(run.map, run.ego_route);
    options.route = route ? &*route : nullptr;
    const agent::Rollout rollout = agent::predict_rollout(inputs.history, raster, step_model, ego_step, options);

    // The truth and the baselines, seen from the rollout's ego (the logged one with `logged`).
    const Frame& first = run.frames[t0];
    const Bev copy_last = raster.dyn(first, first.ego.pose);
    const std::size_t plane = static_cast<std::size_t>(rollout.height) * rollout.width;
    SceneOutcome outcome;
    std::vector<cv::Mat> strip_rows[3];  // gt, model, cv
    cv::VideoWriter video;
    const std::string video_path = path_inside(scratch_, "videos/" + stem + ".mp4");
    for (int h = 1; h <= steps; ++h) {
      const Actor& ego = rollout.ego[static_cast<std::size_t>(h - 1)];
      Frame truth_frame = run.frames[t0 + h];
      truth_frame.ego = ego;
      const Bev truth = raster.dyn(truth_frame, ego.pose);
      const Bev cv_bev = raster.dyn(agent::constant_velocity_frame(first, ego, h * dt), ego.pose);
      const float* predicted[3] = {rollout.dyn_at(h), copy_last.data.data() + plane, cv_bev.data.data() + plane};
      const double at_s = h * dt;
      for (const double horizon : kPredictionHorizonsS) {
        if (std::fabs(horizon - at_s) > 1e-6) continue;
        const std::string tag = agent::prediction_horizon_label(horizon);
        for (int m = 0; m < 3; ++m) {
          const agent::PredictionScore s =
              agent::score_dyn(predicted[m], truth.data.data() + plane, rollout.height, rollout.width);
          nlohmann::json& into = outcome.metrics[kMethods[m]];
          into["MSE@" + tag] = s.dyn_mse;
          into["IoU@" + tag] = s.actor_iou;
          into["SignalIoU@" + tag] = s.signal_iou;
        }
      }
      // Columns at 1 s steps, and the last step when the horizon is shorter than a second.
      const bool column = h % static_cast<int>(std::lround(1.0 / dt)) == 0 || (h == steps && steps * dt < 1.0);
      if (!column && !args_.video) continue;
      cv::Mat gt = picture(raster, ego.pose, truth.data.data() + plane, 2);
      cv::Mat pr = picture(raster, ego.pose, rollout.dyn_at(h), 2);
      cv::Mat cvp = picture(raster, ego.pose, cv_bev.data.data() + plane, 2);
      char when[32];
      std::snprintf(when, sizeof when, "+%.1f s", at_s);
      label(gt, std::string("gt ") + when);
      label(pr, std::string("pr ") + when);
      label(cvp, std::string("cv ") + when);
      if (column) {
        strip_rows[0].push_back(gt);
        strip_rows[1].push_back(pr);
        strip_rows[2].push_back(cvp);
      }
      if (args_.video) {
        cv::Mat side;
        cv::hconcat(std::vector<cv::Mat>{gt, pr, cvp}, side);
        if (!video.isOpened()) {
          video.open(video_path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 1.0 / dt, side.size());
          if (!video.isOpened()) throw Error(video_path + ": cannot open an mp4v video writer");
        }
        video.write(side);
      }
    }
    if (video.isOpened()) video.release();
    if (!strip_rows[0].empty()) {
      std::vector<cv::Mat> rows;
      for (auto& r : strip_rows) {
        cv::Mat row;
        cv::hconcat(r, row);
        rows.push_back(row);
      }
      cv::Mat strip;
      cv::vconcat(rows, strip);
      write_png(path_inside(scratch_, "strips/" + stem + ".png"), strip);
    }
    return outcome;
  }

 private:
  const PredictArgs& args_;
  agent::GptModel& model_;
  const std::string scratch_;
};

// Puts this run's prediction.json, strips/ and videos/ into --out in place of an earlier run's:
// the folders are swapped by rename, then prediction.json, with SIGINT, SIGTERM and SIGHUP held
// off meanwhile, so that a killed predict leaves the earlier prediction whole with its own
// pictures (a SIGKILL can still land between two renames).
void publish(const std::string& scratch, const std::string& out, const std::string& json) {
  write_file_atomic(scratch + "/prediction.json", json);
  std::error_code ec;
  {
    const HeldSignals held;
    for (const char* folder : {"strips", "videos"}) {
      const fs::path mine = fs::path(scratch) / folder, theirs = fs::path(out) / folder;
      if (fs::exists(theirs, ec)) fs::rename(theirs, fs::path(scratch) / (std::string(folder) + ".old"), ec);
      if (!ec && fs::exists(mine)) fs::rename(mine, theirs, ec);
      if (ec) break;
    }
    if (!ec) fs::rename(fs::path(scratch) / "prediction.json", fs::path(out) / "prediction.json", ec);
  }
  if (ec) throw Error(out + ": cannot move the prediction into place: " + ec.message());
}


// The mean of every key over the scenes, per method.
nlohmann::json summarize(const nlohmann::json& scenes) {
  std::map<std::string, std::map<std::string, std::pair<double, int>>> sums;
  for (const auto& s : scenes)
    for (const auto& [method, keys] : s["metrics"].items())
      for (const auto& [key, value] : keys.items()) {
        auto& [sum, n] = sums[method][key];
        sum += value.get<double>();
        ++n;
      }
  nlohmann::json out = nlohmann::json::object();
  out["scenes"] = scenes.size();
  for (const auto& [method, keys] : sums)
    for (const auto& [key, sn] : keys) out[method][key] = sn.first / sn.second;
  return out;
}

int predict(const PredictArgs& args) {
  Suite suite = load_suite(args.input);
  override_seed(suite, args.seed);
  check_duration_override(suite, args.duration_s);
  check_output_names(args.out, suite);
  std::vector<NamedPath> files = suite_inputs(suite);
  files.push_back({"--model", args.model});
  files.push_back({"--out's prediction.json", args.out + "/prediction.json", true});
  check_distinct_files(files);
  check_sumo_args_spare(suite, files);
  // strips/ and videos/ of --out are replaced whole (publish): no input may lie in them.
  for (const char* folder : {"strips", "videos"}) {
    const std::string replaced = (std::filesystem::path(args.out) / folder).string();
    for (const NamedPath& f : files)
      if (!f.output && lies_inside(f.path, replaced))
        throw Error(f.what + ": " + f.path + " lies in " + replaced +
                    ", which predict replaces whole with its new pictures; move it out first");
  }
  prepare_output_dir(args.out, "--out");
  const PartFolder part(args.out, "--out");
  const std::string& scratch = part.path();
  prepare_output_dir(scratch + "/strips", "--out");
  if (args.video) prepare_output_dir(scratch + "/videos", "--out");

  agent::GptRuntime runtime;
  runtime.device = args.device;
  agent::GptModel model = agent::GptModel::load(args.model, runtime);
  const int K = model.config().context_steps;
  Predictor predictor(args, model, scratch);

  nlohmann::json scenes = nlohmann::json::array();
  const auto start = std::chrono::steady_clock::now();
  int failed = 0;
  for (std::size_t i = 0; i < suite.items.size(); ++i) {
    const SuiteItem& item = suite.items[i];
    const int seed = item.seed;
    RunOptions options;
    options.duration_s = args.duration_s;
    try {
      const ReferenceRun run =
          run_reference(item.scenario, seed, options, [](const Frame&, const RoadMap&) { stop_point(); });
      const double dt = item.scenario.step_length_s;
      const std::size_t steps = static_cast<std::size_t>(std::lround(args.horizon_s / dt));
      BevRasterizer raster(run.map, agent::bev_config_for_size(model.config().bev_size));
      int made = 0;
      for (std::size_t t0 = static_cast<std::size_t>(K - 1); t0 + steps < run.frames.size();
           t0 += static_cast<std::size_t>(args.every)) {
        stop_point();
        const std::string stem = item.scenario.name + "-s" + std::to_string(seed) + "-t" + std::to_string(t0);
        const SceneOutcome outcome = predictor.scene(run, raster, t0, dt, stem);
        scenes.push_back({{"scenario", item.scenario.name},
                          {"seed", seed},
                          {"t0_tick", t0},
                          {"t0_s", run.frames[t0].t},
                          {"strip", "strips/" + stem + ".png"},
                          {"metrics", outcome.metrics}});
        ++made;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "\rpredict: [%zu/%zu] %s seed %d, %d scene(s), %.0f s", i + 1, suite.items.size(),
                     item.scenario.name.c_str(), seed, made, elapsed);
        std::fflush(stderr);
      }
      if (made == 0)
        std::fprintf(stderr, "\npredict: %s seed %d: the run has %zu frames, fewer than K + %zu: no scene\n",
                     item.scenario.name.c_str(), seed, run.frames.size(), steps);
    } catch (const Error& e) {
      std::fprintf(stderr, "\npredict: %s seed %d failed: %s\n", item.scenario.name.c_str(), seed, e.what());
      ++failed;
    }
  }
  std::fprintf(stderr, "\n");
  // Nothing to show: an earlier prediction in --out stays as it was.
  if (scenes.empty())
    throw Error("predict: no scene in " + std::to_string(suite.items.size()) + " run(s)" +
                (failed > 0 ? " (" + std::to_string(failed) + " failed)" : std::string()) +
                "; a run needs K = " + std::to_string(K) + " frames of context and --horizon-s after them; " + args.out +
                " is left as it was");
  nlohmann::json horizons = nlohmann::json::array();
  for (const double h : kPredictionHorizonsS)
    if (h <= args.horizon_s + 1e-9) horizons.push_back(h);
  nlohmann::json doc = {{"format", "bevsim-prediction-1"},
                        {"suite", suite.name},
                        {"model", fs::path(args.model).filename().string()},
                        {"actions", args.actions},
                        {"horizon_s", args.horizon_s},
                        {"horizons_s", horizons},
                        {"every_ticks", args.every},
                        {"context_steps", K},
                        {"methods", {"model", "copy_last", "cv"}},
                        {"thresholds", {{"actor", agent::kActorIouThreshold}, {"signal", agent::kSignalIouThreshold}}},
                        {"scenes", scenes},
                        {"summary", summarize(scenes)}};
  const std::string out = path_inside(args.out, "prediction.json");
  stop_point();
  publish(scratch, args.out, dump_json(doc));
  std::fprintf(stderr, "predict: %zu scene(s) from %zu run(s), %d failed; wrote %s\n", scenes.size(),
               suite.items.size(), failed, out.c_str());
  return failed > 0 || scenes.empty() ? 2 : 0;
}

// SIGINT, SIGTERM and SIGHUP stop at the next frame; the scratch folder goes, --out stays as it was.
int predict_command(const PredictArgs& args) {
  return run_until_stopped("predict", "--out keeps what an earlier predict left there",
                           [&] { return predict(args); });
}

const CommandRegistration registration(
    "predict",
    "Predict the BEV 6 s ahead autoregressively with the GPT model; score it against the simulation, copy-last and "
    "constant velocity",
    [](CLI::App& app) {
      auto args = std::make_shared<PredictArgs>();
      app.add_option("input", args->input, "scenario or suite YAML")->required()->check(existing_file());
      app.add_option("--model", args->model, "GPT checkpoint (.pt)")->required()->check(existing_file());
      app.add_option("--out,-o", args->out, "output folder: prediction.json, strips/, videos/")->capture_default_str();
      app.add_option("--actions", args->actions,
                     "the ego's motion over the horizon: logged (its logged one-tick motion) or model (the planner's "
                     "execution of the model's own decisions)")
          ->check(CLI::IsMember({"logged", "model"}))
          ->capture_default_str();
      app.add_option("--horizon-s", args->horizon_s, "s predicted from each t0")
          ->check(number_range(0.5, 6.0, " s"))
          ->capture_default_str();
      app.add_option("--every", args->every, "ticks between two t0s of a run (the first is at K-1)")
          ->check(int_range(1, 1000000))
          ->capture_default_str();
      app.add_flag("--video", args->video, "also write an MP4 per scene (gt | pr | cv), fourcc mp4v");
      add_seed_option(app, args->seed, "SUMO seed for every scenario (default: the suite's)");
      add_duration_option(app, args->duration_s, "s of scenario clock (default: the scenario's)");
      add_device_option(app, args->device, "device of the model");
      return [args] { return predict_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
