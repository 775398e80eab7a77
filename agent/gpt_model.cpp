// GptModel: creating and loading the network, KV-cached decisions and full forward passes.
#include <dlfcn.h>

#include <cstring>
#include <mutex>

#include "agent/checkpoint.hpp"
#include "agent/gpt_net.hpp"

namespace bevsim::agent {

namespace {

// The thread policy (agent/gpt.hpp, GptRuntime::threads). libtorch on this platform runs on
// three thread pools, and set_num_threads reaches only two of them:
//  - intra-op: OpenMP (at::parallel_for, oneDNN's convolutions) and pthreadpool;
//    torch::set_num_threads sizes both;
//  - inter-op: unused by bevsim (no torch::jit::fork); pinned to 1 so it never starts threads;
//  - OpenBLAS (linear layers, matmuls): its own pthread pool, started at load with one thread
//    per core, which torch does not size. Its idle workers spin in sched_yield for about 0.1 s
//    after every call (a closed loop calls it every few milliseconds, so they never sleep):
//    53,774 sched_yield calls and 14% of a highway run's CPU time before this policy. Pinned
//    through openblas_set_num_threads, looked up at run time so that a build against another
//    BLAS (MKL, reference) still links and runs.
// OMP_WAIT_POLICY and OPENBLAS_NUM_THREADS are read when the libraries load, before main(), so
// they cannot be set from here; they are not needed either: with one thread no OpenMP or
// OpenBLAS worker is handed work, so none spins.
void apply_thread_policy(int threads) {
  if (threads <= 0) return;  // 0: leave every library at its default
  torch::set_num_threads(threads);
  static std::once_flag interop;
  std::call_once(interop, [] {
    try {
      torch::set_num_interop_threads(1);
    } catch (const c10::Error&) {
      // Inter-op work already started in this process (only a caller outside bevsim could have
      // done that); its pool stays as it is.
    }
  });
  using SetThreads = void (*)(int);
  for (const char* name : {"openblas_set_num_threads", "goto_set_num_threads"}) {
    if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, name))) {
      set(threads);
      break;
    }
  }
}

}  // namespace

GptModel::GptModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GptModel::GptModel(GptModel&&) noexcept = default;
GptModel& GptModel::operator=(GptModel&&) noexcept = default;
GptModel::~GptModel() = default;

GptModel GptModel::create(const GptConfig& config, const GptRuntime& runtime) {
  return create_network(config, runtime, /*random_init=*/true);
}

GptModel GptModel::create_network(const GptConfig& config, const GptRuntime& runtime,
                                  bool random_init) {
  config.validate();
  if (runtime.threads < 0) throw Error("threads: must be >= 0");
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->device = parse_device(runtime.device);
  apply_thread_policy(runtime.threads);
  try {
    torch::manual_seed(config.seed);
    impl->net = BevGpt(config, random_init);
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
  // Every weight is overwritten from the file, so the random init is skipped.
  GptModel model = create_network(file.config, runtime, /*random_init=*/false);
  model.impl_->file_hash = file.file_hash;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.payload.data(), file.payload.size());
    model.impl_->read_weights(archive, path);
  } catch (const c10::Error& e) {
    rethrow_torch(path + ": corrupt checkpoint", e);
  }
  // The checksum only proves the bytes are the ones written; a model trained into NaN (or a
  // forged file) would make every decision a failure.
  for (const auto& p : model.impl_->net->named_parameters())
    if (!torch::isfinite(p.value()).all().item<bool>())
      throw Error(path + ": weight tensor '" + p.key() + "' holds values that are not finite (NaN or inf)");
  return model;
}

const GptConfig& GptModel::config() const { return impl_->config; }
const std::string& GptModel::file_hash() const { return impl_->file_hash; }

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
  check_finite(bev, c.input_floats(), "gpt decide: bev");
  if (last_motion) check_finite(last_motion, kGptMotionDim, "gpt decide: last_motion");

  std::array<float, 2 * kGptWaypoints> out{};
  try {
    c10::InferenceMode inference;
    m.net->eval();
    const auto H = c.bev_size;
    const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
    // 1. the new tokens: a_{t-1} (if any), then s_t: (1, Nq, C)
    auto bev_t = torch::from_blob(const_cast<float*>(bev), {1, c.input_channels(), H, H}, opts);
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
  check_finite(bev, c.input_floats() * steps, "gpt forward: bev");
  check_finite(motion, static_cast<std::size_t>(kGptMotionDim) * steps, "gpt forward: motion");
  GptOutputs result;
  result.steps = steps;
  try {
    c10::InferenceMode inference;
    BevGpt net = m.net;  // the holder shares the module; eval() is the only state it changes
    net->eval();
    const auto H = c.bev_size;
    const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
    auto bev_t = torch::from_blob(const_cast<float*>(bev), {1, steps, c.input_channels(), H, H}, opts);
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

}  // namespace bevsim::agent
