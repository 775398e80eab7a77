// The pre-training dataset: GptSamples made on the fly from driving logs (docs/DESIGN.md, "Data").
//
// A sample ends at frame t of a scene (an index into the scene's frames) and covers the K frames
// j = t-K+1 .. t (step k = j - (t-K+1) in 0..K-1). For each of them it holds, in the layout of
// agent/gpt.hpp's GptSample:
//   bev[k]       the model's input of frame j at the ego pose of j       (C, H, W) in [0,1]:
//                the full BEV (3 channels), then with route_channel the route channel
//                (agent/model_input.hpp: the scene's route from the ego's step at j, the step
//                followed from the window's first frame on)
//   motion[k]    the ego motion over [j, j+1]: the ego pose of j+1 in the ego frame of j
//                (dx m, dy m, dyaw rad wrapped) and the ego speed at j+1 (m/s)      (4)
//   waypoints[k] the ego centres at j+1 .. j+40 in the ego frame of j (m)         (40, 2)
//   next_bev[k]  the full BEV of frame j+1 at the ego pose of j+1               (3, H, W)
//   next_env[k]  the env layer (ch0, road) of frame j+1 at the ego pose of j+1   (1, H, W)
// so a sample needs frames t-K+1 .. t+40: valid end frames are K-1 <= t <= last - 40, and every
// label is logged, never padded. The decision at step k may read bev[0..k] and motion[0..k-1],
// which depend only on frames <= j; motion[k] (a_k in the token sequence) comes after s_k.
//
// Splits are by scene, never by frame: a scene is in `val` when its scenario family is held out
// (`val_families`) or when a hash of (scenario, seed, ego id, split_seed) falls below
// `val_fraction`. The split is a function of the scene's identity alone, so adding logs never
// moves a scene from one side to the other, and the same scene recorded in two logs lands on the
// same side.
//
// Maps are rebuilt from each scene's network with `load_road_map` once per network file per
// Dataset, after `LogReader::check_network` has confirmed that the file is the one recorded.
//
// Threads: a Dataset is immutable once opened and may be shared by threads. A SampleBuilder
// (its own LogReaders and BEV rasterizers) is used by one thread at a time. DatasetLoader runs N
// SampleBuilders in background threads and hands samples out in a fixed order.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "agent/gpt.hpp"
#include "agent/model_input.hpp"
#include "sim/bev/rasterizer.hpp"
#include "sim/log/log.hpp"
#include "sim/world/world.hpp"

namespace bevsim::agent {

// The side length of the square field of view every BEV raster covers, in m (DESIGN.md: 224 px
// at 0.5 m/px). A raster of another size keeps this field of view and changes its pixel size.
constexpr double kBevFieldOfViewM = 112.0;

// The rasterizer config for a square BEV of `px` pixels: 112 m / px metres per pixel (224 ->
// 0.5 m/px, 64 -> 1.75 m/px), everything else at its default. The dataset and the closed-loop
// GPT policy both call this, so the model sees the same rasters in training and in the loop.
// Throws bevsim::Error for px outside [8, 4096].
BevConfig bev_config_for_size(int px);

// The action token's input for a step: the ego at `next` (one tick later) in the ego frame of
// `now` (dx, dy in m, dyaw in rad) and its speed at `next` (m/s). Never the 4 s future.
std::array<float, kGptMotionDim> ego_motion(const Actor& now, const Actor& next);

// How samples are cut from the logs and split.
struct DatasetConfig {
  int context_steps = 8;         // K, frames of history per sample (>= 1); GptConfig::context_steps
  int bev_size = 64;             // H = W, px (see bev_config_for_size); GptConfig::bev_size
  int stride = 1;                // use every stride-th valid end frame of a scene (>= 1)
  double val_fraction = 0.1;     // share of scenes (by identity hash) in the val split, in [0, 1]
  std::uint64_t split_seed = 0;  // picks another hash split of the same scenes
  std::vector<std::string> val_families;  // scenario families (scenario_family) held out
                                          // entirely: all their scenes are in val
  // Samples carry the route channel (GptConfig::route_channel): every scene needs its route
  // (SceneMeta::route); a log recorded before routes were stored is refused.
  bool route_channel = false;

  // Throws bevsim::Error naming the first bad field ("DatasetConfig.stride: ...").
  void validate() const;
};

// K and the raster size of a model; the split fields keep their defaults.
inline DatasetConfig dataset_config_for(const GptConfig& model) {
  DatasetConfig config;
  config.context_steps = model.context_steps;
  config.bev_size = model.bev_size;
  config.route_channel = model.route_channel != 0;
  return config;
}

enum class Split { train, val };
const char* to_string(Split split);

// The split of a scene by its identity; see the header comment. Pure: depends on nothing but
// the scene's scenario, seed and ego id and the config's split fields.
Split split_of_scene(const std::string& scenario, std::int64_t seed, const std::string& ego_id,
                     const DatasetConfig& config);

// One scene the dataset draws from.
struct DatasetScene {
  std::size_t log = 0;  // index into Dataset::log_paths()
  SceneMeta meta;
  Split split = Split::train;
  std::size_t network = 0;  // index into Dataset::network_paths()
};

// One sample: the scene (index into Dataset::scenes()) and its end frame t (index into the
// scene's frames, K-1 <= t <= frame_count-41).
struct SampleRef {
  std::size_t scene = 0;
  std::int64_t end = 0;

  bool operator==(const SampleRef& o) const { return scene == o.scene && end == o.end; }
  bool operator!=(const SampleRef& o) const { return !(*this == o); }
};

// A permutation of `refs` determined by `seed` alone (Fisher-Yates over SplitMix64, so it is the
// same with every compiler and standard library).
std::vector<SampleRef> shuffled(std::vector<SampleRef> refs, std::uint64_t seed);

// The index of a set of logs: their scenes, the split of each, and the samples of each split.
// Move-only; cheap to share by const reference across threads.
class Dataset {
 public:
  // Opens every log, lists its scenes, checks each scene's network (hash) and dt, and builds
  // one BEV rasterizer per network. Throws bevsim::Error naming the log (and the scene and
  // network where one is at fault): an unreadable log, a network whose content differs from the
  // recorded hash, a scene whose dt is not the decision dt (0.1 s), or an invalid config.
  // Not while a SumoWorld is open in this process (load_road_map needs libsumo).
  static Dataset open(const std::vector<std::string>& log_paths, const DatasetConfig& config);

  Dataset(Dataset&&) noexcept;
  Dataset& operator=(Dataset&&) noexcept;
  ~Dataset();

  const DatasetConfig& config() const;
  const std::vector<std::string>& log_paths() const;
  const std::vector<std::string>& network_paths() const;
  // Every scene of every log, log by log, each log's scenes by id.
  const std::vector<DatasetScene>& scenes() const;
  // The samples of a split in index order: scene by scene, end frames ascending by `stride`.
  const std::vector<SampleRef>& samples(Split split) const;
  // The rasterizer of network `network` (index into network_paths()), configured by
  // bev_config_for_size(config().bev_size). Each thread copies it (copies share the prepared map).
  const BevRasterizer& rasterizer(std::size_t network) const;
  // The route of scene `scene` (index into scenes()) prepared for drawing; empty without
  // config().route_channel.
  const RouteChannel& route(std::size_t scene) const;

 private:
  struct Impl;
  explicit Dataset(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The pure part of a sample: `window` holds frames t-K+1 .. t+40 of one scene (K + 40 frames,
// each with the scene's ego as `ego`), and `raster` renders them; with `route` (not null) the
// input has the route channel. Fills `out` (resized; its allocations are reused) as described
// in the header comment. Throws bevsim::Error when the window has another length or a frame
// cannot be rasterized (non-finite pose).
void make_gpt_sample(const std::vector<Frame>& window, int context_steps, BevRasterizer& raster,
                     GptSample& out, const RouteChannel* route = nullptr);

// A sample of a closed-loop rollout (bevsim finetune): `window` holds the K + 1 frames j..j+K as
// they happened, and labels[k] the decision label at frame j+k (40 waypoints x, y in its ego
// frame, m; DAgger: what an expert would do from the state the policy itself reached). Inputs,
// motions (the executed ego motion) and targets are as in make_gpt_sample; the waypoints are the
// labels. Throws bevsim::Error for K < 1 or counts that do not match.
void make_relabelled_sample(const std::vector<Frame>& window, const std::vector<std::array<float, 2 * kGptWaypoints>>& labels,
                            BevRasterizer& raster, GptSample& out, const RouteChannel* route = nullptr);

// Builds samples of one Dataset. Holds its own LogReaders (opened on first use) and its own
// copies of the rasterizers, so each thread needs one. The Dataset must outlive it.
class SampleBuilder {
 public:
  explicit SampleBuilder(const Dataset& dataset);

  // The sample `ref` of the dataset, into `out` (allocations reused). Throws bevsim::Error
  // naming the log, the scene and the end frame on a bad ref or a corrupt log.
  void build(const SampleRef& ref, GptSample& out);
  GptSample build(const SampleRef& ref);

  // The frames t-K+1 .. t+40 that `ref` is made from (for tests and tools).
  std::vector<Frame> window(const SampleRef& ref);

 private:
  void read_window(const SampleRef& ref, std::vector<Frame>& frames);

  const Dataset* dataset_;
  std::vector<std::optional<LogReader>> readers_;          // by log index
  std::vector<std::optional<BevRasterizer>> rasterizers_;  // by network index
  std::vector<Frame> window_;                              // scratch
};

struct LoaderOptions {
  int threads = 2;   // worker threads, each with its own SampleBuilder (>= 1)
  int prefetch = 0;  // samples built ahead of the consumer at most; 0 = 2 * threads
};

// Prefetches the samples of `order` in background threads and hands them out in that order:
// the i-th call of next() returns the sample of order[i], whatever the thread count and timing.
// At most `prefetch` finished samples wait in memory (plus one in the making per thread). The
// Dataset must outlive the loader; destroying the loader early stops and joins its threads.
class DatasetLoader {
 public:
  DatasetLoader(const Dataset& dataset, std::vector<SampleRef> order,
                const LoaderOptions& options = {});
  ~DatasetLoader();
  DatasetLoader(const DatasetLoader&) = delete;
  DatasetLoader& operator=(const DatasetLoader&) = delete;

  std::size_t size() const { return order_.size(); }
  std::size_t position() const;  // samples handed out so far

  // The next sample, or nullopt once all of `order` has been handed out. A worker's failure is
  // rethrown here, at the sample it failed on, as bevsim::Error naming the sample.
  std::optional<GptSample> next();
  // Up to `n` next samples (fewer at the end, none once done).
  std::vector<GptSample> next_batch(std::size_t n);
  // Hands a used sample back so that a worker builds a later one into its buffers. Optional: a
  // 224 x 224, K = 8 sample is 11 MB, and building into fresh memory cost 30 ms against 1.6 ms
  // into mapped buffers on the dev machine (BM_DatasetSampleFresh vs BM_DatasetSample). At most
  // prefetch + threads samples are kept; the rest are freed.
  void recycle(GptSample&& used);

 private:
  struct Slot {
    bool ready = false;
    GptSample sample;
    std::exception_ptr error;
  };
  void work(SampleBuilder& builder);

  const Dataset* dataset_;
  std::vector<SampleRef> order_;
  std::size_t capacity_ = 1;

  mutable std::mutex mutex_;
  std::condition_variable room_;    // workers wait for a free slot
  std::condition_variable filled_;  // the consumer waits for its slot
  std::vector<Slot> slots_;         // ring: sample i lives in slots_[i % capacity_]
  std::vector<GptSample> spares_;   // recycled samples whose buffers workers reuse
  std::size_t claimed_ = 0;         // next index a worker will take
  std::size_t consumed_ = 0;        // next index next() returns
  bool stop_ = false;
  std::vector<std::unique_ptr<SampleBuilder>> builders_;
  std::vector<std::thread> threads_;
};

}  // namespace bevsim::agent
