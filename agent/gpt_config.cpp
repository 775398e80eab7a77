// GptConfig: presets, validation, YAML overrides and the JSON form stored in checkpoints. No
// torch here, so that this file compiles in a second and config errors are tested cheaply.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "agent/gpt.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/yaml_file.hpp"

namespace bevsim::agent {

GptConfig GptConfig::preset(const std::string& name) {
  GptConfig c;  // the in-class defaults are the tiny preset
  c.preset_name = name;
  if (name == "tiny") return c;
  if (name == "small") {
    c.bev_size = 224;
    c.bev_m_per_px = 0.5;
    c.patch = 4;
    c.cnn_channels = {16, 32, 64, 128};  // 224 -> 56 -> 28 -> 14 -> 7
    c.n_layer = 4;
    c.n_head = 8;
    c.n_embd = 192;
    c.mlp_hidden = 768;
    c.context_steps = 8;
    c.dropout = 0.1;
    c.batch_size = 4;
    c.lr = 3e-4;
    c.weight_decay = 1e-2;
    c.warmup_steps = 200;
    return c;
  }
  if (name == "paper") {
    c.bev_size = 224;
    c.bev_m_per_px = 0.5;
    c.patch = 4;
    c.cnn_channels = {16, 32, 64, 128};
    c.n_layer = 6;
    c.n_head = 16;
    c.n_embd = 4096;
    c.mlp_hidden = 4 * 4096;
    c.context_steps = 60;
    c.dropout = 0.1;
    c.batch_size = 8;
    c.lr = 1e-5;
    c.weight_decay = 1e-5;
    c.adam_eps = 1e-4;
    c.route_channel = 0;  // the paper's 3-channel layout
    c.alpha_deg = 60.0;
    c.warmup_steps = 10000;
    return c;
  }
  throw Error("preset: unknown preset '" + name + "' (expected tiny, small or paper)");
}

std::size_t GptConfig::bev_floats() const {
  return static_cast<std::size_t>(kGptBevChannels) * bev_size * bev_size;
}
std::size_t GptConfig::input_floats() const {
  return static_cast<std::size_t>(input_channels()) * bev_size * bev_size;
}
std::size_t GptConfig::dyn_floats() const {
  return static_cast<std::size_t>(kGptDynChannels) * bev_size * bev_size;
}

std::optional<std::string> GptConfig::problem() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return std::optional<std::string>(field + ": " + why);
  };
  if (bev_size < 1 || bev_size > 4096) return bad("bev_size", "must be in [1, 4096] px");
  if (!(bev_m_per_px > 0.0) || !std::isfinite(bev_m_per_px))
    return bad("bev_m_per_px", "must be a positive number");
  if (patch < 1 || patch > bev_size) return bad("patch", "must be in [1, bev_size]");
  if (cnn_channels.empty() || cnn_channels.size() > 8)
    return bad("cnn_channels", "must list 1 to 8 channel counts");
  for (int ch : cnn_channels)
    if (ch < 1 || ch > 4096) return bad("cnn_channels", "each entry must be in [1, 4096]");
  const long divisor = static_cast<long>(patch) << (cnn_channels.size() - 1);
  if (bev_size % divisor != 0)
    return bad("bev_size", "must be divisible by patch * 2^(len(cnn_channels) - 1) = " +
                               std::to_string(divisor));
  if (n_layer < 1 || n_layer > 64) return bad("n_layer", "must be in [1, 64]");
  if (n_head < 1) return bad("n_head", "must be >= 1");
  if (cv_prior != 0 && cv_prior != 1) return bad("cv_prior", "must be 0 or 1");
  if (route_channel != 0 && route_channel != 1) return bad("route_channel", "must be 0 or 1");
  // The paper preset's widths (4096 and 16384) are the largest any config needs; beyond 4x them
  // a weight matrix alone would not fit in memory.
  if (n_embd < 1 || n_embd > 16384 || n_embd % n_head != 0)
    return bad("n_embd", "must be a positive multiple of n_head, at most 16384");
  if (mlp_hidden < 1 || mlp_hidden > 65536) return bad("mlp_hidden", "must be in [1, 65536]");
  if (context_steps < 1 || context_steps > 4096)
    return bad("context_steps", "must be in [1, 4096]");
  if (!(dropout >= 0.0 && dropout < 1.0)) return bad("dropout", "must be in [0, 1)");
  // Below a centimetre per model unit, the normalized targets of waypoints hundreds of metres
  // away overflow float32 and training stops at a non-finite loss.
  if (!(waypoint_scale_m >= 0.01) || !std::isfinite(waypoint_scale_m))
    return bad("waypoint_scale_m", "must be a finite number >= 0.01 m");
  for (double s : motion_scale)
    if (!(s > 0.0) || !std::isfinite(s))
      return bad("motion_scale", "each of the 4 entries must be a positive number");
  if (batch_size < 1) return bad("batch_size", "must be >= 1");
  // Beyond these, the first step's update overflows float32 (a non-finite loss, or a value that
  // torch cannot convert).
  if (!(lr > 0.0 && lr <= 10.0)) return bad("lr", "must be in (0, 10]");
  if (!(weight_decay >= 0.0 && weight_decay <= 100.0)) return bad("weight_decay", "must be in [0, 100]");
  if (!(adam_eps > 0.0) || !std::isfinite(adam_eps)) return bad("adam_eps", "must be > 0");
  if (!(adam_beta1 >= 0.0 && adam_beta1 < 1.0)) return bad("adam_beta1", "must be in [0, 1)");
  if (!(adam_beta2 >= 0.0 && adam_beta2 < 1.0)) return bad("adam_beta2", "must be in [0, 1)");
  if (warmup_steps < 0) return bad("warmup_steps", "must be >= 0");
  if (!(alpha_deg >= 0.0 && alpha_deg <= 90.0)) return bad("alpha_deg", "must be in [0, 90]");
  if (!(grad_clip_norm >= 0.0) || !std::isfinite(grad_clip_norm))
    return bad("grad_clip_norm", "must be >= 0 (0 disables clipping)");
  // The rasterizer keeps a 112 m field of view at every size (agent/dataset.hpp,
  // bev_config_for_size), so the pixel size follows from the raster size.
  if (std::abs(bev_m_per_px * bev_size - 112.0) > 1e-6)
    return bad("bev_m_per_px", "must be 112 m / bev_size (the BEV field of view is fixed at 112 m)");
  return std::nullopt;
}

void GptConfig::validate() const {
  if (auto why = problem()) throw Error(*why);
}

namespace {

template <typename T>
std::string show(const T& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
template <typename T>
std::string show(const std::vector<T>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + show(v[i]);
  return s + "]";
}
template <typename T, std::size_t N>
std::string show(const std::array<T, N>& v) {
  return show(std::vector<T>(v.begin(), v.end()));
}

}  // namespace

std::optional<std::string> GptConfig::architecture_mismatch(const GptConfig& o) const {
  std::optional<std::string> found;
  auto cmp = [&](const char* field, const auto& a, const auto& b) {
    if (!found && !(a == b)) found = std::string(field) + ": " + show(a) + " vs " + show(b);
  };
  cmp("bev_size", bev_size, o.bev_size);
  cmp("bev_m_per_px", bev_m_per_px, o.bev_m_per_px);
  cmp("patch", patch, o.patch);
  cmp("cnn_channels", cnn_channels, o.cnn_channels);
  cmp("n_layer", n_layer, o.n_layer);
  cmp("n_head", n_head, o.n_head);
  cmp("n_embd", n_embd, o.n_embd);
  cmp("mlp_hidden", mlp_hidden, o.mlp_hidden);
  cmp("context_steps", context_steps, o.context_steps);
  cmp("waypoint_scale_m", waypoint_scale_m, o.waypoint_scale_m);
  cmp("cv_prior", cv_prior, o.cv_prior);
  cmp("route_channel", route_channel, o.route_channel);
  cmp("motion_scale", motion_scale, o.motion_scale);
  return found;
}

// ---- one table of fields, shared by YAML and JSON so that the two can never disagree ----
namespace {

// A field reads itself from a YAML node or a JSON value, and writes itself to JSON. Each reader
// throws std::invalid_argument("expected ...") on a bad type; the caller adds file:line: field.
struct Field {
  std::function<void(GptConfig&, const YAML::Node&)> from_yaml;
  std::function<void(GptConfig&, const nlohmann::json&)> from_json;
  std::function<void(const GptConfig&, nlohmann::json&)> to_json;
};

int yaml_int(const YAML::Node& n) {
  if (!n.IsScalar()) throw std::invalid_argument("expected an integer");
  if (const std::string why = integer_syntax_problem(n.Scalar()); !why.empty()) throw std::invalid_argument(why);
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("expected an integer, got '" + n.Scalar() + "'");
  }
}
double yaml_double(const YAML::Node& n) {
  if (!n.IsScalar()) throw std::invalid_argument("expected a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("expected a number, got '" + n.Scalar() + "'");
  }
}
std::uint64_t yaml_u64(const YAML::Node& n) {
  if (!n.IsScalar()) throw std::invalid_argument("expected a non-negative integer");
  if (const std::string why = integer_syntax_problem(n.Scalar()); !why.empty()) throw std::invalid_argument(why);
  try {
    return n.as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("expected a non-negative integer, got '" + n.Scalar() + "'");
  }
}
std::vector<int> yaml_int_list(const YAML::Node& n) {
  if (!n.IsSequence()) throw std::invalid_argument("expected a list of integers");
  std::vector<int> out;
  for (const auto& item : n) out.push_back(yaml_int(item));
  return out;
}

template <typename T>
T json_get(const nlohmann::json& j) {
  // An integer field takes only a JSON integer that fits: nlohmann would squeeze 10^12 (or 2.5)
  // into an int, and the range check would then name the wrong reason.
  if constexpr (std::is_same_v<T, int>) {
    if (!j.is_number_integer()) throw std::invalid_argument("expected an integer, got " + j.dump());
    const bool fits = j.is_number_unsigned()
                          ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                          : j.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                j.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) throw std::invalid_argument("out of range for an integer: " + j.dump());
  }
  try {
    return j.get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument("bad type: " + j.dump());
  }
}

std::array<double, 4> yaml_motion_scale(const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 4)
    throw std::invalid_argument("expected a list of 4 numbers (dx, dy, dyaw, speed)");
  return {yaml_double(n[0]), yaml_double(n[1]), yaml_double(n[2]), yaml_double(n[3])};
}

// The field `name`, stored in `member`, read from YAML by `read`.
template <typename T, typename YamlReader>
std::pair<const std::string, Field> field(const char* name, T GptConfig::*member, YamlReader read) {
  return {name,
          Field{[member, read](GptConfig& c, const YAML::Node& n) { c.*member = read(n); },
                [member](GptConfig& c, const nlohmann::json& j) { c.*member = json_get<T>(j); },
                [member, name](const GptConfig& c, nlohmann::json& j) { j[name] = c.*member; }}};
}

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> table = {
      field("bev_size", &GptConfig::bev_size, yaml_int),
      field("bev_m_per_px", &GptConfig::bev_m_per_px, yaml_double),
      field("patch", &GptConfig::patch, yaml_int),
      field("cnn_channels", &GptConfig::cnn_channels, yaml_int_list),
      field("n_layer", &GptConfig::n_layer, yaml_int),
      field("n_head", &GptConfig::n_head, yaml_int),
      field("n_embd", &GptConfig::n_embd, yaml_int),
      field("mlp_hidden", &GptConfig::mlp_hidden, yaml_int),
      field("context_steps", &GptConfig::context_steps, yaml_int),
      field("dropout", &GptConfig::dropout, yaml_double),
      field("waypoint_scale_m", &GptConfig::waypoint_scale_m, yaml_double),
      field("cv_prior", &GptConfig::cv_prior, yaml_int),
      field("route_channel", &GptConfig::route_channel, yaml_int),
      field("motion_scale", &GptConfig::motion_scale, yaml_motion_scale),
      field("batch_size", &GptConfig::batch_size, yaml_int),
      field("lr", &GptConfig::lr, yaml_double),
      field("weight_decay", &GptConfig::weight_decay, yaml_double),
      field("adam_eps", &GptConfig::adam_eps, yaml_double),
      field("adam_beta1", &GptConfig::adam_beta1, yaml_double),
      field("adam_beta2", &GptConfig::adam_beta2, yaml_double),
      field("warmup_steps", &GptConfig::warmup_steps, yaml_int),
      field("alpha_deg", &GptConfig::alpha_deg, yaml_double),
      field("grad_clip_norm", &GptConfig::grad_clip_norm, yaml_double),
      field("seed", &GptConfig::seed, yaml_u64),
  };
  return table;
}

std::string at_line(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ": ";
}

}  // namespace

GptConfig parse_gpt_config_yaml(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(at_line(source, e.mark) + "model config: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    throw Error(source + ":1: model config: empty document; give `preset:` and the fields to change");
  if (!root.IsMap()) throw Error(at_line(source, root.Mark()) + "model config: expected a mapping");

  GptConfig config = GptConfig::preset("small");
  if (const YAML::Node p = root["preset"]) {
    if (!p.IsScalar()) throw Error(at_line(source, p.Mark()) + "preset: expected a name");
    try {
      config = GptConfig::preset(p.Scalar());
    } catch (const Error& e) {
      throw Error(at_line(source, p.Mark()) + e.what());
    }
  }
  std::map<std::string, YAML::Mark> where;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    where[key] = kv.first.Mark();
    if (key == "preset") continue;
    const auto it = fields().find(key);
    if (it == fields().end())
      throw Error(at_line(source, kv.first.Mark()) + key + ": unknown field");
    try {
      it->second.from_yaml(config, kv.second);
    } catch (const std::invalid_argument& e) {
      throw Error(at_line(source, kv.second.Mark()) + key + ": " + e.what());
    }
  }
  if (auto why = config.problem()) {
    // Point at the offending field when the file sets it, else at the preset it came from.
    const std::string field = why->substr(0, why->find(':'));
    auto it = where.find(field);
    if (it == where.end()) it = where.find("preset");
    const std::string prefix = it != where.end() ? at_line(source, it->second) : source + ": ";
    throw Error(prefix + *why);
  }
  return config;
}

GptConfig load_gpt_config(const std::string& path) {
  return parse_gpt_config_yaml(read_regular_file(path, "model config"), path);
}

std::string gpt_config_to_json(const GptConfig& config) {
  nlohmann::json j;
  j["preset"] = config.preset_name;
  for (const auto& [name, field] : fields()) field.to_json(config, j);
  return j.dump();
}

GptConfig gpt_config_from_json(const std::string& json, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": config: not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw Error(source + ": config: expected a JSON object");
  GptConfig config;
  if (j.contains("preset") && j["preset"].is_string()) config.preset_name = j["preset"];
  // Checkpoints written before a field existed: they predict waypoints directly (cv_prior) and
  // read the paper's three channels (route_channel).
  config.cv_prior = 0;
  config.route_channel = 0;
  for (const auto& [name, field] : fields()) {
    if (!j.contains(name) && (name == "cv_prior" || name == "route_channel")) continue;
    if (!j.contains(name)) throw Error(source + ": config: " + name + ": missing");
    try {
      field.from_json(config, j[name]);
    } catch (const std::invalid_argument& e) {
      throw Error(source + ": config: " + name + ": " + e.what());
    }
  }
  if (auto why = config.problem()) throw Error(source + ": config: " + *why);
  return config;
}

}  // namespace bevsim::agent
