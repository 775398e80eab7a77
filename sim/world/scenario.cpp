// The one place that reads scenario and suite YAML. Each field maps onto the structs in
// sim/world/scenario.hpp; every error says `file:line: field: why`.
#include "sim/world/scenario.hpp"

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "sim/world/error.hpp"

namespace bevsim {
namespace fs = std::filesystem;

const char* to_string(Background b) { return b == Background::replay ? "replay" : "reactive"; }

namespace {

// A YAML mapping being read, with the file name for messages.
class Reader {
 public:
  Reader(std::string file, YAML::Node node) : file_(std::move(file)), node_(std::move(node)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& why) const {
    const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 1;
    throw Error(file_ + ":" + std::to_string(line) + ": " + field + ": " + why);
  }
  [[noreturn]] void fail(const std::string& field, const std::string& why) const { fail(node_, field, why); }

  void require_map(const std::string& what) const {
    if (!node_.IsMap()) fail(what, "expected a mapping of fields");
  }
  // Rejects keys that are not in `known`, so that a typo never passes silently.
  void only_keys(const std::set<std::string>& known, const std::string& prefix = "") const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!known.count(key)) fail(kv.first, prefix + key, "unknown field");
    }
  }
  bool has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }
  YAML::Node at(const std::string& key) const { return node_[key]; }

  template <class T>
  T get(const std::string& key, const std::string& field, const T& fallback) const {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsScalar()) fail(n, field, "expected a single value");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, field, "cannot read '" + n.Scalar() + "' as " + type_name<T>());
    }
  }
  std::vector<std::string> strings(const std::string& key, const std::string& field) const {
    if (!has(key)) return {};
    const YAML::Node n = node_[key];
    if (n.IsScalar()) return {n.as<std::string>()};
    if (!n.IsSequence()) fail(n, field, "expected a list of strings");
    std::vector<std::string> out;
    for (const auto& item : n) {
      if (!item.IsScalar()) fail(item, field, "expected a list of strings");
      out.push_back(item.as<std::string>());
    }
    return out;
  }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, int>) return "an integer";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    return "a string";
  }
  std::string file_;
  YAML::Node node_;
};

YAML::Node parse_yaml(const std::string& path) {
  if (!fs::exists(path)) throw Error(path + ": no such file");
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsDefined() || root.IsNull()) throw Error(path + ":1: (file): empty document");
    return root;
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": (syntax): " + e.msg);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot read file");
  }
}

std::string resolve(const fs::path& base_dir, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : base_dir / path).lexically_normal().string();
}

EgoSpec read_ego(const Reader& parent) {
  EgoSpec ego;
  if (!parent.has("ego")) parent.fail("ego", "missing (give `id:` of a vehicle, or `route:`, or `from:`/`to:`)");
  Reader r(parent.file(), parent.at("ego"));
  r.require_map("ego");
  r.only_keys({"id", "route", "from", "to", "depart_s", "type", "depart_lane", "depart_speed"}, "ego.");
  ego.id = r.get<std::string>("id", "ego.id", ego.id);
  ego.route = r.strings("route", "ego.route");
  ego.from = r.get<std::string>("from", "ego.from", "");
  ego.to = r.get<std::string>("to", "ego.to", "");
  ego.depart_s = r.get<double>("depart_s", "ego.depart_s", 0.0);
  ego.vehicle_type = r.get<std::string>("type", "ego.type", ego.vehicle_type);
  ego.depart_lane = r.get<std::string>("depart_lane", "ego.depart_lane", ego.depart_lane);
  ego.depart_speed = r.get<std::string>("depart_speed", "ego.depart_speed", ego.depart_speed);
  const bool has_route = !ego.route.empty();
  const bool has_od = !ego.from.empty() || !ego.to.empty();
  if (has_route && has_od) r.fail("ego", "give either `route:` or `from:`/`to:`, not both");
  if (has_od && (ego.from.empty() || ego.to.empty())) r.fail("ego", "`from:` and `to:` go together");
  if (!has_route && !has_od) {
    if (!r.has("id")) r.fail("ego", "give `id:` of a vehicle in the routes, or `route:`, or `from:`/`to:`");
    ego.existing = true;
    if (r.has("depart_s") || r.has("type")) r.fail("ego", "`depart_s`/`type` only apply when bevsim adds the ego");
  }
  return ego;
}

// Parses one scenario from an already-loaded YAML document.
Scenario read_scenario(const std::string& path, const YAML::Node& root) {
  Reader r(path, root);
  r.require_map("(scenario)");
  r.only_keys({"name", "network", "routes", "additional", "duration_s", "seed", "step_length_s", "ego",
               "background", "sumo_args"});
  Scenario s;
  s.file = fs::absolute(path).lexically_normal().string();
  const fs::path dir = fs::path(s.file).parent_path();
  if (!r.has("name")) r.fail("name", "missing");
  s.name = r.get<std::string>("name", "name", "");
  if (!r.has("network")) r.fail("network", "missing (a SUMO .net.xml, relative to this file)");
  s.network = resolve(dir, r.get<std::string>("network", "network", ""));
  if (!fs::exists(s.network)) r.fail(r.at("network"), "network", "file not found: " + s.network);
  for (const std::string& route : r.strings("routes", "routes")) {
    s.routes.push_back(resolve(dir, route));
    if (!fs::exists(s.routes.back())) r.fail(r.at("routes"), "routes", "file not found: " + s.routes.back());
  }
  for (const std::string& add : r.strings("additional", "additional")) {
    s.additional.push_back(resolve(dir, add));
    if (!fs::exists(s.additional.back()))
      r.fail(r.at("additional"), "additional", "file not found: " + s.additional.back());
  }
  s.duration_s = r.get<double>("duration_s", "duration_s", s.duration_s);
  s.step_length_s = r.get<double>("step_length_s", "step_length_s", s.step_length_s);
  s.seed = r.get<int>("seed", "seed", s.seed);
  s.ego = read_ego(r);
  const std::string bg = r.get<std::string>("background", "background", "reactive");
  if (bg == "reactive") {
    s.background = Background::reactive;
  } else if (bg == "replay") {
    s.background = Background::replay;
  } else {
    r.fail(r.at("background"), "background", "must be `reactive` or `replay`, not `" + bg + "`");
  }
  s.sumo_args = r.strings("sumo_args", "sumo_args");
  try {
    s.validate();
  } catch (const Error& e) {
    // validate() names the field; add the file and line of the document.
    throw Error(path + ":" + std::to_string(root.Mark().line + 1) + ": " + e.what());
  }
  return s;
}

}  // namespace

void Scenario::validate() const {
  auto bad = [](const std::string& field, const std::string& why) { throw Error(field + ": " + why); };
  if (name.empty()) bad("name", "must not be empty");
  if (!std::isfinite(duration_s) || duration_s <= 0.0) bad("duration_s", "must be a positive number of seconds");
  if (!std::isfinite(step_length_s) || step_length_s <= 0.0 || step_length_s > 1.0)
    bad("step_length_s", "must be in (0, 1] s");
  if (!std::isfinite(ego.depart_s) || ego.depart_s < 0.0) bad("ego.depart_s", "must be >= 0");
  if (ego.id.empty()) bad("ego.id", "must not be empty");
  if (seed < 0) bad("seed", "must be >= 0");
  static const std::set<std::string> owned = {"--seed", "--step-length", "-n", "--net-file", "-r",
                                              "--route-files", "--collision.action", "--time-to-teleport"};
  for (const std::string& arg : sumo_args)
    if (owned.count(arg)) bad("sumo_args", "`" + arg + "` is set by bevsim itself");
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = parse_yaml(path);
  if (root.IsMap() && root["scenarios"].IsDefined())
    throw Error(path + ":1: (file): this is a suite, not a scenario");
  return read_scenario(path, root);
}

Suite load_suite(const std::string& path) {
  const YAML::Node root = parse_yaml(path);
  Suite suite;
  suite.file = fs::absolute(path).lexically_normal().string();
  if (root.IsMap() && !root["scenarios"].IsDefined()) {
    Scenario s = read_scenario(path, root);
    suite.name = s.name;
    suite.items.push_back({s, s.seed});
    return suite;
  }
  Reader r(path, root);
  r.require_map("(suite)");
  r.only_keys({"name", "scenarios", "seeds", "duration_s"});
  suite.name = r.get<std::string>("name", "name", fs::path(path).stem().string());
  const fs::path dir = fs::path(suite.file).parent_path();
  std::vector<std::string> files;
  const std::vector<std::string> entries = r.strings("scenarios", "scenarios");
  if (entries.empty()) r.fail(r.at("scenarios"), "scenarios", "must list at least one scenario file or glob");
  for (const std::string& entry : entries) {
    const std::string pattern = resolve(dir, entry);
    if (pattern.find_first_of("*?[") == std::string::npos) {
      if (!fs::exists(pattern)) r.fail(r.at("scenarios"), "scenarios", "file not found: " + pattern);
      files.push_back(pattern);
      continue;
    }
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
    if (rc == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
    ::globfree(&g);
    if (rc != 0) r.fail(r.at("scenarios"), "scenarios", "glob matches no file: " + pattern);
  }
  std::vector<int> seeds;
  if (r.has("seeds")) {
    const YAML::Node n = r.at("seeds");
    if (!n.IsSequence() || n.size() == 0) r.fail(n, "seeds", "expected a non-empty list of integers");
    for (const auto& item : n) {
      try {
        seeds.push_back(item.as<int>());
      } catch (const YAML::Exception&) {
        r.fail(item, "seeds", "cannot read '" + (item.IsScalar() ? item.Scalar() : "?") + "' as an integer");
      }
      if (seeds.back() < 0) r.fail(item, "seeds", "must be >= 0");
    }
  }
  const bool override_duration = r.has("duration_s");
  const double duration = r.get<double>("duration_s", "duration_s", 0.0);
  if (override_duration && (!std::isfinite(duration) || duration <= 0.0))
    r.fail(r.at("duration_s"), "duration_s", "must be a positive number of seconds");
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  for (const std::string& file : files) {
    Scenario s = load_scenario(file);
    if (override_duration) s.duration_s = duration;
    if (seeds.empty()) {
      suite.items.push_back({s, s.seed});
    } else {
      for (int seed : seeds) suite.items.push_back({s, seed});
    }
  }
  std::stable_sort(suite.items.begin(), suite.items.end(), [](const SuiteItem& a, const SuiteItem& b) {
    return a.scenario.name != b.scenario.name ? a.scenario.name < b.scenario.name : a.seed < b.seed;
  });
  return suite;
}

}  // namespace bevsim
