// Internal to agent/: the BEVGPT network as libtorch modules, and the state behind GptModel.
// Included by the two translation units that need torch for the model, agent/gpt_model.cpp
// (decisions, checkpoints' weights) and agent/gpt_trainer.cpp (the training step), and by no
// one else: each torch include costs ~20 s of compile time.
//
// Shapes use B (batch), T (steps), N = 2T (tokens), C (n_embd), h (heads), d (head_dim),
// H = W (bev_size). Tokens are interleaved s_1, a_1, s_2, a_2, ... and a token's "step" is the t
// of its pair; attention masks and relative positions are computed from those steps alone.
#pragma once

#include <torch/torch.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "agent/gpt.hpp"
#include "sim/world/error.hpp"

namespace bevsim::agent::detail {

namespace nn = torch::nn;

// c10::Error carries a long backtrace; users get the one-line reason.
[[noreturn]] inline void rethrow_torch(const std::string& where, const c10::Error& e) {
  std::string why = e.what_without_backtrace();
  if (const auto nl = why.find('\n'); nl != std::string::npos) why.resize(nl);
  throw Error(where + ": " + why);
}

inline torch::Device parse_device(const std::string& name) {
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
inline AttentionContext make_context(const std::vector<std::int64_t>& key_steps, std::int64_t n_query,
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
inline std::vector<std::int64_t> interleaved_steps(std::int64_t T) {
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

// x W^T + b for a linear layer. A KV-cached decision feeds one or two tokens (rows), and for
// so few rows the BLAS's matrix product packs the whole weight matrix first, every call: with
// the transformer's 1.8M weights that packing was a third of a decision. A matrix-vector
// product per row reads the weights once and packs nothing. The sums are ordered differently,
// so the result moves by float rounding (about 1e-7 relative); training and the full forward
// pass (many rows) keep the matrix product.
inline torch::Tensor linear(nn::LinearImpl& layer, const torch::Tensor& x) {
  const std::int64_t k = x.size(-1);
  const std::int64_t rows = k > 0 ? x.numel() / k : 0;
  if (rows > 2 || rows == 0 || torch::GradMode::is_enabled()) return layer.forward(x);
  const torch::Tensor& w = layer.weight;  // (N, K)
  const torch::Tensor& b = layer.bias;    // (N,)
  const auto flat = x.reshape({rows, k});
  std::vector<std::int64_t> shape(x.sizes().begin(), x.sizes().end());
  shape.back() = w.size(0);
  if (rows == 1) return torch::addmv(b, w, flat[0]).view(shape);
  auto out = torch::empty({rows, w.size(0)}, x.options());
  for (std::int64_t r = 0; r < rows; ++r) {
    auto row = out[r];
    torch::addmv_out(row, b, w, flat[r]);
  }
  return out.view(shape);
}
inline torch::Tensor linear(nn::Linear& layer, const torch::Tensor& x) { return linear(*layer, x); }

// seq->forward(x), with its linear layers through linear().
inline torch::Tensor forward_sequential(nn::Sequential& seq, torch::Tensor x) {
  for (auto& module : *seq) {
    if (auto* layer = module.ptr()->as<nn::LinearImpl>())
      x = linear(*layer, x);
    else
      x = module.forward(x);
  }
  return x;
}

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
    auto qkv = linear(qkv_, x).view({B, Nq, 3, n_head_, head_dim_}).permute({2, 0, 3, 1, 4});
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
    return resid_drop_(linear(proj_, y));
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
    return x + drop_(linear(fc2_, torch::relu(linear(fc1_, ln2_(x)))));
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
  // `random_init` false leaves the weights as the layers' constructors made them, for a model
  // whose weights are loaded right after (GptModel::load): the init below costs about as much
  // as reading the checkpoint.
  explicit BevGptImpl(const GptConfig& c, bool random_init = true) : config_(c) {
    const auto& ch = c.cnn_channels;
    const std::int64_t grid = c.bev_size / (c.patch << (ch.size() - 1));  // encoder output side
    const std::int64_t flat = ch.back() * grid * grid;

    // BEV encoder: (N, 3, H, W) -> (N, C). The patch stem keeps the first, widest activation
    // small (224 -> 56 at patch 4), which is most of the CPU cost.
    nn::Sequential enc;
    enc->push_back(nn::Conv2d(nn::Conv2dOptions(c.input_channels(), ch[0], c.patch).stride(c.patch)));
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
    if (!random_init) return;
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
  torch::Tensor encode_bev(const torch::Tensor& bev) { return forward_sequential(encoder_, bev); }
  // (N, 4) in SI units -> (N, C)
  torch::Tensor embed_motion(const torch::Tensor& motion) {
    return forward_sequential(motion_embed_, motion * motion_inv_scale_);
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
    auto out = forward_sequential(decision_head_, h);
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

inline void check_finite(const float* data, std::size_t n, const std::string& what) {
  // A branch-free pass over the exponent bits first (all ones: infinite or NaN), which the
  // compiler vectorizes, then the search for the index only when something is wrong: a decision
  // checks a whole BEV (150k floats at 224 px) every tick.
  constexpr std::uint32_t kExponent = 0x7f800000u;
  std::uint32_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, data + i, sizeof bits);
    bad |= static_cast<std::uint32_t>((bits & kExponent) == kExponent);
  }
  if (bad == 0) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i]))
      throw Error(what + ": non-finite value at index " + std::to_string(i));
}

}  // namespace bevsim::agent::detail

namespace bevsim::agent {

using namespace detail;

struct GptModel::Impl {
  GptConfig config;
  std::string file_hash;  // of the checkpoint it was loaded from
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

}  // namespace bevsim::agent
