#include "agent/dataset.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "agent/baselines.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/policy.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace bevsim::agent {

namespace {

constexpr int kFutureFrames = kDecisionSteps;  // frames after an end frame that its labels need
static_assert(kFutureFrames == kGptWaypoints, "the dataset's labels are the model's waypoints");

// SplitMix64 (Steele, Lea, Flood 2014): a fixed, portable generator and bit mixer. std::shuffle
// and std::uniform_int_distribution are implementation-defined, so they would give another order
// with another standard library.
std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() { return splitmix64_mix(state += 0x9e3779b97f4a7c15ull); }
  // Uniform in [0, bound), bound >= 1, by rejection (no modulo bias).
  std::uint64_t below(std::uint64_t bound) {
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t limit = max - max % bound;
    std::uint64_t r = next();
    while (r >= limit) r = next();
    return r % bound;
  }
};

std::string scene_label(const std::string& log_path, const SceneMeta& s) {
  return log_path + ": scene " + std::to_string(s.id) + " (scenario " + s.scenario + ", seed " +
         std::to_string(s.seed) + ", ego " + s.ego_id + ")";
}

void copy_floats(const float* from, std::size_t n, std::vector<float>& to, std::size_t at) {
  std::memcpy(to.data() + at, from, n * sizeof(float));
}

}  // namespace

std::array<float, kGptMotionDim> ego_motion(const Actor& now, const Actor& next) {
  const Pose next_in_ego = body_from_world(now.pose, next.pose);
  return {static_cast<float>(next_in_ego.x), static_cast<float>(next_in_ego.y), static_cast<float>(next_in_ego.yaw),
          static_cast<float>(next.speed)};
}

BevConfig bev_config_for_size(int px) {
  if (px < 8 || px > 4096)
    throw Error("bev_config_for_size: bev_size " + std::to_string(px) + " px is outside [8, 4096]");
  BevConfig config;
  config.width_px = px;
  config.height_px = px;
  config.pixel_size_m = kBevFieldOfViewM / px;
  return config;
}

void DatasetConfig::validate() const {
  if (context_steps < 1 || context_steps > 100000)
    throw Error("DatasetConfig.context_steps: " + std::to_string(context_steps) +
                " is outside [1, 100000]");
  if (bev_size < 8 || bev_size > 4096)
    throw Error("DatasetConfig.bev_size: " + std::to_string(bev_size) + " px is outside [8, 4096]");
  if (stride < 1) throw Error("DatasetConfig.stride: " + std::to_string(stride) + " must be >= 1");
  if (!std::isfinite(val_fraction) || val_fraction < 0.0 || val_fraction > 1.0)
    throw Error("DatasetConfig.val_fraction: " + std::to_string(val_fraction) +
                " is outside [0, 1]");
  for (const std::string& family : val_families)
    if (family.empty()) throw Error("--val-family (DatasetConfig.val_families): an empty family name");
}

const char* to_string(Split split) { return split == Split::train ? "train" : "val"; }

Split split_of_scene(const std::string& scenario, std::int64_t seed, const std::string& ego_id,
                     const DatasetConfig& config) {
  const std::string family = scenario_family(scenario);
  for (const std::string& held_out : config.val_families)
    if (held_out == family || held_out == scenario) return Split::val;
  if (config.val_fraction <= 0.0) return Split::train;
  if (config.val_fraction >= 1.0) return Split::val;
  // The unit separator cannot occur in a scenario name or a SUMO id, so the key is unambiguous.
  const std::string key = scenario + '\x1f' + std::to_string(seed) + '\x1f' + ego_id + '\x1f' +
                          std::to_string(config.split_seed);
  // FNV-1a's low bits are weak for short keys; the SplitMix64 finalizer spreads them.
  const std::uint64_t h = splitmix64_mix(std::stoull(fnv1a_hex(key), nullptr, 16));
  const double u = static_cast<double>(h >> 11) * 0x1.0p-53;  // uniform in [0, 1)
  return u < config.val_fraction ? Split::val : Split::train;
}

std::vector<SampleRef> shuffled(std::vector<SampleRef> refs, std::uint64_t seed) {
  SplitMix64 rng{seed};
  for (std::size_t i = refs.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.below(i));
    std::swap(refs[i - 1], refs[j]);
  }
  return refs;
}

// ---- Dataset ----

struct Dataset::Impl {
  DatasetConfig config;
  std::vector<std::string> log_paths;
  std::vector<std::string> network_paths;
  std::vector<DatasetScene> scenes;
  std::vector<SampleRef> train;
  std::vector<SampleRef> val;
  std::vector<BevRasterizer> rasterizers;  // by network index
  std::vector<RouteChannel> routes;        // by scene index, with config.route_channel
};

Dataset::Dataset(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Dataset::Dataset(Dataset&&) noexcept = default;
Dataset& Dataset::operator=(Dataset&&) noexcept = default;
Dataset::~Dataset() = default;

Dataset Dataset::open(const std::vector<std::string>& log_paths, const DatasetConfig& config) {
  config.validate();
  if (log_paths.empty()) throw Error("Dataset: no log files given");
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->log_paths = log_paths;
  const std::int64_t k = config.context_steps;

  std::map<std::string, std::size_t> network_index;
  std::set<std::pair<std::string, std::string>> checked;  // (network path, recorded hash)
  std::vector<std::string> first_user;                    // by network: who needs it, for errors
  // A log given twice (by another name too), or a scene recorded twice, would count its samples
  // twice without a word.
  std::map<std::string, std::string> scene_seen;  // scene identity -> its label
  // Every run's signal lanes must be lanes of its network (checked once the maps are read).
  std::vector<LogReader> readers;
  std::map<std::pair<std::size_t, std::int64_t>, std::pair<std::size_t, std::string>> runs;  // -> network, label
  for (std::size_t log = 0; log < log_paths.size(); ++log) {
    for (std::size_t other = 0; other < log; ++other) {
      std::error_code ec;
      if (log_paths[other] == log_paths[log] ||
          std::filesystem::equivalent(log_paths[other], log_paths[log], ec))
        throw Error(log_paths[log] + ": this log is given twice (also as " + log_paths[other] +
                    ")");
    }
    readers.push_back(LogReader::open(log_paths[log]));
    const LogReader& reader = readers.back();
    for (const SceneMeta& meta : reader.scenes()) {
      const std::string label = scene_label(log_paths[log], meta);
      const std::string identity = meta.scenario + '\x1f' + std::to_string(meta.seed) + '\x1f' +
                                   meta.ego_id + '\x1f' + meta.network_hash + '\x1f' +
                                   std::to_string(meta.frame_count);
      const auto seen = scene_seen.emplace(identity, label).first;
      if (seen->second != label)
        throw Error(label + ": the same scene is already in the data as " + seen->second +
                    " (recorded twice?); give each recording once");
      // The labels are 40 frames = 4 s only at the decision tick.
      if (!(std::abs(meta.dt - kDecisionDt) <= 1e-9))
        throw Error(label + ": dt " + std::to_string(meta.dt) + " s, but the dataset needs " +
                    std::to_string(kDecisionDt) + " s ticks (40 waypoints = 4 s)");
      if (checked.insert({meta.network_path, meta.network_hash}).second) {
        try {
          LogReader::check_network(meta, meta.network_path);
        } catch (const Error& e) {
          throw Error(label + ": network " + meta.network_path + ": " + e.what());
        }
      }
      auto [it, added] = network_index.emplace(meta.network_path, impl->network_paths.size());
      if (added) {
        impl->network_paths.push_back(meta.network_path);
        first_user.push_back(label);
      }

      runs.emplace(std::make_pair(log, meta.run_id), std::make_pair(it->second, label));
      DatasetScene scene;
      scene.log = log;
      scene.meta = meta;
      scene.split = split_of_scene(meta.scenario, meta.seed, meta.ego_id, config);
      scene.network = it->second;
      const std::size_t scene_index = impl->scenes.size();
      impl->scenes.push_back(scene);
      std::vector<SampleRef>& side = scene.split == Split::train ? impl->train : impl->val;
      for (std::int64_t t = k - 1; t + kFutureFrames <= meta.frame_count - 1; t += config.stride)
        side.push_back({scene_index, t});
    }
  }

  // A held-out family that no scene has is a typo: it would silently hold out nothing.
  std::set<std::string> families;
  for (const DatasetScene& s : impl->scenes) families.insert(scenario_family(s.meta.scenario));
  for (const std::string& held_out : config.val_families)
    if (!families.count(held_out)) {
      std::string known;
      for (const std::string& f : families) known += (known.empty() ? "" : ", ") + f;
      throw Error("val family `" + held_out + "`: no scene of the logs is of it (their families: " + known + ")");
    }

  const BevConfig bev = bev_config_for_size(config.bev_size);
  std::vector<RoadMap> maps;
  for (std::size_t n = 0; n < impl->network_paths.size(); ++n) {
    RoadMap map;
    try {
      map = load_road_map(impl->network_paths[n]);
    } catch (const Error& e) {
      throw Error(first_user[n] + ": network " + impl->network_paths[n] + ": " + e.what());
    }
    maps.push_back(std::move(map));
  }
  for (std::size_t log = 0; log < readers.size(); ++log)
    for (const auto& [run_id, lane] : readers[log].signal_lanes()) {
      const auto use = runs.find({log, run_id});
      if (use != runs.end() && !maps[use->second.first].lane_index(lane))
        throw Error(use->second.second + ": corrupt log: run " + std::to_string(run_id) + " holds signal states of lane '" +
                    lane + "', which is not a lane of its network " + impl->network_paths[use->second.first]);
    }
  for (const RoadMap& map : maps) impl->rasterizers.emplace_back(map, bev);
  if (config.route_channel) {
    impl->routes.resize(impl->scenes.size());
    for (std::size_t i = 0; i < impl->scenes.size(); ++i) {
      const DatasetScene& scene = impl->scenes[i];
      const std::string label = scene_label(log_paths[scene.log], scene.meta);
      if (scene.meta.route.empty())
        throw Error(label + ": the scene has no route, which the model's route channel needs (the log was recorded "
                            "before bevsim stored routes); record it again, or train without the route channel "
                            "(route_channel: 0 in a model config)");
      try {
        impl->routes[i] = RouteChannel(maps[scene.network], scene.meta.route);
      } catch (const Error& e) {
        throw Error(label + ": corrupt log: " + e.what());
      }
    }
  }
  return Dataset(std::move(impl));
}

const DatasetConfig& Dataset::config() const { return impl_->config; }
const std::vector<std::string>& Dataset::log_paths() const { return impl_->log_paths; }
const std::vector<std::string>& Dataset::network_paths() const { return impl_->network_paths; }
const std::vector<DatasetScene>& Dataset::scenes() const { return impl_->scenes; }
const std::vector<SampleRef>& Dataset::samples(Split split) const {
  return split == Split::train ? impl_->train : impl_->val;
}
const BevRasterizer& Dataset::rasterizer(std::size_t network) const {
  return impl_->rasterizers.at(network);
}
const RouteChannel& Dataset::route(std::size_t scene) const {
  static const RouteChannel none;
  return impl_->config.route_channel ? impl_->routes.at(scene) : none;
}

// ---- samples ----

namespace {

// Everything of a sample but its waypoints, from window[0..K]: the inputs of frames 0..K-1, the
// targets of frames 1..K and the motions between them (see the header comment).
void fill_inputs_and_targets(const std::vector<Frame>& window, std::size_t k_steps, BevRasterizer& raster,
                             GptSample& out, const RouteChannel* route) {
  const BevConfig& cfg = raster.config();
  const std::size_t plane = static_cast<std::size_t>(cfg.height_px) * cfg.width_px;
  const std::size_t bev_floats = Bev::kChannels * plane;
  const int input_channels = Bev::kChannels + (route ? 1 : 0);
  const std::size_t input_floats = static_cast<std::size_t>(input_channels) * plane;
  out.bev.resize(k_steps * input_floats);
  out.next_bev.resize(k_steps * bev_floats);
  out.next_env.resize(k_steps * plane);
  out.motion.resize(k_steps * kGptMotionDim);
  out.waypoints.resize(k_steps * kGptWaypoints * 2);

  // Frames 0..K of the window are rendered once each: frame r is the input bev[r] (r < K) and the
  // target next_bev[r-1] (r >= 1) at the same pose, so rendering it twice would only cost time.
  // next_env is ch0 of that raster: `full` equals env + dyn bit for bit and dyn's ch0 is zero, so
  // ch0 is exactly env(pose) (tests/agent/dataset_test.cpp checks it against env()).
  // One raster of scratch per thread: a fresh 600 kB buffer per sample would be a fresh mapping
  // (page faults) on every call. The inputs are drawn in place; frame K (only a target) into it.
  thread_local Bev scratch;
  static const RouteChannel no_route;
  std::size_t step = 0;  // the ego's route step, followed from the window's first frame
  for (std::size_t r = 0; r <= k_steps; ++r) {
    const Frame& frame = window[r];
    const float* drawn;
    if (r < k_steps) {
      float* input = out.bev.data() + r * input_floats;
      draw_model_input(raster, route ? *route : no_route, step, frame, input_channels, input);
      drawn = input;
    } else {
      raster.full(frame, frame.ego.pose, scratch);
      drawn = scratch.data.data();
    }
    if (r >= 1) {
      copy_floats(drawn, bev_floats, out.next_bev, (r - 1) * bev_floats);
      copy_floats(drawn, plane, out.next_env, (r - 1) * plane);
    }
  }
  for (std::size_t k = 0; k < k_steps; ++k) {
    const auto motion = ego_motion(window[k].ego, window[k + 1].ego);
    std::copy(motion.begin(), motion.end(), out.motion.begin() + static_cast<long>(k * kGptMotionDim));
  }
}

}  // namespace

void make_gpt_sample(const std::vector<Frame>& window, int context_steps, BevRasterizer& raster,
                     GptSample& out, const RouteChannel* route) {
  const std::size_t k_steps = static_cast<std::size_t>(context_steps);
  if (context_steps < 1 || window.size() != k_steps + kFutureFrames)
    throw Error("make_gpt_sample: a window of " + std::to_string(window.size()) +
                " frames, expected K + 40 = " + std::to_string(context_steps + kFutureFrames));
  fill_inputs_and_targets(window, k_steps, raster, out, route);
  for (std::size_t k = 0; k < k_steps; ++k) {
    // k + 40 <= K - 1 + 40 = the window's last frame, so no waypoint is a repeated last frame.
    const std::vector<Vec2> future = logged_future_ego(window, k);
    float* waypoints = out.waypoints.data() + k * kGptWaypoints * 2;
    for (int i = 0; i < kGptWaypoints; ++i) {
      waypoints[2 * i] = static_cast<float>(future[i].x());
      waypoints[2 * i + 1] = static_cast<float>(future[i].y());
    }
  }
}

void make_relabelled_sample(const std::vector<Frame>& window, const std::vector<std::array<float, 2 * kGptWaypoints>>& labels,
                            BevRasterizer& raster, GptSample& out, const RouteChannel* route) {
  if (window.size() < 2 || labels.size() + 1 != window.size())
    throw Error("make_relabelled_sample: " + std::to_string(window.size()) + " frames and " +
                std::to_string(labels.size()) + " labels, expected K + 1 frames and K labels (K >= 1)");
  const std::size_t k_steps = labels.size();
  fill_inputs_and_targets(window, k_steps, raster, out, route);
  for (std::size_t k = 0; k < k_steps; ++k)
    std::copy(labels[k].begin(), labels[k].end(), out.waypoints.begin() + static_cast<long>(k * kGptWaypoints * 2));
}

SampleBuilder::SampleBuilder(const Dataset& dataset)
    : dataset_(&dataset),
      readers_(dataset.log_paths().size()),
      rasterizers_(dataset.network_paths().size()) {}

std::vector<Frame> SampleBuilder::window(const SampleRef& ref) {
  std::vector<Frame> frames;
  read_window(ref, frames);
  return frames;
}

void SampleBuilder::read_window(const SampleRef& ref, std::vector<Frame>& frames) {
  const std::vector<DatasetScene>& scenes = dataset_->scenes();
  if (ref.scene >= scenes.size())
    throw Error("dataset sample: scene index " + std::to_string(ref.scene) + " of " +
                std::to_string(scenes.size()));
  const DatasetScene& scene = scenes[ref.scene];
  const std::string& log_path = dataset_->log_paths()[scene.log];
  const std::int64_t k = dataset_->config().context_steps;
  if (ref.end < k - 1 || ref.end + kFutureFrames > scene.meta.frame_count - 1)
    throw Error(scene_label(log_path, scene.meta) + ": end frame " + std::to_string(ref.end) +
                " needs frames " + std::to_string(ref.end - k + 1) + ".." +
                std::to_string(ref.end + kFutureFrames) + " of a scene of " +
                std::to_string(scene.meta.frame_count));
  std::optional<LogReader>& reader = readers_[scene.log];
  if (!reader) reader = LogReader::open(log_path);
  const std::size_t count = static_cast<std::size_t>(k + kFutureFrames);
  frames.resize(count);  // keeps the frames' actor vectors from the last sample
  FrameCursor cursor =
      reader->frames(scene.meta.id, ref.end - k + 1, static_cast<std::int64_t>(count));
  for (std::size_t i = 0; i < count; ++i) {
    if (!cursor.next(frames[i]))
      throw Error(scene_label(log_path, scene.meta) + ": the log ends " +
                  std::to_string(count - i) + " frames before the end of the sample at frame " +
                  std::to_string(ref.end));
    // Labels are "the next 40 frames"; that only means 4 s if time runs forward frame by frame.
    if (i > 0 && !(frames[i].t > frames[i - 1].t))
      throw Error(scene_label(log_path, scene.meta) + ": corrupt log: frame " +
                  std::to_string(ref.end - k + 1 + static_cast<std::int64_t>(i)) + " does not come after the one before it");
  }
}

void SampleBuilder::build(const SampleRef& ref, GptSample& out) {
  read_window(ref, window_);
  const DatasetScene& scene = dataset_->scenes()[ref.scene];
  std::optional<BevRasterizer>& raster = rasterizers_[scene.network];
  if (!raster) raster.emplace(dataset_->rasterizer(scene.network));  // shares the prepared map
  try {
    make_gpt_sample(window_, dataset_->config().context_steps, *raster, out,
                    dataset_->config().route_channel ? &dataset_->route(ref.scene) : nullptr);
  } catch (const Error& e) {
    throw Error(scene_label(dataset_->log_paths()[scene.log], scene.meta) + ": end frame " +
                std::to_string(ref.end) + ": " + e.what());
  }
}

GptSample SampleBuilder::build(const SampleRef& ref) {
  GptSample out;
  build(ref, out);
  return out;
}

// ---- DatasetLoader ----

DatasetLoader::DatasetLoader(const Dataset& dataset, std::vector<SampleRef> order,
                             const LoaderOptions& options)
    : dataset_(&dataset), order_(std::move(order)) {
  if (options.threads < 1 || options.threads > 1024)
    throw Error("LoaderOptions.threads: " + std::to_string(options.threads) +
                " is outside [1, 1024]");
  if (options.prefetch < 0)
    throw Error("LoaderOptions.prefetch: " + std::to_string(options.prefetch) + " must be >= 0");
  capacity_ =
      static_cast<std::size_t>(options.prefetch > 0 ? options.prefetch : 2 * options.threads);
  slots_.resize(capacity_);
  for (int i = 0; i < options.threads; ++i)
    builders_.push_back(std::make_unique<SampleBuilder>(*dataset_));
  try {
    for (auto& builder : builders_) threads_.emplace_back([this, b = builder.get()] { work(*b); });
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    room_.notify_all();
    for (std::thread& t : threads_) t.join();
    throw;
  }
}

DatasetLoader::~DatasetLoader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  room_.notify_all();
  for (std::thread& t : threads_) t.join();
}

std::size_t DatasetLoader::position() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return consumed_;
}

// Workers claim indexes in order, but may finish them in any order; each result goes to the slot
// of its index and next() waits for exactly that slot, so thread timing never changes what sample
// i is. A worker claims index i only while i < consumed + capacity, which is what bounds memory
// and guarantees slot i % capacity was emptied by the consumer.
void DatasetLoader::work(SampleBuilder& builder) {
  for (;;) {
    std::size_t i = 0;
    GptSample sample;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      room_.wait(lock, [&] {
        return stop_ || claimed_ >= order_.size() || claimed_ < consumed_ + capacity_;
      });
      if (stop_ || claimed_ >= order_.size()) return;
      i = claimed_++;
      if (!spares_.empty()) {
        sample = std::move(spares_.back());
        spares_.pop_back();
      }
    }
    std::exception_ptr error;
    try {
      builder.build(order_[i], sample);
    } catch (const std::exception& e) {
      error =
          std::make_exception_ptr(Error("dataset sample " + std::to_string(i) + ": " + e.what()));
    } catch (...) {
      error =
          std::make_exception_ptr(Error("dataset sample " + std::to_string(i) + ": unknown error"));
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Slot& slot = slots_[i % capacity_];
      slot.sample = std::move(sample);
      slot.error = error;
      slot.ready = true;
    }
    filled_.notify_all();
  }
}

std::optional<GptSample> DatasetLoader::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (consumed_ >= order_.size()) return std::nullopt;
  Slot& slot = slots_[consumed_ % capacity_];
  filled_.wait(lock, [&] { return slot.ready; });
  GptSample sample = std::move(slot.sample);
  const std::exception_ptr error = slot.error;
  slot.sample = GptSample{};
  slot.error = nullptr;
  slot.ready = false;
  ++consumed_;
  lock.unlock();
  room_.notify_all();
  if (error) std::rethrow_exception(error);
  return sample;
}

void DatasetLoader::recycle(GptSample&& used) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spares_.size() < capacity_ + threads_.size()) spares_.push_back(std::move(used));
}

std::vector<GptSample> DatasetLoader::next_batch(std::size_t n) {
  std::vector<GptSample> batch;
  batch.reserve(n);
  while (batch.size() < n) {
    std::optional<GptSample> sample = next();
    if (!sample) break;
    batch.push_back(std::move(*sample));
  }
  return batch;
}

}  // namespace bevsim::agent
