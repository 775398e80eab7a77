// The one place that reads scenario and suite YAML. Each field maps onto the structs in
// sim/world/scenario.hpp; every error says `file:line: field: why`.
#include "sim/world/scenario.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/world.hpp"
#include "sim/world/yaml_file.hpp"

namespace bevsim {
namespace fs = std::filesystem;

const char* to_string(Background b) { return b == Background::replay ? "replay" : "reactive"; }

namespace {

// The most nodes a document may have once its aliases are expanded. Real scenario files have a
// few hundred; a chain of aliases can make 10^9 of one line each (a "billion laughs"), which every
// reader of the document would then walk.
constexpr std::size_t kMaxYamlNodes = 100000;
// The deepest nesting of mappings and lists a document may have; bevsim's files need 4.
constexpr int kMaxYamlDepth = 64;

// Records where each document starts and ignores the rest of the events.
class DocumentStarts final : public YAML::EventHandler {
 public:
  int last_line = 0;
  void OnDocumentStart(const YAML::Mark& mark) override { last_line = mark.line + 1; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The line where a second YAML document of `text` starts, or 0 when it holds one (or the rest
// does not parse). Parses at most two documents: yaml-cpp 0.7's LoadAll never ends on some broken
// input (a lone `,` after a document makes it add empty documents forever; fixed upstream in
// jbeder/yaml-cpp#1319), so the count stops at the second.
int second_document_line(const std::string& text) {
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (!parser.HandleNextDocument(starts)) return 0;
    if (!parser.HandleNextDocument(starts)) return 0;
    return starts.last_line;
  } catch (const YAML::Exception&) {
    return 0;
  }
}

// Walks every mapping of a document: yaml-cpp keeps one of two equal keys without a word, and
// would fail later with "bad conversion" (and no file) on a key that is a list or a mapping.
void check_keys(const std::string& path, const YAML::Node& node, const std::string& where,
                std::size_t& walked, int depth = 0) {
  if (++walked > kMaxYamlNodes)
    throw Error(path + ":" + std::to_string(yaml_line(node)) + ": " +
                (where.empty() ? "(file)" : where) + ": more than " +
                std::to_string(kMaxYamlNodes) +
                " YAML nodes once aliases are expanded; is it an alias bomb?");
  // yaml-cpp lets an alias stand inside the node it names (`a: &a [*a]`), which makes a cycle:
  // without this bound the walk would overflow the stack.
  if (depth > kMaxYamlDepth)
    throw Error(path + ":" + std::to_string(yaml_line(node)) + ": " +
                where.substr(0, where.find_first_of(".[")) + ": nested more than " + std::to_string(kMaxYamlDepth) +
                " levels deep once aliases are expanded; does an alias stand inside the node it names?");
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      check_keys(path, node[i], where + "[" + std::to_string(i) + "]", walked, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> line_of;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      throw Error(path + ":" + std::to_string(yaml_line(kv.first)) + ": " +
                  (where.empty() ? "(key)" : where) +
                  ": a key must be a plain name, not a list or mapping");
    const std::string key = kv.first.Scalar();
    const std::string field = where.empty() ? key : where + "." + key;
    const auto [it, added] = line_of.emplace(key, yaml_line(kv.first));
    if (!added)
      throw Error(path + ":" + std::to_string(yaml_line(kv.first)) + ": " + field +
                  ": duplicate key (first given at line " + std::to_string(it->second) + ")");
    check_keys(path, kv.second, field, walked, depth + 1);
  }
}

}  // namespace

int yaml_line(const YAML::Node& node) {
  return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 1;
}

YAML::Node load_yaml_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": " + not_found_reason(path, "no such file"));
  if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not a YAML file");
  // A device or a pipe (/dev/stdin, a FIFO) would block the read.
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": not a regular file");
  // Read once; parsed from memory below.
  const std::string text = read_file(path);
  // yaml-cpp reports a NUL byte on the wrong line, as a bad hex number.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw Error(path + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n')) +
                ": (file): holds a NUL byte; a YAML file is text");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": (syntax): nested " +
                std::to_string(e.depth()) +
                " levels deep, past yaml-cpp's limit; a bevsim file needs a few");
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": (syntax): " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw Error(path + ":1: (file): empty document");
  // Load reads the first document only; the rest of a multi-document file would be ignored.
  if (const int second = second_document_line(text); second > 0)
    throw Error(path + ":" + std::to_string(second) +
                ": (file): holds more than one YAML document (a `---`, or text after the end of "
                "the first); a bevsim file holds one");
  std::size_t walked = 0;
  check_keys(path, root, "", walked);
  return root;
}

void YamlReader::fail(const YAML::Node& at, const std::string& field,
                      const std::string& why) const {
  throw Error(file_ + ":" + std::to_string(yaml_line(at.IsDefined() ? at : node_)) + ": " + field +
              ": " + why);
}
void YamlReader::fail(const std::string& field, const std::string& why) const {
  fail(node_, field, why);
}

void YamlReader::require_map(const std::string& what) const {
  if (!node_.IsMap()) fail(what, "expected a mapping of fields");
}

void YamlReader::only_keys(const std::set<std::string>& known, const std::string& prefix) const {
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail(kv.first, prefix + "(key)", "a key must be a plain name");
    const std::string key = kv.first.Scalar();
    if (!known.count(key)) fail(kv.first, prefix + key, "unknown field");
  }
}

bool YamlReader::has(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsDefined()) return false;
  // `key: ~` or `key:` with nothing after it: a value was meant and is missing. Taking it as
  // absent would silently run the default.
  if (n.IsNull()) fail(n, key, "empty (null); give a value or leave the key out");
  return true;
}

double YamlReader::number_in(const std::string& key, const std::string& field, double fallback,
                             double lo, double hi, const std::string& unit) const {
  if (!has(key)) return fallback;
  const double v = scalar<double>(node_[key], field);
  if (v < lo || v > hi) {
    std::ostringstream range;
    range << "must be in [" << lo << ", " << hi << "]" << unit << ", not " << node_[key].Scalar();
    fail(node_[key], field, range.str());
  }
  return v;
}

std::vector<std::string> YamlReader::strings(const std::string& key,
                                             const std::string& field) const {
  if (!has(key)) return {};
  const YAML::Node n = node_[key];
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) fail(n, field, "expected a list of strings");
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(item, field, "expected a list of strings");
    out.push_back(item.Scalar());
  }
  return out;
}

std::string sumo_option_name(const std::string& arg) { return arg.substr(0, arg.find('=')); }

bool Scenario::sets_sumo_option(const std::string& name) const {
  return std::any_of(sumo_args.begin(), sumo_args.end(),
                     [&](const std::string& arg) { return sumo_option_name(arg) == name; });
}

namespace {

using Reader = YamlReader;

// SUMO's clock counts milliseconds: a step of 1.5 ms would run as 2 ms.
bool whole_milliseconds(double seconds) {
  const double ms = seconds * 1000.0;
  return std::abs(ms - std::round(ms)) < 1e-6;
}

std::string resolve(const fs::path& base_dir, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : base_dir / path).lexically_normal().string();
}

// An input file named by a field: it must exist and be a file.
std::string input_file(const Reader& r, const YAML::Node& at, const std::string& field,
                       const fs::path& dir, const std::string& entry) {
  if (entry.empty()) r.fail(at, field, "an empty file name");
  if (entry.find('\0') != std::string::npos) r.fail(at, field, "the file name holds a NUL byte");
  const std::string path = resolve(dir, entry);
  // SUMO takes its file options as comma-separated lists: it would open other files.
  if (path.find(',') != std::string::npos)
    r.fail(at, field, "`" + entry + "` holds `,`, which SUMO reads as a list separator (give one file per entry)");
  std::error_code ec;
  if (!fs::exists(path, ec)) r.fail(at, field, not_found_reason(path, "file not found") + ": " + path);
  if (!fs::is_regular_file(path, ec)) r.fail(at, field, "not a file: " + path);
  return path;
}

// SUMO options that bevsim sets itself (sim/sumo/backend.hpp) or that would break determinism
// (`--random` ignores the seed) or replace every input (`-c`).
const std::set<std::string>& owned_sumo_options() {
  static const std::set<std::string> owned = {"--seed",
                                              "--random",
                                              "--step-length",
                                              "-n",
                                              "--net-file",
                                              "--net",
                                              "-r",
                                              "--route-files",
                                              "--routes",
                                              "-a",
                                              "--additional-files",
                                              "--additional",
                                              "-c",
                                              "--configuration-file",
                                              "--configuration",  // SUMO's synonym
                                              "--collision.action",
                                              "--time-to-teleport",
                                              // bevsim owns the clock: the scenario's duration_s
                                              "-b",
                                              "--begin",
                                              "-e",
                                              "--end",
                                              // these make SUMO write a file and exit
                                              "-C",
                                              "--save-configuration",
                                              "--save-config",  // SUMO's synonym
                                              "--save-template",
                                              "--save-schema",
                                              // print and exit, or wait for a TraCI client forever
                                              "-?",
                                              "--help",
                                              "-V",
                                              "--version",
                                              "--print-options",
                                              "--remote-port",
                                              "--num-clients",
                                              "--abs-rand",  // SUMO's synonym of --random
                                              // the ego's moveToXY needs the junctions' lanes
                                              // (without, libsumo 1.15 segfaults placing it) and
                                              // lanes at all (mesosim has none)
                                              "--no-internal-links",
                                              "--mesosim"};
  return owned;
}

// SUMO's departSpeed: a speed in m/s or one of its words. SUMO's own check lets `nan` through,
// and its assertion then aborts the process.
void check_depart_speed(const Reader& r, const std::string& value) {
  static const std::set<std::string> words = {"random", "max", "desired", "speedLimit", "last", "avg"};
  if (words.count(value)) return;
  char* end = nullptr;
  const double speed = std::strtod(value.c_str(), &end);
  const bool number = !value.empty() && end == value.c_str() + value.size();
  if (!number || !std::isfinite(speed) || speed < 0.0 || speed > kMaxActorSpeedMps)
    r.fail(r.at("depart_speed"), "ego.depart_speed",
           "`" + value + "` is neither a speed in [0, " + std::to_string(static_cast<int>(kMaxActorSpeedMps)) +
               "] m/s nor one of SUMO's words (random, max, desired, speedLimit, last, avg)");
}

EgoSpec read_ego(const Reader& parent) {
  EgoSpec ego;
  if (!parent.has("ego")) parent.fail("ego", "missing (give `id:` of a vehicle, or `route:`, or `from:`/`to:`)");
  Reader r(parent.file(), parent.at("ego"));
  r.require_map("ego");
  r.only_keys({"id", "route", "from", "to", "depart_s", "type", "depart_lane", "depart_speed"}, "ego.");
  ego.id = r.get<std::string>("id", "ego.id", ego.id);
  if (ego.id.empty()) r.fail(r.at("id"), "ego.id", "must not be empty");
  ego.route = r.strings("route", "ego.route");
  ego.from = r.get<std::string>("from", "ego.from", "");
  ego.to = r.get<std::string>("to", "ego.to", "");
  ego.depart_s =
      r.number_in("depart_s", "ego.depart_s", 0.0, 0.0, kMaxEgoDepartS, " s of SUMO time");
  ego.vehicle_type = r.get<std::string>("type", "ego.type", ego.vehicle_type);
  ego.depart_lane = r.get<std::string>("depart_lane", "ego.depart_lane", ego.depart_lane);
  ego.depart_speed = r.get<std::string>("depart_speed", "ego.depart_speed", ego.depart_speed);
  if (r.has("depart_speed")) check_depart_speed(r, ego.depart_speed);
  if (r.has("depart_lane")) {
    // SUMO's departLane: a lane index or one of its words; checked here, where the line is known.
    const std::string& lane = ego.depart_lane;
    const bool index = !lane.empty() && lane.size() <= 3 && lane.find_first_not_of("0123456789") == std::string::npos;
    const bool word = lane == "random" || lane == "free" || lane == "allowed" || lane == "best" || lane == "first";
    if (!index && !word)
      r.fail(r.at("depart_lane"), "ego.depart_lane",
             "`" + lane + "` is not a lane index (0, 1, ...) or one of random, free, allowed, best, first");
  }
  if (r.has("type") && ego.vehicle_type.empty()) r.fail(r.at("type"), "ego.type", "must not be empty");
  const bool has_route = !ego.route.empty();
  const bool has_od = !ego.from.empty() || !ego.to.empty();
  if (has_route && has_od) r.fail("ego", "give either `route:` or `from:`/`to:`, not both");
  if (has_od && (ego.from.empty() || ego.to.empty())) r.fail("ego", "`from:` and `to:` go together");
  if (!has_route && !has_od) {
    if (!r.has("id")) r.fail("ego", "give `id:` of a vehicle in the routes, or `route:`, or `from:`/`to:`");
    ego.existing = true;
    for (const char* key : {"depart_s", "type", "depart_lane", "depart_speed"})
      if (r.has(key))
        r.fail(r.at(key), std::string("ego.") + key,
               "only applies when bevsim adds the ego (`route:` or `from:`/`to:`); the routes file departs this one");
  }
  return ego;
}

// The ego's edges must be edges of the network: SUMO would otherwise fail later, with a message
// that names neither the file nor, for `to`, the right edge.
void check_ego_edges(const Reader& scenario, const EgoSpec& ego, const std::string& network) {
  const std::vector<std::string> ids = network_edge_ids(network);
  if (ids.empty()) return;  // a compressed network: SUMO checks it
  const Reader r(scenario.file(), scenario.at("ego"));
  auto check = [&](const std::string& key, const std::string& edge) {
    if (!std::binary_search(ids.begin(), ids.end(), edge))
      r.fail(r.at(key), "ego." + key, "edge `" + edge + "` is not in the network " + network);
  };
  if (!ego.from.empty()) check("from", ego.from);
  if (!ego.to.empty()) check("to", ego.to);
  for (const std::string& edge : ego.route) check("route", edge);
}

// The attribute `name="..."` of the XML tag that starts at `at` (up to its `>`), or "" when the
// tag has none. SUMO writes attributes double-quoted.
std::string tag_attribute(const std::string& xml, std::size_t at, const std::string& name) {
  const std::size_t end = xml.find('>', at);
  const std::string tag = xml.substr(at, end == std::string::npos ? std::string::npos : end - at);
  const std::string key = " " + name + "=\"";
  const std::size_t value_at = tag.find(key);
  if (value_at == std::string::npos) return "";
  const std::size_t value_end = tag.find('"', value_at + key.size());
  return value_end == std::string::npos ? "" : tag.substr(value_at + key.size(), value_end - value_at - key.size());
}

// The number of lanes of edge `edge` in a network's XML, or -1 when the edge is not found.
int edge_lane_count(const std::string& xml, const std::string& edge) {
  for (std::size_t at = xml.find("<edge "); at != std::string::npos; at = xml.find("<edge ", at + 6)) {
    if (tag_attribute(xml, at, "id") != edge) continue;
    const std::size_t end = xml.find("</edge>", at);
    int lanes = 0;
    for (std::size_t lane = xml.find("<lane ", at); lane != std::string::npos && lane < end;
         lane = xml.find("<lane ", lane + 6))
      ++lanes;
    return lanes;
  }
  return -1;
}

// The files that may depart vehicles: the routes and the additional files.
std::vector<std::string> vehicle_files(const Scenario& s) {
  std::vector<std::string> files = s.routes;
  files.insert(files.end(), s.additional.begin(), s.additional.end());
  return files;
}

bool compressed(const std::string& file) { return file.size() > 3 && file.compare(file.size() - 3, 3, ".gz") == 0; }

// What in `files` departs a vehicle of id `id`: "trip of FILE" for a <vehicle> or <trip> of that
// id, or for the <flow> whose vehicles are `<flow id>.<n>`; nullopt when none does. Compressed
// files are not read.
std::optional<std::string> departing_element(const std::vector<std::string>& files, const std::string& id) {
  for (const std::string& file : files) {
    if (compressed(file)) continue;
    const std::string xml = read_file(file);
    for (const char* element : {"<vehicle ", "<trip ", "<flow "})
      for (std::size_t at = xml.find(element); at != std::string::npos; at = xml.find(element, at + 1)) {
        const std::string name = tag_attribute(xml, at, "id");
        const bool flow_member = std::strcmp(element, "<flow ") == 0 && id.size() > name.size() + 1 &&
                                 id.compare(0, name.size() + 1, name + ".") == 0 &&
                                 id.find_first_not_of("0123456789", name.size() + 1) == std::string::npos;
        if (name == id || flow_member) return std::string(element + 1, std::strlen(element) - 2) + " of " + file;
      }
  }
  return std::nullopt;
}

// An ego that the routes files depart (`id:` alone) must be one of their vehicles (or of the
// additional files'); SUMO would only tell, 120 s of waiting later, that it never entered the
// network.
void check_existing_ego(const Reader& scenario, const Scenario& s) {
  const std::vector<std::string> files = vehicle_files(s);
  // A compressed file may hold it: SUMO will tell.
  if (std::any_of(files.begin(), files.end(), compressed) || departing_element(files, s.ego.id)) return;
  const Reader r(scenario.file(), scenario.at("ego"));
  std::string names;
  for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
  r.fail(r.at("id"), "ego.id",
         "`" + s.ego.id + "` is no vehicle, trip or flow of the routes (" + names +
             "); give the id of one of them, or `route:` or `from:`/`to:` for bevsim to add the ego");
}

// The ego that bevsim adds must not clash with what the files already give SUMO: an id that a
// routes file departs too, or a lane index that its first edge does not have. SUMO would refuse
// either at run time, naming neither the scenario nor the field.
void check_added_ego(const Reader& scenario, const Scenario& s) {
  const Reader r(scenario.file(), scenario.at("ego"));
  const std::optional<std::string> clash = departing_element(vehicle_files(s), s.ego.id);
  if (clash)
    r.fail(r.has("id") ? r.at("id") : scenario.at("ego"), "ego.id",
           "`" + s.ego.id + "` is also a " + *clash +
               "; bevsim adds the ego under this id, so give another one (or drop route:/from:/to: to drive that "
               "vehicle)");
  const bool lane_index = !s.ego.depart_lane.empty() &&
                          s.ego.depart_lane.find_first_not_of("0123456789") == std::string::npos;
  const std::string first_edge = s.ego.route.empty() ? s.ego.from : s.ego.route.front();
  if (!lane_index || first_edge.empty() || compressed(s.network)) return;
  const int lanes = edge_lane_count(read_file(s.network), first_edge);
  if (lanes > 0 && std::stoi(s.ego.depart_lane) >= lanes)
    r.fail(r.at("depart_lane"), "ego.depart_lane",
           "lane " + s.ego.depart_lane + " is not on the ego's first edge `" + first_edge + "`, which has " +
               std::to_string(lanes) + (lanes == 1 ? " lane (index 0)" : " lanes (0 to " + std::to_string(lanes - 1) + ")"));
}

// `checks:`, a mapping of metric to bounds: `red_light: {max: 0}`, `progress@full: {min: 100}`.
std::vector<ScenarioCheck> read_checks(const Reader& parent) {
  std::vector<ScenarioCheck> checks;
  if (!parent.has("checks")) return checks;
  const YAML::Node node = parent.at("checks");
  Reader r(parent.file(), node);
  r.require_map("checks");
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const std::string field = "checks." + name;
    Reader bounds(parent.file(), kv.second);
    bounds.require_map(field);
    bounds.only_keys({"min", "max"}, field + ".");
    ScenarioCheck c;
    c.metric = name.find('@') == std::string::npos ? name + "@full" : name;
    c.line = yaml_line(kv.first);
    if (bounds.has("min")) c.min = bounds.scalar<double>(bounds.at("min"), field + ".min");
    if (bounds.has("max")) c.max = bounds.scalar<double>(bounds.at("max"), field + ".max");
    if (!c.min && !c.max) r.fail(kv.first, field, "give `min:`, `max:` or both");
    if (c.min && c.max && *c.min > *c.max) r.fail(kv.second, field, "min is above max");
    for (const ScenarioCheck& other : checks)
      if (other.metric == c.metric) r.fail(kv.first, field, "the metric " + c.metric + " is checked twice");
    checks.push_back(c);
  }
  std::sort(checks.begin(), checks.end(),
            [](const ScenarioCheck& a, const ScenarioCheck& b) { return a.metric < b.metric; });
  return checks;
}

// What SUMO may write, as (the value as the user wrote it, the path SUMO opens); defined below.
using WrittenFiles = std::vector<std::pair<std::string, std::string>>;
WrittenFiles sumo_args_written(const Scenario& s);
WrittenFiles additional_written(const Scenario& s);
void check_written_spare(const WrittenFiles& written, const std::vector<NamedPath>& files);

// SUMO's own outputs in sumo_args must not name a file of the scenario: SUMO would replace the
// network, a routes file or this very YAML. Which options write files cannot be told from their
// names (SUMO has synonyms such as --tripinfo and outputs such as --device.rerouting.output), so
// every value in sumo_args counts (see sumo_arg_values). A prefix that SUMO puts before every
// output's name cannot be checked at all, so it is refused. Relative paths are SUMO's: from the
// working folder.
void check_sumo_outputs(const Reader& r, const Scenario& s) {
  for (const std::string& arg : s.sumo_args) {
    const std::string name = sumo_option_name(arg);
    if (name.size() > 1 && name[0] == '-' && name.find("prefix") != std::string::npos)
      r.fail(r.at("sumo_args"), "sumo_args",
             "`" + name + "` puts a prefix before the names of SUMO's outputs, so bevsim cannot check that they "
             "spare its own files; give each output's full path instead");
  }
  std::vector<NamedPath> files = {{"the scenario file", s.file}, {"the network", s.network}};
  for (const std::string& f : s.routes) files.push_back({"a routes file", f});
  for (const std::string& f : s.additional) files.push_back({"an additional file", f});
  try {
    check_written_spare(sumo_args_written(s), files);
  } catch (const Error& e) {
    r.fail(r.at("sumo_args"), "sumo_args", e.what());
  }
  try {
    check_written_spare(additional_written(s), files);
  } catch (const Error& e) {
    r.fail(r.at("additional"), "additional", e.what());
  }
}

// Parses one scenario from an already-loaded YAML document.
Scenario read_scenario(const std::string& path, const YAML::Node& root) {
  Reader r(path, root);
  r.require_map("(scenario)");
  r.only_keys({"name", "network", "routes", "additional", "duration_s", "seed", "step_length_s", "ego",
               "background", "sumo_args", "checks"});
  Scenario s;
  s.file = fs::absolute(path).lexically_normal().string();
  const fs::path dir = fs::path(s.file).parent_path();
  if (!r.has("name")) r.fail("name", "missing");
  s.name = r.get<std::string>("name", "name", "");
  if (const std::string why = file_name_problem(s.name); !why.empty())
    r.fail(r.at("name"), "name",
           "`" + s.name + "` " + why + "; it names the scenario's output files");
  if (!r.has("network")) r.fail("network", "missing (a SUMO .net.xml, relative to this file)");
  s.network =
      input_file(r, r.at("network"), "network", dir, r.get<std::string>("network", "network", ""));
  for (const std::string& route : r.strings("routes", "routes"))
    s.routes.push_back(input_file(r, r.at("routes"), "routes", dir, route));
  for (const std::string& add : r.strings("additional", "additional"))
    s.additional.push_back(input_file(r, r.at("additional"), "additional", dir, add));
  s.duration_s = r.get<double>("duration_s", "duration_s", s.duration_s);
  if (s.duration_s <= 0.0 || s.duration_s > kMaxScenarioDurationS)
    r.fail(r.at("duration_s"), "duration_s",
           "must be in (0, " + std::to_string(static_cast<int>(kMaxScenarioDurationS)) +
               "] s, not " + r.at("duration_s").Scalar());
  s.step_length_s = r.get<double>("step_length_s", "step_length_s", s.step_length_s);
  if (s.step_length_s <= 0.0 || s.step_length_s > 1.0)
    r.fail(r.at("step_length_s"), "step_length_s",
           "must be in (0, 1] s, not " + r.at("step_length_s").Scalar());
  if (!whole_milliseconds(s.step_length_s))
    r.fail(r.at("step_length_s"), "step_length_s",
           "must be a whole number of milliseconds (SUMO keeps time in ms and would round it), not " +
               r.at("step_length_s").Scalar());
  if (s.duration_s < s.step_length_s)
    r.fail(r.at("duration_s"), "duration_s",
           "is shorter than one tick (step_length_s " + std::to_string(s.step_length_s) + " s)");
  s.seed = r.get<int>("seed", "seed", s.seed);
  if (s.seed < 0) r.fail(r.at("seed"), "seed", "must be >= 0, not " + std::to_string(s.seed));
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
  for (std::size_t i = 0; i < s.sumo_args.size(); ++i)
    if (s.sumo_args[i].empty())
      r.fail(r.at("sumo_args"), "sumo_args[" + std::to_string(i) + "]", "is empty; SUMO would refuse it at run time");
  for (const std::string& arg : s.sumo_args)
    if (owned_sumo_options().count(sumo_option_name(arg)))
      r.fail(r.at("sumo_args"), "sumo_args", "`" + arg + "` is set by bevsim itself, or would keep SUMO from running the scenario");
  check_sumo_outputs(r, s);
  for (std::size_t i = 0; i < s.routes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.routes[i] == s.routes[j])
        r.fail(r.at("routes"), "routes", s.routes[i] + " is listed twice; SUMO would depart each of its vehicles twice");
  if (!s.ego.existing) {
    check_ego_edges(r, s.ego, s.network);
    check_added_ego(r, s);
  }
  s.checks = read_checks(r);
  if (s.ego.existing && !s.routes.empty()) check_existing_ego(r, s);
  try {
    s.validate();
  } catch (const Error& e) {
    // validate() names the field; add the file and line of the document.
    throw Error(path + ":" + std::to_string(yaml_line(root)) + ": " + e.what());
  }
  return s;
}

}  // namespace

std::vector<std::string> sumo_arg_values(const Scenario& s) {
  std::vector<std::string> values;
  for (const std::string& arg : s.sumo_args) {
    std::string value;
    if (!arg.empty() && arg[0] == '-') {
      const std::size_t eq = arg.find('=');
      if (eq == std::string::npos) continue;
      value = arg.substr(eq + 1);
    } else {
      value = arg;
    }
    // SUMO's file lists are comma-separated.
    for (std::size_t from = 0; from <= value.size();) {
      const std::size_t comma = std::min(value.find(',', from), value.size());
      if (comma > from) values.push_back(value.substr(from, comma - from));
      from = comma + 1;
    }
  }
  return values;
}

namespace {

// A file name as SUMO opens it: a leading `~` is the home folder, and `${NAME}` an environment
// variable (SUMO's FileHelpers expand both).
std::string as_sumo_opens(const std::string& value) {
  std::string out;
  std::size_t at = 0;
  if (value.rfind("~/", 0) == 0 || value == "~") {
    const char* home = std::getenv("HOME");
    out = home ? home : "";
    at = 1;
  }
  while (at < value.size()) {
    const std::size_t open = value.find("${", at);
    const std::size_t close = open == std::string::npos ? open : value.find('}', open);
    if (close == std::string::npos) {
      out += value.substr(at);
      break;
    }
    out += value.substr(at, open - at);
    const char* env = std::getenv(value.substr(open + 2, close - open - 2).c_str());
    out += env ? env : "";
    at = close + 1;
  }
  return out;
}

}  // namespace

std::vector<AdditionalOutput> additional_outputs(const Scenario& s) {
  std::vector<AdditionalOutput> out;
  for (const std::string& additional : s.additional) {
    std::error_code ec;
    if (!fs::is_regular_file(additional, ec)) continue;  // SUMO reports a missing one
    const std::string xml = read_file(additional);
    const fs::path dir = fs::path(additional).parent_path();
    // A scan for ` file="..."` (or '...') is enough: XML allows no other way to write an
    // attribute, and SUMO's outputs there are all called `file`.
    for (std::size_t at = xml.find("file"); at != std::string::npos; at = xml.find("file", at + 4)) {
      if (at == 0 || !std::isspace(static_cast<unsigned char>(xml[at - 1]))) continue;
      std::size_t q = at + 4;
      while (q < xml.size() && std::isspace(static_cast<unsigned char>(xml[q]))) ++q;
      if (q >= xml.size() || xml[q] != '=') continue;
      ++q;
      while (q < xml.size() && std::isspace(static_cast<unsigned char>(xml[q]))) ++q;
      if (q >= xml.size() || (xml[q] != '"' && xml[q] != '\'')) continue;
      const std::size_t end = xml.find(xml[q], q + 1);
      if (end == std::string::npos) break;
      const std::string value = xml.substr(q + 1, end - q - 1);
      if (value.empty()) continue;
      const fs::path written(as_sumo_opens(value));
      out.push_back({value, additional, (written.is_absolute() ? written : dir / written).string()});
    }
  }
  return out;
}

namespace {

WrittenFiles sumo_args_written(const Scenario& s) {
  WrittenFiles written;
  for (const std::string& value : sumo_arg_values(s)) written.emplace_back("`" + value + "`", as_sumo_opens(value));
  return written;
}

WrittenFiles additional_written(const Scenario& s) {
  WrittenFiles written;
  for (const AdditionalOutput& a : additional_outputs(s))
    written.emplace_back("`file=\"" + a.value + "\"` in " + a.additional, a.path);
  return written;
}

void check_written_spare(const WrittenFiles& written, const std::vector<NamedPath>& files) {
  if (written.empty()) return;
  std::vector<std::pair<fs::path, const NamedPath*>> kept;
  std::error_code ec;
  for (const NamedPath& f : files) {
    if (f.path.empty()) continue;
    fs::path canonical = fs::weakly_canonical(f.path, ec);
    if (!ec) kept.emplace_back(std::move(canonical), &f);
  }
  for (const auto& [shown, value] : written) {
    const fs::path canonical = fs::weakly_canonical(value, ec);
    if (ec) continue;
    // The same file by another name too: a hard link, or a path through a symbolic link.
    const bool exists = fs::exists(value, ec);
    for (const auto& [path, file] : kept)
      if (path == canonical || (exists && fs::equivalent(value, path, ec)))
        throw Error(shown + " is also " + file->what + " (" + file->path +
                    "); SUMO could write over it (no value in sumo_args, and no output of an additional file, may "
                    "name a file that bevsim reads or writes)");
  }
}

}  // namespace

void check_sumo_values_spare(const Scenario& s, const std::vector<NamedPath>& files) {
  check_written_spare(sumo_args_written(s), files);
  check_written_spare(additional_written(s), files);
}

std::vector<std::string> network_edge_ids(const std::string& network_path) {
  if (compressed(network_path)) return {};
  const std::string xml = read_file(network_path);
  std::vector<std::string> ids;
  // A scan of the `<edge ...>` tags is enough: SUMO writes them with double-quoted attributes,
  // and internal edges (inside junctions) carry function="internal" and ids starting with ':'.
  for (std::size_t at = xml.find("<edge"); at != std::string::npos;
       at = xml.find("<edge", at + 5)) {
    const char after = at + 5 < xml.size() ? xml[at + 5] : '>';
    if (after != ' ' && after != '\t' && after != '\n' && after != '\r') continue;  // <edges>, ...
    const std::string id = tag_attribute(xml, at, "id");
    if (!id.empty() && id[0] != ':' && tag_attribute(xml, at, "function") != "internal") ids.push_back(id);
  }
  if (ids.empty()) throw Error(network_path + ": not a SUMO network (no <edge> element)");
  std::sort(ids.begin(), ids.end());
  return ids;
}

void Scenario::validate() const {
  auto bad = [](const std::string& field, const std::string& why) { throw Error(field + ": " + why); };
  if (const std::string why = file_name_problem(name); !why.empty())
    bad("name", "`" + name + "` " + why);
  if (!std::isfinite(duration_s) || duration_s <= 0.0 || duration_s > kMaxScenarioDurationS)
    bad("duration_s",
        "must be in (0, " + std::to_string(static_cast<int>(kMaxScenarioDurationS)) + "] s");
  if (!std::isfinite(step_length_s) || step_length_s <= 0.0 || step_length_s > 1.0)
    bad("step_length_s", "must be in (0, 1] s");
  if (!whole_milliseconds(step_length_s))
    bad("step_length_s", "must be a whole number of milliseconds (SUMO keeps time in ms)");
  if (!std::isfinite(ego.depart_s) || ego.depart_s < 0.0 || ego.depart_s > kMaxEgoDepartS)
    bad("ego.depart_s",
        "must be in [0, " + std::to_string(static_cast<int>(kMaxEgoDepartS)) + "] s");
  if (ego.id.empty()) bad("ego.id", "must not be empty");
  if (seed < 0) bad("seed", "must be >= 0");
  for (const std::string& arg : sumo_args)
    if (owned_sumo_options().count(sumo_option_name(arg)))
      bad("sumo_args", "`" + arg + "` is set by bevsim itself, or would keep SUMO from running the scenario");
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root.IsMap() && root["scenarios"].IsDefined())
    throw Error(path + ":1: (file): this is a suite, not a scenario");
  return read_scenario(path, root);
}

Suite load_suite(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  Suite suite;
  suite.file = fs::absolute(path).lexically_normal().string();
  if (root.IsMap() && !root["scenarios"].IsDefined()) {
    Scenario s = read_scenario(path, root);
    suite.name = s.name;
    suite.items.push_back({s, s.seed});
    return suite;
  }
  if (!root.IsMap()) throw Error(path + ":1: (file): expected a mapping (a scenario or a suite)");
  Reader r(path, root);
  r.only_keys({"name", "scenarios", "seeds", "duration_s"});
  suite.name = r.get<std::string>("name", "name", fs::path(path).stem().string());
  if (suite.name.empty()) r.fail(r.at("name"), "name", "must not be empty");
  const fs::path dir = fs::path(suite.file).parent_path();
  std::vector<std::string> files;
  const std::vector<std::string> entries = r.strings("scenarios", "scenarios");
  if (entries.empty()) r.fail(r.at("scenarios"), "scenarios", "must list at least one scenario file or glob");
  for (const std::string& entry : entries) {
    const std::string pattern = resolve(dir, entry);
    if (pattern.find_first_of("*?[") == std::string::npos) {
      files.push_back(input_file(r, r.at("scenarios"), "scenarios", dir, entry));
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
      const int seed = r.scalar<int>(item, "seeds");
      if (seed < 0) r.fail(item, "seeds", "must be >= 0, not " + std::to_string(seed));
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
        r.fail(item, "seeds", "seed " + std::to_string(seed) + " is listed twice");
      seeds.push_back(seed);
    }
  }
  const bool override_duration = r.has("duration_s");
  const double duration = r.get<double>("duration_s", "duration_s", 0.0);
  if (override_duration && (duration <= 0.0 || duration > kMaxScenarioDurationS))
    r.fail(r.at("duration_s"), "duration_s",
           "must be in (0, " + std::to_string(static_cast<int>(kMaxScenarioDurationS)) +
               "] s, not " + r.at("duration_s").Scalar());
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  std::map<std::string, std::string> file_of_name;
  for (const std::string& file : files) {
    Scenario s = load_scenario(file);
    const auto [it, added] = file_of_name.emplace(s.name, file);
    if (!added)
      r.fail(r.at("scenarios"), "scenarios",
             "two scenarios are named `" + s.name + "` (" + it->second + " and " + file +
                 "); their outputs would overwrite each other");
    if (override_duration) {
      if (duration < s.step_length_s)
        r.fail(r.at("duration_s"), "duration_s", "is shorter than one tick of " + file);
      s.duration_s = duration;
    }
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
