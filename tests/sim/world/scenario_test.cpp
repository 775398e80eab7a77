// Scenario and suite YAML: a table of bad files, each with the message it must give.
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <filesystem>
#include <fstream>

#include "sim/world/error.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim {
namespace {
namespace fs = std::filesystem;

const std::string kNet = std::string(BEVSIM_SOURCE_DIR) + "/scenarios/intersection/intersection.net.xml";
const std::string kTrips = std::string(BEVSIM_SOURCE_DIR) + "/scenarios/intersection/vehicles.trips.xml";

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = bevsim::test::test_tmp_dir("scenario_test");
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& path, bool suite = false) {
  try {
    if (suite) {
      load_suite(path);
    } else {
      load_scenario(path);
    }
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kGood = "name: ok\nnetwork: " + kNet + "\nroutes: [" + kTrips +
                          "]\nduration_s: 10\nseed: 3\nego:\n  from: left0A0\n  to: A0right0\n  depart_s: 5\n";

TEST(Scenario, ReadsAGoodFile) {
  const Scenario s = load_scenario(write_temp("good.yaml", kGood));
  EXPECT_EQ(s.name, "ok");
  EXPECT_EQ(s.network, kNet);
  ASSERT_EQ(s.routes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.seed, 3);
  EXPECT_FALSE(s.ego.existing);
  EXPECT_EQ(s.ego.from, "left0A0");
  EXPECT_DOUBLE_EQ(s.ego.depart_s, 5.0);
  EXPECT_DOUBLE_EQ(s.step_length_s, 0.1);
  EXPECT_EQ(s.background, Background::reactive);
}

struct BadCase {
  const char* label;
  std::string text;
  std::string expected;  // a substring of the message, which includes file:line: field
};

TEST(Scenario, BadFilesNameFileLineFieldAndReason) {
  const std::string net = "network: " + kNet + "\n";
  const std::string ego = "ego:\n  id: veh1\n";
  const std::vector<BadCase> cases = {
      {"missing_name", net + ego, ":1: name: missing"},
      {"missing_network", "name: x\n" + ego, ":1: network: missing"},
      {"network_not_found", "name: x\nnetwork: nowhere.net.xml\n" + ego,
       ":2: network: file not found"},
      {"route_not_found", "name: x\n" + net + "routes: [gone.xml]\n" + ego,
       ":3: routes: file not found"},
      {"negative_duration", "name: x\n" + net + "duration_s: -4\n" + ego,
       ":3: duration_s: must be in (0, 3600] s, not -4"},
      {"duration_not_a_number", "name: x\n" + net + "duration_s: long\n" + ego,
       ":3: duration_s: cannot read 'long' as a number"},
      {"seed_not_an_integer", "name: x\n" + net + "seed: 1.5\n" + ego,
       ":3: seed: cannot read '1.5' as an integer"},
      {"unknown_field", "name: x\n" + net + "durashun_s: 4\n" + ego,
       ":3: durashun_s: unknown field"},
      {"missing_ego", "name: x\n" + net, "ego: missing"},
      {"ego_route_and_od", "name: x\n" + net + "ego:\n  route: [a]\n  from: b\n  to: c\n",
       "ego: give either"},
      {"ego_from_without_to", "name: x\n" + net + "ego:\n  from: b\n",
       "`from:` and `to:` go together"},
      {"ego_unknown_field", "name: x\n" + net + "ego:\n  id: v\n  speed: 3\n",
       ":5: ego.speed: unknown field"},
      {"bad_background", "name: x\n" + net + ego + "background: frozen\n",
       ":5: background: must be `reactive` or `replay`"},
      {"owned_sumo_arg", "name: x\n" + net + ego + "sumo_args: [--seed, '4']\n",
       "sumo_args: `--seed` is set by bevsim"},
      {"bad_step", "name: x\n" + net + ego + "step_length_s: 0\n",
       "step_length_s: must be in (0, 1]"},
      {"syntax", "name: [x\n", "(syntax)"},
      // Names become file names: nothing that leaves the output folder or makes subfolders.
      {"name_escapes", "name: '../../../x'\n" + net + ego,
       ":1: name: `../../../x` must not start with `.`"},
      {"name_with_slash", "name: a/b\n" + net + ego, ":1: name: `a/b` holds `/`"},
      {"name_empty", "name: ''\n" + net + ego, ":1: name: `` must not be empty"},
      {"duplicate_key", "name: x\n" + net + "name: y\n" + ego,
       ":3: name: duplicate key (first given at line 1)"},
      {"duplicate_nested_key", "name: x\n" + net + "ego:\n  id: a\n  id: b\n",
       ":5: ego.id: duplicate key"},
      {"key_is_a_list", "name: x\n" + net + ego + "? [a, b]\n: 1\n", "a key must be a plain name"},
      {"depart_too_late",
       "name: x\n" + net + "ego:\n  from: left0A0\n  to: A0right0\n  depart_s: 1e9\n",
       ":6: ego.depart_s: must be in [0, 3600] s of SUMO time, not 1e9"},
      {"depart_nan",
       "name: x\n" + net + "ego:\n  from: left0A0\n  to: A0right0\n  depart_s: .nan\n",
       ":6: ego.depart_s: '.nan' is not a finite number"},
      {"duration_huge", "name: x\n" + net + "duration_s: 1e300\n" + ego,
       ":3: duration_s: must be in (0, 3600] s"},
      {"duration_below_a_tick", "name: x\n" + net + "duration_s: 0.01\n" + ego,
       ":3: duration_s: is shorter than one tick"},
      {"duration_inf", "name: x\n" + net + "duration_s: .inf\n" + ego,
       ":3: duration_s: '.inf' is not a finite"},
      {"duration_list", "name: x\n" + net + "duration_s: [1]\n" + ego,
       ":3: duration_s: expected a number, not a list"},
      {"seed_negative", "name: x\n" + net + "seed: -5\n" + ego, ":3: seed: must be >= 0, not -5"},
      {"seed_too_big", "name: x\n" + net + "seed: 99999999999\n" + ego,
       ":3: seed: cannot read '99999999999'"},
      {"unknown_to_edge", "name: x\n" + net + "ego:\n  from: left0A0\n  to: nowhere\n",
       ":5: ego.to: edge `nowhere` is not in the network"},
      {"unknown_from_edge", "name: x\n" + net + "ego:\n  from: nowhere\n  to: A0right0\n",
       ":4: ego.from: edge `nowhere` is not in the network"},
      {"unknown_route_edge", "name: x\n" + net + "ego:\n  route: [left0A0, nowhere]\n",
       "ego.route: edge `nowhere`"},
      {"network_is_a_folder",
       "name: x\nnetwork: " + std::string(BEVSIM_SOURCE_DIR) + "/scenarios\n" + ego,
       ":2: network: not a file"},
      {"random_sumo_arg", "name: x\n" + net + ego + "sumo_args: [--random]\n",
       "sumo_args: `--random` is set by bevsim"},
      {"owned_sumo_arg_with_value", "name: x\n" + net + ego + "sumo_args: ['--net-file=a.xml']\n",
       "sumo_args: `--net-file=a.xml` is set by bevsim"},
      {"ego_not_a_map", "name: x\n" + net + "ego: veh1\n", "ego: expected a mapping"},
      {"not_a_map", "- a\n- b\n", "(scenario): expected a mapping"},
      // checks: (the metric names are checked against the registry by the commands, see
      // tests/sim/score/behaviour_test.cpp and tests/tools/bad_input_test.cpp).
      {"check_bound_not_a_number", "name: x\n" + net + ego + "checks:\n  red_light: {max: none}\n",
       ":6: checks.red_light.max: cannot read 'none' as a number"},
      {"check_unknown_bound", "name: x\n" + net + ego + "checks:\n  red_light: {most: 0}\n",
       ":6: checks.red_light.most: unknown field"},
      {"check_without_bound", "name: x\n" + net + ego + "checks:\n  red_light: {}\n",
       ":6: checks.red_light: give `min:`, `max:` or both"},
      {"check_min_above_max", "name: x\n" + net + ego + "checks:\n  progress: {min: 5, max: 1}\n",
       ":6: checks.progress: min is above max"},
      {"check_not_a_map", "name: x\n" + net + ego + "checks:\n  red_light: 0\n",
       ":6: checks.red_light: expected a mapping"},
      {"check_twice", "name: x\n" + net + ego + "checks:\n  red_light: {max: 0}\n  red_light@full: {max: 1}\n",
       ":7: checks.red_light@full: the metric red_light@full is checked twice"},
      {"checks_a_list", "name: x\n" + net + ego + "checks: [red_light]\n", ":5: checks: expected a mapping"},
      {"empty", "", "empty document"},
  };
  for (const BadCase& c : cases) {
    const std::string path = write_temp(std::string(c.label) + ".yaml", c.text);
    const std::string message = error_of(path);
    EXPECT_NE(message.find(path), std::string::npos) << c.label << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.label << ": got `" << message << "`";
  }
}

TEST(Scenario, ReadsChecksAsMetricKeysWithBounds) {
  const Scenario s = load_scenario(write_temp(
      "checks.yaml", kGood + "checks:\n  red_light: {max: 0}\n  progress@full: {min: 10.5}\n  CR@4s: {min: 0, max: 0}\n"));
  ASSERT_EQ(s.checks.size(), 3u);  // by key
  EXPECT_EQ(s.checks[0].metric, "CR@4s");
  EXPECT_EQ(*s.checks[0].min, 0.0);
  EXPECT_EQ(s.checks[1].metric, "progress@full");
  EXPECT_EQ(*s.checks[1].min, 10.5);
  EXPECT_FALSE(s.checks[1].max);
  EXPECT_EQ(s.checks[2].metric, "red_light@full");
  EXPECT_EQ(*s.checks[2].max, 0.0);
  EXPECT_EQ(s.checks[2].line, 11);
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_NE(error_of("/nonexistent/x.yaml").find("/nonexistent/x.yaml: no such file"), std::string::npos);
  const std::string folder = bevsim::test::test_tmp_dir("scenario_test").string();
  EXPECT_NE(error_of(folder).find(folder + ": is a folder, not a YAML file"), std::string::npos)
      << error_of(folder);
}

TEST(Scenario, NetworkEdgeIdsAreTheNormalEdges) {
  const std::vector<std::string> ids = network_edge_ids(kNet);
  EXPECT_TRUE(std::binary_search(ids.begin(), ids.end(), "left0A0"));
  EXPECT_TRUE(std::binary_search(ids.begin(), ids.end(), "A0right0"));
  for (const std::string& id : ids) EXPECT_NE(id[0], ':') << "internal edge " << id;
  EXPECT_THROW(network_edge_ids(kTrips), Error);  // not a network
}

TEST(Suite, ExpandsScenariosTimesSeedsInOrder) {
  write_temp("b.yaml", "name: b\nnetwork: " + kNet + "\nego:\n  id: v\n");
  write_temp("a.yaml", "name: a\nnetwork: " + kNet + "\nego:\n  id: v\nseed: 9\n");
  const Suite suite = load_suite(write_temp("suite.yaml", "name: s\nscenarios: [b.yaml, a.yaml]\nseeds: [2, 1]\n"));
  ASSERT_EQ(suite.items.size(), 4u);
  EXPECT_EQ(suite.items[0].scenario.name, "a");
  EXPECT_EQ(suite.items[0].seed, 1);
  EXPECT_EQ(suite.items[1].seed, 2);
  EXPECT_EQ(suite.items[3].scenario.name, "b");
  // Without `seeds:` each scenario keeps its own.
  const Suite own = load_suite(write_temp("own.yaml", "scenarios: [a.yaml]\nduration_s: 3\n"));
  ASSERT_EQ(own.items.size(), 1u);
  EXPECT_EQ(own.items[0].seed, 9);
  EXPECT_DOUBLE_EQ(own.items[0].scenario.duration_s, 3.0);
}

TEST(Suite, GlobsAndErrors) {
  write_temp("b.yaml", "name: b\nnetwork: " + kNet + "\nego:\n  id: v\n");
  write_temp("a.yaml", "name: a\nnetwork: " + kNet + "\nego:\n  id: v\n");
  const Suite globbed = load_suite(write_temp("glob.yaml", "scenarios: ['[ab].yaml']\n"));
  EXPECT_EQ(globbed.items.size(), 2u);
  EXPECT_NE(error_of(write_temp("noglob.yaml", "scenarios: ['zz*.yaml']\n"), true).find("glob matches no file"),
            std::string::npos);
  EXPECT_NE(error_of(write_temp("badseed.yaml", "scenarios: [a.yaml]\nseeds: [x]\n"), true).find(":2: seeds:"),
            std::string::npos);
  EXPECT_NE(error_of(write_temp("empty_list.yaml", "scenarios: []\n"), true).find("at least one"), std::string::npos);
  // A single scenario file is a suite of one.
  EXPECT_EQ(load_suite(write_temp("single.yaml", kGood)).items.size(), 1u);
}

TEST(Suite, RefusesWhatWouldRunOrWriteTwice) {
  write_temp("a.yaml", "name: a\nnetwork: " + kNet + "\nego:\n  id: v\n");
  write_temp("a2.yaml", "name: a\nnetwork: " + kNet + "\nego:\n  id: w\n");
  std::string msg =
      error_of(write_temp("twice_seed.yaml", "scenarios: [a.yaml]\nseeds: [1, 2, 1]\n"), true);
  EXPECT_NE(msg.find("twice_seed.yaml:2: seeds: seed 1 is listed twice"), std::string::npos) << msg;
  msg = error_of(write_temp("same_name.yaml", "scenarios: [a.yaml, a2.yaml]\n"), true);
  EXPECT_NE(msg.find("same_name.yaml:1: scenarios: two scenarios are named `a`"), std::string::npos)
      << msg;
  msg = error_of(write_temp("long.yaml", "scenarios: [a.yaml]\nduration_s: 1e300\n"), true);
  EXPECT_NE(msg.find("long.yaml:2: duration_s: must be in (0, 3600] s"), std::string::npos) << msg;
  msg = error_of(write_temp("dup_key.yaml", "scenarios: [a.yaml]\nseeds: [1]\nseeds: [2]\n"), true);
  EXPECT_NE(msg.find("dup_key.yaml:3: seeds: duplicate key"), std::string::npos) << msg;
  // The same file matched twice (a glob and its name) runs once.
  EXPECT_EQ(
      load_suite(write_temp("overlap.yaml", "scenarios: [a.yaml, '[a].yaml']\n")).items.size(), 1u)
      << "a.yaml named twice is one scenario";
}

}  // namespace
}  // namespace bevsim
