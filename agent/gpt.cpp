// The BEVGPT network, its KV-cached decisions, the pre-training step and checkpoints. This is the
// only translation unit that includes libtorch for the model (each costs ~30 s to compile).
//
// Shapes use B (batch), T (steps), N = 2T (tokens), C (n_embd), h (heads), d (head_dim),
// H = W (bev_size). Tokens are interleaved s_1, a_1, s_2, a_2, ... and a token's "step" is the t
// of its pair; attention masks and relative positions are computed from those steps alone.
#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "agent/gpt.hpp"
#include "sim/error.hpp"
#include "sim/io.hpp"

namespace bevsim::agent {
namespace {

namespace nn = torch::nn;

// c10::Error carries a long backtrace; users get the one-line reason.
[[noreturn]] void rethrow_torch(const std::string& where, const c10::Error& e) {
  std::string why = e.what_without_backtrace();
  if (const auto nl = why.find('\n'); nl != std::string::npos) why.resize(nl);
  throw Error(where + ": " + why);
}

torch::Device parse_device(const std::string& name) {
  c10::optional<torch::Device> device;
  try {
    device = torch::Device(name);
  } catch (const c10::Error&) {
    throw Error("device: '" + name + "' is not a device (expected cpu, cuda or cuda:N)");
  }
  if (!device->is_cpu() && !device->is_cuda())
    throw Error("device: '" + name + "' is not supported (expected cpu, cuda or cuda:N)");
  if (device->is_cuda() && !torch::cuda::is_available())
    throw Error("device: '" + name + "' requested but this libtorch has no usable CUDA device");
  return *device;
}

// ---------------------------------------------------------------------------------------------
// Attention context: which keys each query sees and at what step distance.

struct AttentionContext {
  torch::Tensor hidden;    // (Nq, Nk) bool: true where the key is masked out
  torch::Tensor distance;  // (Nq, Nk) int64 in [0, K): step(query) - step(key), clamped
};

// The queries are the last `n_query` of the keys `key_steps` (cached tokens, then new ones), in
// sequence order. A key is visible iff it is not later in the sequence and less than K steps
// older: the causal mask, banded to the window. Built on the CPU: it is at most (2, 2K+2) in a
// decision and (2K, 2K) in training.
AttentionContext make_context(const std::vector<std::int64_t>& key_steps, std::int64_t n_query,
                              std::int64_t K, const torch::Device& device) {
  const auto n_key = static_cast<std::int64_t>(key_steps.size());
  const std::int64_t first_query = n_key - n_query;
  auto hidden = torch::empty({n_query, n_key}, torch::kBool);
  auto distance = torch::empty({n_query, n_key}, torch::kLong);
  auto h = hidden.accessor<bool, 2>();
  auto d = distance.accessor<std::int64_t, 2>();
  for (std::int64_t i = 0; i < n_query; ++i) {
    const std::int64_t qi = first_query + i;
    for (std::int64_t j = 0; j < n_key; ++j) {
      const std::int64_t delta = key_steps[qi] - key_steps[j];
      h[i][j] = !(j <= qi && delta >= 0 && delta < K);
      d[i][j] = std::min(std::max<std::int64_t>(delta, 0), K - 1);
    }
  }
  return {hidden.to(device), distance.to(device)};
}

// Steps of the tokens s_1, a_1, ..., s_T, a_T: 0, 0, 1, 1, ..., T-1, T-1.
std::vector<std::int64_t> interleaved_steps(std::int64_t T) {
  std::vector<std::int64_t> steps(2 * T);
  for (std::int64_t i = 0; i < 2 * T; ++i) steps[i] = i / 2;
  return steps;
}

// Keys and values of the tokens already seen, one per layer: (1, h, Nc, d).
struct KvCache {
  torch::Tensor k, v;
};

// ---------------------------------------------------------------------------------------------
// Layers.

// Causal self-attention with a learned relative timestep embedding (Shaw et al. 2018).
class SelfAttentionImpl : public nn::Module {
 public:
  explicit SelfAttentionImpl(const GptConfig& c)
      : n_head_(c.n_head),
        head_dim_(c.n_embd / c.n_head),
        scale_(1.0 / std::sqrt(static_cast<double>(c.n_embd / c.n_head))),
        qkv_(register_module("qkv", nn::Linear(c.n_embd, 3 * c.n_embd))),
        proj_(register_module("proj", nn::Linear(c.n_embd, c.n_embd))),
        attn_drop_(register_module("attn_drop", nn::Dropout(c.dropout))),
        resid_drop_(register_module("resid_drop", nn::Dropout(c.dropout))) {
    rel_ = register_parameter("rel", torch::randn({n_head_, c.context_steps, head_dim_}) * 0.02);
  }

  // x: (B, Nq, C), the new tokens. With a cache, their keys and values are appended to it and
  // they attend over cache + themselves; without one, over themselves only. Returns (B, Nq, C).
  torch::Tensor forward(const torch::Tensor& x, const AttentionContext& ctx, KvCache* cache) {
    const auto B = x.size(0), Nq = x.size(1), C = x.size(2);
    // 1. q, k, v: (B, h, Nq, d)
    auto qkv = qkv_(x).view({B, Nq, 3, n_head_, head_dim_}).permute({2, 0, 3, 1, 4});
    torch::Tensor q = qkv[0], k = qkv[1], v = qkv[2];
    // 2. the cached context: k, v become (B, h, Nk, d)
    if (cache) {
      if (cache->k.defined()) {
        k = torch::cat({cache->k, k}, 2);
        v = torch::cat({cache->v, v}, 2);
      }
      cache->k = k;
      cache->v = v;
    }
    const auto Nk = k.size(2);
    // 3. logits = q.(k + R[step distance]): the relative term is q.R for every distance, (B, h,
    //    Nq, K), then picked per key.
    auto content = torch::matmul(q, k.transpose(-2, -1));
    auto rel_all = torch::matmul(q, rel_.transpose(-2, -1));
    auto rel = rel_all.gather(3, ctx.distance.expand({B, n_head_, Nq, Nk}));
    auto att =
        ((content + rel) * scale_).masked_fill(ctx.hidden, -std::numeric_limits<float>::infinity());
    // 4. weights and output: (B, Nq, C)
    att = attn_drop_(torch::softmax(att, -1));
    auto y = torch::matmul(att, v).transpose(1, 2).reshape({B, Nq, C});
    return resid_drop_(proj_(y));
  }

 private:
  std::int64_t n_head_, head_dim_;
  double scale_;
  nn::Linear qkv_, proj_;
  nn::Dropout attn_drop_, resid_drop_;
  torch::Tensor rel_;  // (h, K, d): R[delta] for step distances 0..K-1
};
TORCH_MODULE(SelfAttention);

// A pre-norm transformer block: x + attn(ln(x)), then x + mlp(ln(x)) with ReLU.
class BlockImpl : public nn::Module {
 public:
  explicit BlockImpl(const GptConfig& c)
      : ln1_(register_module("ln1", nn::LayerNorm(nn::LayerNormOptions({c.n_embd})))),
        attn_(register_module("attn", SelfAttention(c))),
        ln2_(register_module("ln2", nn::LayerNorm(nn::LayerNormOptions({c.n_embd})))),
        fc1_(register_module("fc1", nn::Linear(c.n_embd, c.mlp_hidden))),
        fc2_(register_module("fc2", nn::Linear(c.mlp_hidden, c.n_embd))),
        drop_(register_module("drop", nn::Dropout(c.dropout))) {}

  torch::Tensor forward(torch::Tensor x, const AttentionContext& ctx, KvCache* cache) {
    x = x + attn_->forward(ln1_(x), ctx, cache);
    return x + drop_(fc2_(torch::relu(fc1_(ln2_(x)))));
  }

 private:
  nn::LayerNorm ln1_;
  SelfAttention attn_;
  nn::LayerNorm ln2_;
  nn::Linear fc1_, fc2_;
  nn::Dropout drop_;
};
TORCH_MODULE(Block);

// The whole network: BEV encoder, motion embedding, transformer, decision and prediction heads.
class BevGptImpl : public nn::Module {
 public:
  explicit BevGptImpl(const GptConfig& c) : config_(c) {
    const auto& ch = c.cnn_channels;
    const std::int64_t grid = c.bev_size / (c.patch << (ch.size() - 1));  // encoder output side
    const std::int64_t flat = ch.back() * grid * grid;

    // BEV encoder: (N, 3, H, W) -> (N, C). The patch stem keeps the first, widest activation
    // small (224 -> 56 at patch 4), which is most of the CPU cost.
    nn::Sequential enc;
    enc->push_back(nn::Conv2d(nn::Conv2dOptions(kGptBevChannels, ch[0], c.patch).stride(c.patch)));
    enc->push_back(nn::ReLU());
    for (std::size_t i = 1; i < ch.size(); ++i) {
      enc->push_back(nn::Conv2d(nn::Conv2dOptions(ch[i - 1], ch[i], 4).stride(2).padding(1)));
      enc->push_back(nn::ReLU());
    }
    enc->push_back(nn::Flatten());
    enc->push_back(nn::Linear(flat, c.n_embd));
    encoder_ = register_module("encoder", enc);

    // Motion embedding: (N, 4) normalized -> (N, C).
    motion_embed_ =
        register_module("motion_embed", nn::Sequential(nn::Linear(kGptMotionDim, c.n_embd),
                                                       nn::ReLU(), nn::Linear(c.n_embd, c.n_embd)));
    std::vector<float> inv(4);
    for (int i = 0; i < 4; ++i) inv[i] = static_cast<float>(1.0 / c.motion_scale[i]);
    motion_inv_scale_ = register_buffer("motion_inv_scale", torch::tensor(inv));

    emb_drop_ = register_module("emb_drop", nn::Dropout(c.dropout));
    for (int i = 0; i < c.n_layer; ++i)
      blocks_.push_back(register_module("block" + std::to_string(i), Block(c)));
    ln_f_ = register_module("ln_f", nn::LayerNorm(nn::LayerNormOptions({c.n_embd})));

    // Decision head on s_t: (N, C) -> (N, 80), waypoints / waypoint_scale_m.
    decision_head_ =
        register_module("decision_head", nn::Sequential(nn::Linear(c.n_embd, c.n_embd), nn::ReLU(),
                                                        nn::Linear(c.n_embd, 2 * kGptWaypoints)));

    // Prediction head on a_t: (N, C) -> (N, 2, H, W) in [0,1], the encoder mirrored with
    // transposed convolutions.
    nn::Sequential dec;
    dec->push_back(nn::Linear(c.n_embd, flat));
    dec->push_back(nn::ReLU());
    dec->push_back(nn::Unflatten(nn::UnflattenOptions(1, {ch.back(), grid, grid})));
    for (std::size_t i = ch.size() - 1; i >= 1; --i) {
      dec->push_back(nn::ConvTranspose2d(
          nn::ConvTranspose2dOptions(ch[i], ch[i - 1], 4).stride(2).padding(1)));
      dec->push_back(nn::ReLU());
    }
    dec->push_back(nn::ConvTranspose2d(
        nn::ConvTranspose2dOptions(ch[0], kGptDynChannels, c.patch).stride(c.patch)));
    dec->push_back(nn::Sigmoid());
    dyn_decoder_ = register_module("dyn_decoder", dec);

    // GPT-2 style init, N(0, 0.02), for the transformer blocks and the decision head. The
    // embedders and the decoder get He init instead, so that s_t and a_t tokens start at unit
    // scale and the decoder's output depends on its input from the start: with N(0, 0.02) the
    // motion tokens are ~100x smaller than the BEV tokens, every a_t looks alike, and the
    // decoder settles on the mean image (a plateau it takes thousands of steps to leave).
    torch::NoGradGuard no_grad;
    for (auto& m : modules(/*include_self=*/false)) {
      if (auto* linear = m->as<nn::Linear>()) {
        linear->weight.normal_(0.0, 0.02);
        linear->bias.zero_();
      }
    }
    auto he = [](torch::Tensor& weight, torch::Tensor& bias) {
      nn::init::kaiming_normal_(weight, 0.0, torch::kFanIn, torch::kReLU);
      bias.zero_();
    };
    for (auto* seq : {&encoder_, &motion_embed_, &dyn_decoder_}) {
      for (auto& m : (*seq)->modules(/*include_self=*/false)) {
        if (auto* linear = m->as<nn::Linear>()) he(linear->weight, linear->bias);
        if (auto* conv = m->as<nn::Conv2d>()) he(conv->weight, conv->bias);
        if (auto* deconv = m->as<nn::ConvTranspose2d>()) he(deconv->weight, deconv->bias);
      }
    }
    // The dyn channels are mostly empty, so the decoder starts at a prior of 0.05 rather than
    // 0.5 (as RetinaNet does for rare classes). From 0.5, the first steps drive every pixel far
    // into the sigmoid's flat tail, and Adam's second moment, still full of those early
    // gradients, then keeps the steps tiny for ~1000 steps.
    auto* last = dyn_decoder_->ptr(dyn_decoder_->size() - 2)->as<nn::ConvTranspose2d>();
    last->bias.fill_(std::log(0.05 / 0.95));
  }

  // (N, 3, H, W) -> (N, C)
  torch::Tensor encode_bev(const torch::Tensor& bev) { return encoder_->forward(bev); }
  // (N, 4) in SI units -> (N, C)
  torch::Tensor embed_motion(const torch::Tensor& motion) {
    return motion_embed_->forward(motion * motion_inv_scale_);
  }
  // (B, Nq, C) new tokens -> (B, Nq, C) final hidden states (after ln_f).
  torch::Tensor transformer(torch::Tensor x, const AttentionContext& ctx,
                            std::vector<KvCache>* caches) {
    x = emb_drop_(x);
    for (std::size_t i = 0; i < blocks_.size(); ++i)
      x = blocks_[i]->forward(x, ctx, caches ? &(*caches)[i] : nullptr);
    return ln_f_(x);
  }
  // (..., C) -> (..., 80) in model units
  // (N, C) and the ego speed at the decision (N,) in m/s -> (N, 80) in model units: the head's
  // output, plus with cv_prior the constant-velocity waypoints (speed * t, 0).
  torch::Tensor decide_head(const torch::Tensor& h, const torch::Tensor& speed) {
    auto out = decision_head_->forward(h);
    if (!config_.cv_prior) return out;
    auto t = torch::arange(1, kGptWaypoints + 1, h.options()) * 0.1;                      // (40,)
    auto x = speed.unsqueeze(1) * t.unsqueeze(0) / config_.waypoint_scale_m;            // (N, 40)
    auto prior = torch::stack({x, torch::zeros_like(x)}, 2).view({h.size(0), 2 * kGptWaypoints});
    return out + prior;
  }
  // (N, C) -> (N, 2, H, W)
  torch::Tensor predict_dyn(const torch::Tensor& h) { return dyn_decoder_->forward(h); }

  struct Outputs {
    torch::Tensor waypoints;  // (B, T, 40, 2) in model units
    torch::Tensor next_dyn;   // (B, T, 2, H, W)
  };
  // The full pass: bev (B, T, 3, H, W), motion (B, T, 4).
  Outputs forward(const torch::Tensor& bev, const torch::Tensor& motion) {
    const std::int64_t B = bev.size(0), T = bev.size(1), C = config_.n_embd, H = config_.bev_size;
    // 1. tokens, interleaved: (B, 2T, C)
    auto s = encode_bev(bev.flatten(0, 1)).view({B, T, C});
    auto a = embed_motion(motion.flatten(0, 1)).view({B, T, C});
    auto x = torch::stack({s, a}, 2).view({B, 2 * T, C});
    // 2. transformer under the (windowed) causal mask
    const auto ctx = make_context(interleaved_steps(T), 2 * T, config_.context_steps, bev.device());
    auto h = transformer(x, ctx, nullptr).view({B, T, 2, C});
    // 3. heads: decisions on s_t, predictions on a_t
    // The speed known at s_t is the one in a_{t-1} (none at the first step).
    auto speed = torch::cat({torch::zeros({B, 1}, motion.options()), motion.select(2, 3).slice(1, 0, T - 1)}, 1);
    auto waypoints = decide_head(h.select(2, 0).reshape({B * T, C}), speed.reshape({B * T})).view({B, T, kGptWaypoints, 2});
    auto dyn = predict_dyn(h.select(2, 1).reshape({B * T, C})).view({B, T, kGptDynChannels, H, H});
    return {waypoints, dyn};
  }

 private:
  GptConfig config_;
  nn::Sequential encoder_{nullptr}, motion_embed_{nullptr}, decision_head_{nullptr},
      dyn_decoder_{nullptr};
  torch::Tensor motion_inv_scale_;
  nn::Dropout emb_drop_{nullptr};
  std::vector<Block> blocks_;
  nn::LayerNorm ln_f_{nullptr};
};
TORCH_MODULE(BevGpt);

void check_finite(const float* data, std::size_t n, const std::string& what) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i]))
      throw Error(what + ": non-finite value at index " + std::to_string(i));
}

// ---------------------------------------------------------------------------------------------
// Checkpoint file:
//   8 bytes  magic "BEVGPTCK"
//   u32      format version
//   u64 + n  config as JSON
//   i64      optimizer step
//   u64 + n  torch archive: param_names, params, [optimizer], rng_cpu, [rng_cuda]
//   16 bytes FNV-1a 64 (hex) of everything before it
// Integers are little-endian (the only byte order bevsim runs on).

constexpr char kMagic[8] = {'B', 'E', 'V', 'G', 'P', 'T', 'C', 'K'};
constexpr std::uint32_t kFormatVersion = 1;

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

struct CheckpointFile {
  GptConfig config;
  std::int64_t step = 0;
  std::string payload;  // the torch archive
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  template <typename T>
  T get(const char* what) {
    T value;
    std::memcpy(&value, take(sizeof(T), what), sizeof(T));
    return value;
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint64_t>(what);
    const char* p = take(n, what);
    return std::string(p, n);
  }
  const char* take(std::uint64_t n, const char* what) {
    if (n > bytes_.size() - pos_)
      throw Error(path_ + ": truncated checkpoint (file ends inside the " + what + ")");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::size_t pos() const { return pos_; }

 private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

CheckpointFile read_checkpoint_file(const std::string& path) {
  const std::string bytes = read_file(path);
  Reader r(bytes, path);
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error(path + ": not a bevsim GPT checkpoint (bad magic number)");
  r.take(sizeof(kMagic), "magic number");
  const auto version = r.get<std::uint32_t>("format version");
  if (version != kFormatVersion)
    throw Error(path + ": checkpoint format version " + std::to_string(version) +
                " is not supported (this build reads version " + std::to_string(kFormatVersion) +
                ")");
  CheckpointFile file;
  const std::string config_json = r.get_string("config");
  file.step = r.get<std::int64_t>("step");
  file.payload = r.get_string("weights");
  const std::size_t body = r.pos();
  const std::string stored_hash(r.take(16, "checksum"), 16);
  if (r.pos() != bytes.size()) throw Error(path + ": corrupt checkpoint (trailing bytes)");
  if (fnv1a_hex(bytes.substr(0, body)) != stored_hash)
    throw Error(path + ": corrupt checkpoint (checksum mismatch)");
  file.config = gpt_config_from_json(config_json, path);
  if (file.step < 0) throw Error(path + ": corrupt checkpoint (negative step)");
  return file;
}

void write_checkpoint_file(const std::string& path, const GptConfig& config, std::int64_t step,
                           const std::string& payload) {
  std::string out(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, kFormatVersion);
  const std::string json = gpt_config_to_json(config);
  put<std::uint64_t>(out, json.size());
  out += json;
  put<std::int64_t>(out, step);
  put<std::uint64_t>(out, payload.size());
  out += payload;
  out += fnv1a_hex(out);
  write_file_atomic(path, out);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// GptModel

struct GptModel::Impl {
  GptConfig config;
  torch::Device device{torch::kCPU};
  BevGpt net{nullptr};

  // KV cache of the episode: one entry per layer, the steps of the cached tokens in sequence
  // order, and the step the next decision is at.
  std::vector<KvCache> cache;
  std::vector<std::int64_t> cached_steps;
  std::int64_t next_step = 0;

  void reset() {
    cache.assign(config.n_layer, KvCache{});
    cached_steps.clear();
    next_step = 0;
  }

  // Every parameter and buffer by its dotted name, in registration order: the checkpoint's
  // flat weight list, which loading checks name by name and shape by shape.
  std::vector<std::pair<std::string, torch::Tensor>> named_state() {
    std::vector<std::pair<std::string, torch::Tensor>> out;
    for (const auto& p : net->named_parameters()) out.emplace_back(p.key(), p.value());
    for (const auto& b : net->named_buffers()) out.emplace_back(b.key(), b.value());
    return out;
  }

  void write_weights(torch::serialize::OutputArchive& archive) {
    c10::List<std::string> names;
    std::vector<torch::Tensor> tensors;
    for (auto& [name, tensor] : named_state()) {
      names.push_back(name);
      tensors.push_back(tensor.detach().to(torch::kCPU));
    }
    archive.write("param_names", c10::IValue(names));
    archive.write("params", c10::IValue(tensors));
  }

  void read_weights(torch::serialize::InputArchive& archive, const std::string& path) {
    c10::IValue names_iv, tensors_iv;
    archive.read("param_names", names_iv);
    archive.read("params", tensors_iv);
    if (!names_iv.isList() || !tensors_iv.isTensorList())
      throw Error(path + ": corrupt checkpoint (weights are not a tensor list)");
    const auto names = names_iv.toList();
    const auto tensors = tensors_iv.toTensorVector();
    auto state = named_state();
    if (names.size() != state.size() || tensors.size() != state.size())
      throw Error(path + ": checkpoint holds " + std::to_string(tensors.size()) +
                  " tensors, the model has " + std::to_string(state.size()));
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < state.size(); ++i) {
      const std::string name = names.get(i).toStringRef();
      auto& [expected_name, target] = state[i];
      if (name != expected_name)
        throw Error(path + ": checkpoint tensor " + std::to_string(i) + " is '" + name +
                    "', the model expects '" + expected_name + "'");
      if (tensors[i].sizes() != target.sizes() || tensors[i].scalar_type() != target.scalar_type())
        throw Error(path + ": checkpoint tensor '" + name + "' has the wrong shape or type");
      target.copy_(tensors[i]);
    }
  }
};

GptModel::GptModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GptModel::GptModel(GptModel&&) noexcept = default;
GptModel& GptModel::operator=(GptModel&&) noexcept = default;
GptModel::~GptModel() = default;

GptModel GptModel::create(const GptConfig& config, const GptRuntime& runtime) {
  config.validate();
  if (runtime.threads < 0) throw Error("threads: must be >= 0");
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->device = parse_device(runtime.device);
  if (runtime.threads > 0) torch::set_num_threads(runtime.threads);
  try {
    torch::manual_seed(config.seed);
    impl->net = BevGpt(config);
    impl->net->to(impl->device);
  } catch (const c10::Error& e) {
    rethrow_torch("gpt create", e);
  }
  impl->reset();
  return GptModel(std::move(impl));
}

GptModel GptModel::load(const std::string& path, const GptRuntime& runtime,
                        const GptConfig* expected) {
  CheckpointFile file = read_checkpoint_file(path);
  if (expected) {
    if (auto diff = file.config.architecture_mismatch(*expected))
      throw Error(path + ": checkpoint config does not match the expected model: " + *diff +
                  " (checkpoint vs expected)");
  }
  GptModel model = create(file.config, runtime);
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.payload.data(), file.payload.size());
    model.impl_->read_weights(archive, path);
  } catch (const c10::Error& e) {
    rethrow_torch(path + ": corrupt checkpoint", e);
  }
  return model;
}

const GptConfig& GptModel::config() const { return impl_->config; }

std::int64_t GptModel::parameter_count() const {
  std::int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

void GptModel::reset() { impl_->reset(); }
int GptModel::cached_steps() const {
  if (impl_->cached_steps.empty()) return 0;
  return static_cast<int>(impl_->cached_steps.back() - impl_->cached_steps.front() + 1);
}

std::array<float, 2 * kGptWaypoints> GptModel::decide(const float* bev, const float* last_motion) {
  Impl& m = *impl_;
  const GptConfig& c = m.config;
  const std::int64_t t = m.next_step;
  if (!bev) throw Error("gpt decide: bev is null");
  if (t == 0 && last_motion)
    throw Error("gpt decide: last_motion must be null at the first step after reset()");
  if (t > 0 && !last_motion)
    throw Error("gpt decide: last_motion is null at step " + std::to_string(t + 1) +
                "; the model needs the motion executed since the previous decision");
  check_finite(bev, c.bev_floats(), "gpt decide: bev");
  if (last_motion) check_finite(last_motion, kGptMotionDim, "gpt decide: last_motion");

  std::array<float, 2 * kGptWaypoints> out{};
  try {
    c10::InferenceMode inference;
    m.net->eval();
    const auto H = c.bev_size;
    const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
    // 1. the new tokens: a_{t-1} (if any), then s_t: (1, Nq, C)
    auto bev_t = torch::from_blob(const_cast<float*>(bev), {1, kGptBevChannels, H, H}, opts);
    auto s = m.net->encode_bev(bev_t.to(m.device));
    torch::Tensor x;
    std::vector<std::int64_t> key_steps = m.cached_steps;
    if (last_motion) {
      auto motion = torch::from_blob(const_cast<float*>(last_motion), {1, kGptMotionDim}, opts);
      auto a = m.net->embed_motion(motion.to(m.device));
      x = torch::stack({a, s}, 1);
      key_steps.push_back(t - 1);
    } else {
      x = s.unsqueeze(1);
    }
    key_steps.push_back(t);
    // 2. one pass over the new tokens, attending over the cache
    const auto ctx = make_context(key_steps, x.size(1), c.context_steps, m.device);
    auto h = m.net->transformer(x, ctx, &m.cache);
    auto speed = torch::full({1}, last_motion ? last_motion[3] : 0.0f, opts).to(m.device);
    auto waypoints = m.net->decide_head(h.select(1, x.size(1) - 1), speed) * c.waypoint_scale_m;
    auto cpu = waypoints.to(torch::kCPU).contiguous();
    std::memcpy(out.data(), cpu.data_ptr<float>(), sizeof(float) * out.size());
    // 3. slide the window: tokens of step t-K+1 and later are all any later query can see
    //    (a_t at step t sees steps > t-K).
    std::size_t n_drop = 0;
    while (n_drop < key_steps.size() && key_steps[n_drop] <= t - c.context_steps) ++n_drop;
    if (n_drop > 0) {
      const auto keep = static_cast<std::int64_t>(key_steps.size() - n_drop);
      for (auto& layer : m.cache) {
        layer.k = layer.k.narrow(2, static_cast<std::int64_t>(n_drop), keep);
        layer.v = layer.v.narrow(2, static_cast<std::int64_t>(n_drop), keep);
      }
      key_steps.erase(key_steps.begin(), key_steps.begin() + static_cast<std::ptrdiff_t>(n_drop));
    }
    m.cached_steps = std::move(key_steps);
    m.next_step = t + 1;
  } catch (const c10::Error& e) {
    m.reset();  // the cache may hold a half-appended step
    rethrow_torch("gpt decide", e);
  }
  check_finite(out.data(), out.size(), "gpt decide: output waypoints");
  return out;
}

GptOutputs GptModel::forward(const float* bev, const float* motion, int steps) const {
  const Impl& m = *impl_;
  const GptConfig& c = m.config;
  if (!bev || !motion) throw Error("gpt forward: bev and motion must not be null");
  if (steps < 1) throw Error("gpt forward: steps must be >= 1");
  check_finite(bev, c.bev_floats() * steps, "gpt forward: bev");
  check_finite(motion, static_cast<std::size_t>(kGptMotionDim) * steps, "gpt forward: motion");
  GptOutputs result;
  result.steps = steps;
  try {
    c10::InferenceMode inference;
    BevGpt net = m.net;  // the holder shares the module; eval() is the only state it changes
    net->eval();
    const auto H = c.bev_size;
    const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
    auto bev_t = torch::from_blob(const_cast<float*>(bev), {1, steps, kGptBevChannels, H, H}, opts);
    auto motion_t = torch::from_blob(const_cast<float*>(motion), {1, steps, kGptMotionDim}, opts);
    auto out = net->forward(bev_t.to(m.device), motion_t.to(m.device));
    auto wp = (out.waypoints * c.waypoint_scale_m).to(torch::kCPU).contiguous();
    auto dyn = out.next_dyn.to(torch::kCPU).contiguous();
    result.waypoints.assign(wp.data_ptr<float>(), wp.data_ptr<float>() + wp.numel());
    result.next_dyn.assign(dyn.data_ptr<float>(), dyn.data_ptr<float>() + dyn.numel());
  } catch (const c10::Error& e) {
    rethrow_torch("gpt forward", e);
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Training

void validate_gpt_batch(const GptConfig& config, const std::vector<GptSample>& batch) {
  if (batch.empty()) throw Error("gpt batch: empty");
  const int T = batch[0].steps();
  if (T < 1 || T > config.context_steps)
    throw Error("gpt batch: sample 0: motion: " + std::to_string(T) +
                " steps, expected 1 to context_steps = " + std::to_string(config.context_steps));
  const std::size_t bev = config.bev_floats() * T;
  const std::size_t env = static_cast<std::size_t>(config.bev_size) * config.bev_size * T;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const GptSample& s = batch[i];
    const std::string where = "gpt batch: sample " + std::to_string(i) + ": ";
    auto check = [&](const std::vector<float>& v, std::size_t n, const char* field) {
      if (v.size() != n)
        throw Error(where + field + ": " + std::to_string(v.size()) + " floats, expected " +
                    std::to_string(n) + " for " + std::to_string(T) + " steps");
      check_finite(v.data(), v.size(), where + field);
    };
    check(s.motion, static_cast<std::size_t>(kGptMotionDim) * T, "motion");
    check(s.bev, bev, "bev");
    check(s.waypoints, static_cast<std::size_t>(2 * kGptWaypoints) * T, "waypoints");
    check(s.next_bev, bev, "next_bev");
    check(s.next_env, env, "next_env");
  }
}

namespace {

// One field of every sample stacked into a (B, T, shape...) tensor on `device`.
torch::Tensor stack_field(const std::vector<GptSample>& batch, std::vector<float> GptSample::*field,
                          std::vector<std::int64_t> shape, const torch::Device& device) {
  shape.insert(shape.begin(), static_cast<std::int64_t>(batch.size()));
  auto out = torch::empty(shape, torch::kFloat32);
  float* dst = out.data_ptr<float>();
  for (const auto& sample : batch) {
    const auto& v = sample.*field;
    std::memcpy(dst, v.data(), v.size() * sizeof(float));
    dst += v.size();
  }
  return out.to(device);
}

}  // namespace

struct GptTrainer::Impl {
  GptModel model;
  GptRuntime runtime;
  std::unique_ptr<torch::optim::AdamW> optimizer;
  std::int64_t step = 0;

  explicit Impl(GptModel m) : model(std::move(m)) {}

  const GptConfig& config() const { return model.config(); }
  BevGpt& net() { return model.impl_->net; }

  double lr_at(std::int64_t s) const {
    const GptConfig& c = config();
    if (c.warmup_steps <= 0) return c.lr;
    return c.lr * std::min(1.0, static_cast<double>(s + 1) / c.warmup_steps);
  }

  // Weight decay on the weights of linear and conv layers only, as in minGPT: not on biases,
  // layer norms or the relative timestep tables.
  void make_optimizer() {
    const GptConfig& c = config();
    std::vector<torch::Tensor> decay, no_decay;
    for (const auto& p : net()->named_parameters()) {
      const bool is_weight =
          p.key().size() >= 6 && p.key().compare(p.key().size() - 6, 6, "weight") == 0;
      (is_weight && p.value().dim() >= 2 ? decay : no_decay).push_back(p.value());
    }
    auto options = torch::optim::AdamWOptions(c.lr)
                       .betas({c.adam_beta1, c.adam_beta2})
                       .eps(c.adam_eps)
                       .weight_decay(c.weight_decay);
    auto no_decay_options = options;
    no_decay_options.weight_decay(0.0);
    std::vector<torch::optim::OptimizerParamGroup> groups;
    groups.emplace_back(decay, std::make_unique<torch::optim::AdamWOptions>(options));
    groups.emplace_back(no_decay, std::make_unique<torch::optim::AdamWOptions>(no_decay_options));
    optimizer = std::make_unique<torch::optim::AdamW>(std::move(groups), options);
  }

  struct LossTensors {
    torch::Tensor decision, prediction, total;
  };
  LossTensors losses(const std::vector<GptSample>& batch) {
    const GptConfig& c = config();
    const auto& device = model.impl_->device;
    const auto T = static_cast<std::int64_t>(batch[0].steps());
    const std::int64_t H = c.bev_size;
    auto bev = stack_field(batch, &GptSample::bev, {T, kGptBevChannels, H, H}, device);
    auto motion = stack_field(batch, &GptSample::motion, {T, kGptMotionDim}, device);
    auto waypoints = stack_field(batch, &GptSample::waypoints, {T, kGptWaypoints, 2}, device);
    auto next_bev = stack_field(batch, &GptSample::next_bev, {T, kGptBevChannels, H, H}, device);
    auto next_env = stack_field(batch, &GptSample::next_env, {T, 1, H, H}, device);

    auto out = net()->forward(bev, motion);
    LossTensors l;
    l.decision = torch::mse_loss(out.waypoints, waypoints / c.waypoint_scale_m);
    // env + dyn: the road channel from the map at the next pose, the dynamic ones predicted.
    l.prediction = torch::mse_loss(torch::cat({next_env, out.next_dyn}, 2), next_bev);
    const double alpha = c.alpha_deg * M_PI / 180.0;
    l.total = std::sin(alpha) * l.decision + std::cos(alpha) * 100.0 * l.prediction;
    return l;
  }

  static GptLosses to_values(const LossTensors& l) {
    return {l.decision.item<double>(), l.prediction.item<double>(), l.total.item<double>()};
  }
};

GptTrainer::GptTrainer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GptTrainer::GptTrainer(GptTrainer&&) noexcept = default;
GptTrainer& GptTrainer::operator=(GptTrainer&&) noexcept = default;
GptTrainer::~GptTrainer() = default;

GptTrainer::GptTrainer(const GptConfig& config, const GptRuntime& runtime)
    : impl_(std::make_unique<Impl>(GptModel::create(config, runtime))) {
  impl_->runtime = runtime;
  impl_->make_optimizer();
}

GptTrainer GptTrainer::resume(const std::string& path, const GptConfig& config,
                              const GptRuntime& runtime) {
  config.validate();
  CheckpointFile file = read_checkpoint_file(path);
  if (auto diff = file.config.architecture_mismatch(config))
    throw Error(path + ": checkpoint config does not match the training config: " + *diff +
                " (checkpoint vs config)");
  GptTrainer trainer(config, runtime);
  Impl& impl = *trainer.impl_;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.payload.data(), file.payload.size());
    impl.model.impl_->read_weights(archive, path);
    torch::serialize::InputArchive optimizer_archive;
    if (!archive.try_read("optimizer", optimizer_archive))
      throw Error(path + ": checkpoint has no optimizer state (a weights-only export): cannot resume from it");
    impl.optimizer->load(optimizer_archive);
    // torch reads the moments onto the CPU; the step needs them beside the parameters.
    const auto& model_device = impl.model.impl_->device;
    if (!model_device.is_cpu()) {
      for (auto& entry : impl.optimizer->state()) {
        auto& st = static_cast<torch::optim::AdamWParamState&>(*entry.second);
        st.exp_avg(st.exp_avg().to(model_device));
        st.exp_avg_sq(st.exp_avg_sq().to(model_device));
        if (st.max_exp_avg_sq().defined()) st.max_exp_avg_sq(st.max_exp_avg_sq().to(model_device));
      }
    }
    torch::Tensor rng;
    if (!archive.try_read("rng_cpu", rng)) throw Error(path + ": checkpoint has no RNG state");
    {
      auto gen = at::detail::getDefaultCPUGenerator();
      std::lock_guard<std::mutex> lock(gen.mutex());
      gen.set_state(rng);
    }
    const auto& device = impl.model.impl_->device;
    torch::Tensor rng_device;
    if (device.is_cuda() && archive.try_read("rng_cuda", rng_device)) {
      auto gen = at::globalContext().defaultGenerator(device);
      std::lock_guard<std::mutex> lock(gen.mutex());
      gen.set_state(rng_device);
    }
  } catch (const c10::Error& e) {
    rethrow_torch(path + ": corrupt checkpoint", e);
  }
  impl.step = file.step;
  return trainer;
}

GptLosses GptTrainer::train_step(const std::vector<GptSample>& batch) {
  Impl& m = *impl_;
  validate_gpt_batch(m.config(), batch);
  try {
    m.net()->train();
    const double lr = m.lr_at(m.step);
    for (auto& group : m.optimizer->param_groups())
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    auto l = m.losses(batch);
    const GptLosses values = Impl::to_values(l);
    if (!std::isfinite(values.total))
      throw Error("gpt train_step: non-finite loss at step " + std::to_string(m.step) +
                  " (decision " + std::to_string(values.decision_mse) + ", prediction " +
                  std::to_string(values.prediction_mse) + ")");
    m.optimizer->zero_grad();
    l.total.backward();
    if (m.config().grad_clip_norm > 0.0)
      torch::nn::utils::clip_grad_norm_(m.net()->parameters(), m.config().grad_clip_norm);
    m.optimizer->step();
    ++m.step;
    return values;
  } catch (const c10::Error& e) {
    rethrow_torch("gpt train_step", e);
  }
}

GptLosses GptTrainer::evaluate(const std::vector<GptSample>& batch) {
  Impl& m = *impl_;
  validate_gpt_batch(m.config(), batch);
  try {
    torch::NoGradGuard no_grad;
    m.net()->eval();
    return Impl::to_values(m.losses(batch));
  } catch (const c10::Error& e) {
    rethrow_torch("gpt evaluate", e);
  }
}

void GptTrainer::save(const std::string& path, bool with_training_state) const {
  Impl& m = *impl_;
  std::string payload;
  try {
    torch::serialize::OutputArchive archive;
    m.model.impl_->write_weights(archive);
    if (!with_training_state) {
      std::ostringstream os;
      archive.save_to(os);
      write_checkpoint_file(path, m.config(), m.step, os.str());
      return;
    }
    torch::serialize::OutputArchive optimizer_archive;
    m.optimizer->save(optimizer_archive);
    archive.write("optimizer", optimizer_archive);
    {
      auto gen = at::detail::getDefaultCPUGenerator();
      std::lock_guard<std::mutex> lock(gen.mutex());
      archive.write("rng_cpu", gen.get_state());
    }
    const auto& device = m.model.impl_->device;
    if (device.is_cuda()) {
      auto gen = at::globalContext().defaultGenerator(device);
      std::lock_guard<std::mutex> lock(gen.mutex());
      archive.write("rng_cuda", gen.get_state());
    }
    std::ostringstream os;
    archive.save_to(os);
    payload = os.str();
  } catch (const c10::Error& e) {
    rethrow_torch(path + ": cannot serialize checkpoint", e);
  }
  write_checkpoint_file(path, m.config(), m.step, payload);
}

std::int64_t GptTrainer::step() const { return impl_->step; }
double GptTrainer::learning_rate() const { return impl_->lr_at(impl_->step); }
GptModel& GptTrainer::model() { return impl_->model; }
const GptConfig& GptTrainer::config() const { return impl_->config(); }

}  // namespace bevsim::agent
