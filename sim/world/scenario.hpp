// Scenario and suite files (YAML), read in one place (sim/world/scenario.cpp).
//
// A scenario names a SUMO network and route files, how long to run, the seed, and which
// vehicle is the ego. A suite is a list of scenarios (or glob patterns) times a list of seeds.
// Every error names `file:line: field: why`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/world/io.hpp"

namespace bevsim {

// Bounds the loader enforces, so that a typo cannot make a run that never ends: a scenario lasts
// at most an hour of scenario clock, and the ego departs within the first hour of SUMO time
// (SUMO is stepped tick by tick until then).
inline constexpr double kMaxScenarioDurationS = 3600.0;  // s
inline constexpr double kMaxEgoDepartS = 3600.0;         // s

// Which vehicle is the ego. Either `id` names a vehicle of the route files (`existing`), or
// bevsim adds the ego itself with `route` (edge ids) or `from`/`to` (edges, SUMO routes it).
struct EgoSpec {
  std::string id = "ego";
  bool existing = false;                  // the ego is a vehicle of the route files
  std::vector<std::string> route;         // edge ids, when bevsim adds the ego
  std::string from, to;                   // edge ids, when bevsim adds the ego
  double depart_s = 0.0;                  // s of SUMO time, when bevsim adds the ego, in
                                          // [0, kMaxEgoDepartS]
  std::string vehicle_type = "DEFAULT_VEHTYPE";
  std::string depart_lane = "best";       // SUMO departLane
  std::string depart_speed = "max";       // SUMO departSpeed
};

// How background traffic behaves in the closed-loop pass.
enum class Background {
  reactive,  // SUMO drives it and it reacts to the ego (the default)
  replay,    // it replays the reference pass's positions and ignores the ego (like L5Kit)
};
const char* to_string(Background b);

// A behaviour check (`checks:` in a scenario YAML): bounds on one metric of the scenario's result,
// by its key in results.json ("red_light@full"; a bare name such as `red_light` means its
// "@full" key). `regress` reports a failed check as a finding. The metric's name is checked
// against the registry (sim/score/metrics.hpp) by the commands, before they run anything.
struct ScenarioCheck {
  std::string metric;        // the key, "<name>@<horizon>"
  std::optional<double> min;  // the value must be >= min
  std::optional<double> max;  // the value must be <= max
  int line = 0;               // of the check in the scenario file, for messages
};

struct Scenario {
  std::string name;  // also a file name: see file_name_problem() in sim/world/io.hpp
  std::string file;                  // the YAML it came from (absolute), for messages
  std::string network;               // .net.xml, absolute
  std::vector<std::string> routes;   // route/trip files, absolute
  std::vector<std::string> additional;  // SUMO additional files (e.g. signal programs), absolute
  double duration_s = 30.0;             // s of scenario clock, counted from the ego's first tick,
                                        // in (0, kMaxScenarioDurationS]
  double step_length_s = 0.1;        // s per tick
  int seed = 1;                      // SUMO --seed
  EgoSpec ego;
  Background background = Background::reactive;
  std::vector<std::string> sumo_args;  // extra SUMO options, appended last
  std::vector<ScenarioCheck> checks;   // ordered by metric key

  // Throws bevsim::Error naming the file and field of the first problem.
  void validate() const;
  // True when sumo_args sets the SUMO option `name` ("--x", as "--x v" or "--x=v").
  bool sets_sumo_option(const std::string& name) const;
};

// Every value in a scenario's sumo_args (the word after an option, the part after `=`, each item
// of a comma-separated list): what SUMO may write to, since no list of SUMO's output options is
// complete (synonyms, `--device.*.output`).
std::vector<std::string> sumo_arg_values(const Scenario& s);
// An output that an additional file asks SUMO to write (a detector's or edgeData's `file=`):
// the value as written, the additional file that holds it, and the path SUMO opens (relative
// values are from the additional file's folder).
struct AdditionalOutput {
  std::string value, additional, path;
};
std::vector<AdditionalOutput> additional_outputs(const Scenario& s);
// Throws bevsim::Error "`<value>` is also <what> (<path>); ..." when a value of s.sumo_args names
// one of `files` (compared as SUMO would resolve it, from the working folder), or an output of
// an additional file does.
void check_sumo_values_spare(const Scenario& s, const std::vector<NamedPath>& files);

// The option name of a SUMO argument: "--x=v" and "--x" are both "--x".
std::string sumo_option_name(const std::string& arg);

// One unit of work: a scenario with the seed to run it under.
struct SuiteItem {
  Scenario scenario;
  int seed = 1;
};

struct Suite {
  std::string name;
  std::string file;
  std::vector<SuiteItem> items;  // ordered by scenario name, then seed
};

// Reads and validates one scenario file. Besides each field, it checks that the ego's edges
// (`from`, `to`, `route`) are edges of the network, so that a typo is reported with its line.
Scenario load_scenario(const std::string& path);

// Reads a suite file, or a single scenario file as a suite of one. A suite lists
// `scenarios:` (paths or glob patterns, relative to the suite file; a file matched twice counts
// once) and optional `seeds:` (default: each scenario's own seed; no seed twice) and `duration_s:`
// (overrides every scenario's). Two scenario files with the same `name` are an error, since
// their outputs would overwrite each other.
Suite load_suite(const std::string& path);

// The ids of the normal (not internal) edges of a SUMO .net.xml, sorted. Throws bevsim::Error
// naming the file when it cannot be read or has no edge.
std::vector<std::string> network_edge_ids(const std::string& network_path);

}  // namespace bevsim
