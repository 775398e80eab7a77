// GptTrainer: the pre-training step with the paper's loss, AdamW, warm-up, and training
// checkpoints that resume bit-exactly (weights, optimizer moments, RNG state).
#include <ATen/CPUGeneratorImpl.h>

#include <cstring>
#include <sstream>

#include "agent/checkpoint.hpp"
#include "agent/gpt_net.hpp"

namespace bevsim::agent {

void validate_gpt_batch(const GptConfig& config, const std::vector<GptSample>& batch) {
  if (batch.empty()) throw Error("gpt batch: empty");
  const int T = batch[0].steps();
  if (T < 1 || T > config.context_steps)
    throw Error("gpt batch: sample 0: motion: " + std::to_string(T) +
                " steps, expected 1 to context_steps = " + std::to_string(config.context_steps));
  const std::size_t input = config.input_floats() * T, bev = config.bev_floats() * T;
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
    check(s.bev, input, "bev");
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
    auto bev = stack_field(batch, &GptSample::bev, {T, c.input_channels(), H, H}, device);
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

GptTrainer GptTrainer::from_weights(const std::string& path, const GptConfig& config,
                                    const GptRuntime& runtime) {
  config.validate();
  GptModel model = GptModel::load(path, runtime, &config);
  model.impl_->config = config;  // same architecture (checked by load); the training fields of `config`
  auto impl = std::make_unique<Impl>(std::move(model));
  impl->runtime = runtime;
  impl->make_optimizer();
  return GptTrainer(std::move(impl));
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
