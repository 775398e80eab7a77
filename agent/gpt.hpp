// The BEVGPT model (docs/DESIGN.md, "The GPT agent"): a causal transformer over the token
// sequence s_1, a_1, ..., s_K, a_K, where s_t encodes the BEV raster at t and a_t the ego motion
// executed over [t, t+dt]. A decision head on s_t gives the 4 s plan (40x2 waypoints); a
// prediction head on a_t gives the dynamic channels of the next BEV.
//
// This header is torch-free on purpose, so that policies, the loop and the CLI can use the model
// without compiling libtorch: the network, its KV cache and the optimizer live behind pimpls in
// agent/gpt.cpp. All arrays are row-major float32.
//
// Positions (why the window can slide for free): the "learned timestep embedding" is a learned
// *relative* one. Every attention layer holds a table R of shape (n_head, K, head_dim) and the
// attention logit between a query at step i and a key at step j is q.(k + R[i - j]) / sqrt(d),
// as in Shaw et al. (2018). Nothing absolute enters a cached key or value, so once K steps are
// cached the oldest step's keys and values are simply dropped and the new step attends over the
// last K steps; no re-encoding is needed. A key at step j is visible to a query at step i iff it
// comes earlier in the sequence and i - j < K (a sliding-window causal mask). Within the first K
// steps this is exactly the plain causal mask the model is trained with. After K steps the
// cached keys of the oldest steps in the window were themselves computed over windows reaching
// further back (as in Mistral's sliding-window attention), so the context a decision sees grows
// with depth beyond K; `GptModel::forward` over a long sequence computes exactly the same thing.
//
// Normalization inside the model: waypoints are predicted in units of `waypoint_scale_m`
// (10 m by default) and the decision MSE is computed in those units; motions are divided by
// `motion_scale` before the embedding. Callers always see metres, radians and m/s.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bevsim::agent {

constexpr int kGptWaypoints = 40;   // 4 s at dt = 0.1 s
constexpr int kGptMotionDim = 4;    // dx (m), dy (m), dyaw (rad), speed (m/s)
constexpr int kGptBevChannels = 3;  // road, actors, signals (docs/DESIGN.md)
constexpr int kGptDynChannels = 2;  // actors, signals: the part of the BEV the model predicts

// Architecture and training hyper-parameters. Start from `GptConfig::preset(name)`; any field can
// be overridden from a YAML model config (`load_gpt_config`).
//
// Presets (the BEV raster always covers 112 m, ego at (0.25 W, 0.5 H); its size sets the pixel size):
//   tiny  : 64x64 BEV (1.75 m/px), 2 layers, 2 heads, 64 wide, K = 8. For tests.
//   tiny and small read the route channel (route_channel: 1, 4 input channels); `paper` and
//   checkpoints made before the route channel read the paper's 3 (set route_channel: 0 in a
//   model config for a 3-channel tiny or small).
//   small : 224x224 BEV (the DESIGN default, 112 m), 4 layers, 8 heads, 192 wide, MLP 768,
//           K = 8, batch 4 (about 4.5M parameters; an 18 MB weights-only export). The CPU default: a patch-4 stem plus 3 stride-2 convs (224 -> 56 -> 7) keeps
//           a decision with the KV cache well under 5 ms on one thread, and a training step on two
//           cores near a second.
//   paper : 224x224x3, 6 layers, 16 heads, embedding 4096, ReLU, batch 8, K = 60, dropout 0.1,
//           lr 1e-5, weight decay 1e-5, eps 1e-4, alpha = 60 deg, 1e4 warm-up steps (~1.3e9
//           parameters, about 5 GB of float32 weights; it builds and runs but is not for CPUs).
struct GptConfig {
  std::string preset_name = "tiny";  // the preset these values started from (informational)

  // Input raster. The rasterizer must be configured to produce exactly this.
  int bev_size = 64;          // H = W, px
  // 1: the decision head predicts the residual to a constant-velocity prior (the ego keeps the
  // speed of the last motion token, straight ahead), which keeps short horizons accurate from the
  // first steps of training; 0: it predicts the waypoints directly (checkpoints that predate it).
  int cv_prior = 1;
  // 1: the input has a fourth channel after the BEV's three, the ego's route from where it is on
  // (agent/model_input.hpp); 0: the paper's three channels (checkpoints that predate it, and the
  // `paper` preset).
  int route_channel = 1;
  double bev_m_per_px = 1.75;  // m/px, = 112 m / bev_size; not used by the network, tells the rasterizer what to make

  // BEV encoder (and, mirrored, the prediction decoder). A stem conv with kernel = stride = patch
  // gives cnn_channels[0] channels at bev_size/patch; each further entry is a 4x4 stride-2 conv.
  // bev_size must be divisible by patch * 2^(cnn_channels.size() - 1).
  int patch = 4;  // px
  std::vector<int> cnn_channels = {16, 32, 32};

  // Transformer: pre-norm blocks, causal self-attention, MLP with ReLU, dropout.
  int n_layer = 2;
  int n_head = 2;
  int n_embd = 64;        // d-model; divisible by n_head
  int mlp_hidden = 256;   // width of the MLP inside each block
  int context_steps = 8;  // K: steps in the context window (2K tokens)
  double dropout = 0.0;   // on embeddings, attention weights and residual branches

  // Normalization (see the header comment).
  double waypoint_scale_m = 10.0;                              // m per model unit
  std::array<double, 4> motion_scale = {1.0, 1.0, 0.1, 10.0};  // m, m, rad, m/s per model unit

  // Training (AdamW with linear warm-up).
  int batch_size = 8;          // sequences per step (used by the trainer's callers)
  double lr = 1e-3;            // peak learning rate
  double weight_decay = 1e-2;  // AdamW decoupled weight decay
  double adam_eps = 1e-8;
  double adam_beta1 = 0.9;
  double adam_beta2 = 0.999;
  int warmup_steps = 0;         // lr ramps linearly from lr/warmup to lr over this many steps
  double alpha_deg = 60.0;      // loss mix: sin(alpha)*decision + cos(alpha)*100*prediction
  double grad_clip_norm = 1.0;  // global gradient-norm clip; 0 disables
  std::uint64_t seed = 0;       // torch seed for the initial weights

  // The named preset ("tiny", "small", "paper"). Throws bevsim::Error for another name.
  static GptConfig preset(const std::string& name);

  // "field: why" for the first invalid field, or nullopt when the config is valid.
  std::optional<std::string> problem() const;
  // Throws bevsim::Error("<field>: <why>") when `problem()` finds one.
  void validate() const;

  // Compares the fields that define the network and its input/output units (everything above
  // "Training"). Returns "field: <this> vs <other>" for the first difference, or nullopt.
  // Training fields may differ, e.g. a fine-tuning run resumes with another lr.
  std::optional<std::string> architecture_mismatch(const GptConfig& other) const;

  int tokens() const { return 2 * context_steps; }
  std::size_t bev_floats() const;  // 3 * H * W: the BEV raster
  int input_channels() const { return kGptBevChannels + route_channel; }
  std::size_t input_floats() const;  // input_channels() * H * W: what the model reads per step
  std::size_t dyn_floats() const;  // 2 * H * W
};

// Reads a YAML model config: an optional `preset:` (default "small") then overrides of any field
// of GptConfig, by its name. Unknown fields, bad types and invalid values throw bevsim::Error
// "file:line: field: why".
GptConfig load_gpt_config(const std::string& path);
// The same from YAML text; `source` names it in errors.
GptConfig parse_gpt_config_yaml(const std::string& yaml, const std::string& source);

// The config as JSON (stored in checkpoints) and back. Errors name `source`.
std::string gpt_config_to_json(const GptConfig& config);
GptConfig gpt_config_from_json(const std::string& json, const std::string& source);

// Where and how the network runs. Not part of the checkpoint.
//
// Thread policy. `threads` is process-wide: creating or loading a model sets torch's intra-op
// threads (OpenMP, oneDNN, pthreadpool) and OpenBLAS's own pool to it, and torch's inter-op
// pool to 1 (agent/gpt_model.cpp has the details). Parallel runs are worker processes (`-j N`),
// each with its own model, so the total is threads x N, which must not exceed the cores: the
// closed loop and `bevsim run/regress` use 1 thread per worker and `-j` up to the core count;
// training (`bevsim train --threads T`) runs one process. With 1 thread no library starts a
// worker that spin-waits (no sched_yield, no OMP_WAIT_POLICY needed).
struct GptRuntime {
  std::string device = "cpu";  // "cpu", "cuda" or "cuda:N"
  int threads = 1;             // torch intra-op and BLAS threads (process-wide); 0 leaves the
                               // libraries' defaults (one per core)
};

// One training sequence of T steps (1 <= T <= K; every sample of a batch has the same T).
struct GptSample {
  std::vector<float> bev;        // (T, C, H, W) in [0,1]: the input of t = 1..T, BEV_t and, with
                                 // C = GptConfig::input_channels() = 4, the route channel
  std::vector<float> motion;     // (T, 4): dx, dy, dyaw, speed: ego motion over [t, t+dt], in the
                                 // ego frame of t (m, m, rad, m/s). Never the 4 s future.
  std::vector<float> waypoints;  // (T, 40, 2): ego future at t+0.1..t+4.0 s, ego frame of t (m)
  std::vector<float> next_bev;   // (T, 3, H, W): BEV_{t+1}
  std::vector<float> next_env;   // (T, 1, H, W): env channel (road) of BEV_{t+1} at the pose of t+1

  int steps() const { return static_cast<int>(motion.size() / kGptMotionDim); }
};

// The model's outputs for a sequence of T steps.
struct GptOutputs {
  int steps = 0;
  std::vector<float> waypoints;  // (T, 40, 2): decision at s_t, ego frame of t (m)
  std::vector<float> next_dyn;   // (T, 2, H, W) in [0,1]: predicted dyn of BEV_{t+1}, from a_t
};

// The network plus a KV cache for closed-loop decisions. Move-only.
class GptModel {
 public:
  // Fresh weights from `config.seed` (this seeds torch's global generator). Sets torch's thread
  // count from `runtime`. Throws bevsim::Error for an invalid config or device.
  static GptModel create(const GptConfig& config, const GptRuntime& runtime = {});
  // Weights and config from a checkpoint written by GptTrainer::save. With `expected`, the
  // checkpoint's architecture must match it. A missing, corrupt or mismatched file throws
  // bevsim::Error naming the file and the reason.
  static GptModel load(const std::string& path, const GptRuntime& runtime = {},
                       const GptConfig* expected = nullptr);

  GptModel(GptModel&&) noexcept;
  GptModel& operator=(GptModel&&) noexcept;
  ~GptModel();

  const GptConfig& config() const;
  std::int64_t parameter_count() const;
  // fnv1a_hex of the checkpoint file it was loaded from (what file_hash(path) gives); empty for
  // a created model.
  const std::string& file_hash() const;

  // Forgets the context: the next `decide` is step 1 of a new episode.
  void reset();
  // Steps currently held by the KV cache (<= K).
  int cached_steps() const;

  // One closed-loop decision at step t. `bev` is the input of t, (C, H, W) in [0,1] with
  // C = config().input_channels() (BEV_t, then the route channel); `last_motion` is the
  // motion a_{t-1} (4 floats, see GptSample::motion) executed since the previous decision, and
  // must be null exactly at the first step after reset(). Appends a_{t-1} then s_t to the cached
  // context and returns the decision head at s_t: 40 waypoints (x, y), ego frame of t, in m.
  // Costs one step of the network, whatever the context length.
  std::array<float, 2 * kGptWaypoints> decide(const float* bev, const float* last_motion);

  // The full (uncached) forward pass over one sequence of `steps` >= 1 steps, with the
  // sliding-window mask when steps > K. `bev` is (steps, C, H, W), `motion` (steps, 4). Used for
  // open-loop evaluation and BEV prediction; decision t equals what `decide` returns at step t.
  GptOutputs forward(const float* bev, const float* motion, int steps) const;

 private:
  struct Impl;
  explicit GptModel(std::unique_ptr<Impl> impl);
  static GptModel create_network(const GptConfig& config, const GptRuntime& runtime,
                                 bool random_init);
  std::unique_ptr<Impl> impl_;
  friend class GptTrainer;
};

// The two terms of the pre-training loss of one batch. `decision_mse` is in model units
// (waypoints / waypoint_scale_m); `prediction_mse` is MSE(env_gt + dyn_pred, bev_gt) over the
// three channels; total = sin(alpha) * decision_mse + cos(alpha) * 100 * prediction_mse.
struct GptLosses {
  double decision_mse = 0.0;
  double prediction_mse = 0.0;
  double total = 0.0;
};

// Pre-training: the model, its AdamW optimizer, the step counter and the torch RNG, all of which
// a checkpoint saves and `resume` restores, so that a resumed run continues bit-exactly (on one
// thread). Move-only.
class GptTrainer {
 public:
  explicit GptTrainer(const GptConfig& config, const GptRuntime& runtime = {});
  // Restores a checkpoint written by `save`. The checkpoint's architecture must match `config`;
  // the training fields (lr, warm-up, ...) are taken from `config`.
  static GptTrainer resume(const std::string& path, const GptConfig& config,
                           const GptRuntime& runtime = {});
  // Starts training from the weights of a model file (a checkpoint or a weights-only export):
  // a fresh optimizer at step 0, the training fields (lr, warm-up, alpha, ...) from `config`,
  // whose architecture must match the file's (bevsim::Error naming the field otherwise).
  static GptTrainer from_weights(const std::string& path, const GptConfig& config,
                                 const GptRuntime& runtime = {});

  GptTrainer(GptTrainer&&) noexcept;
  GptTrainer& operator=(GptTrainer&&) noexcept;
  ~GptTrainer();

  // One optimizer step on a batch (dropout on). Throws bevsim::Error for a malformed batch
  // (naming the sample and field) or a non-finite loss (the step is then not applied).
  GptLosses train_step(const std::vector<GptSample>& batch);
  // The loss of a batch without training (dropout off, no gradient).
  GptLosses evaluate(const std::vector<GptSample>& batch);

  // Writes the checkpoint atomically: magic and format version, config, step, weights, optimizer
  // state and torch RNG state, then a checksum. Without the training state it is a weights-only
  // export (a third of the size): GptModel::load reads it, GptTrainer::resume refuses it.
  void save(const std::string& path, bool with_training_state = true) const;

  std::int64_t step() const;     // optimizer steps taken
  double learning_rate() const;  // the lr the next step will use
  // The model being trained. decide() and forward() on it run in eval mode; call reset() before
  // deciding with new weights, since the KV cache holds keys made by the old ones.
  GptModel& model();
  const GptConfig& config() const;

 private:
  struct Impl;
  explicit GptTrainer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Throws bevsim::Error naming the sample and field when a batch does not fit `config`: wrong
// sizes, differing step counts, T outside [1, K], or non-finite values.
void validate_gpt_batch(const GptConfig& config, const std::vector<GptSample>& batch);

}  // namespace bevsim::agent
