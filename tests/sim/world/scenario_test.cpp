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
      {"network_not_found", "name: x\nnetwork: nowhere.net.xml\n" + ego, ":2: network: file not found"},
      {"route_not_found", "name: x\n" + net + "routes: [gone.xml]\n" + ego, ":3: routes: file not found"},
      {"negative_duration", "name: x\n" + net + "duration_s: -4\n" + ego, "duration_s: must be a positive"},
      {"duration_not_a_number", "name: x\n" + net + "duration_s: long\n" + ego,
       ":3: duration_s: cannot read 'long' as a number"},
      {"seed_not_an_integer", "name: x\n" + net + "seed: 1.5\n" + ego, ":3: seed: cannot read '1.5' as an integer"},
      {"unknown_field", "name: x\n" + net + "durashun_s: 4\n" + ego, ":3: durashun_s: unknown field"},
      {"missing_ego", "name: x\n" + net, "ego: missing"},
      {"ego_route_and_od", "name: x\n" + net + "ego:\n  route: [a]\n  from: b\n  to: c\n", "ego: give either"},
      {"ego_from_without_to", "name: x\n" + net + "ego:\n  from: b\n", "`from:` and `to:` go together"},
      {"ego_unknown_field", "name: x\n" + net + "ego:\n  id: v\n  speed: 3\n", ":5: ego.speed: unknown field"},
      {"bad_background", "name: x\n" + net + ego + "background: frozen\n", ":5: background: must be `reactive` or `replay`"},
      {"owned_sumo_arg", "name: x\n" + net + ego + "sumo_args: [--seed, '4']\n", "sumo_args: `--seed` is set by bevsim"},
      {"bad_step", "name: x\n" + net + ego + "step_length_s: 0\n", "step_length_s: must be in (0, 1]"},
      {"syntax", "name: [x\n", "(syntax)"},
      {"not_a_map", "- a\n- b\n", "(scenario): expected a mapping"},
      {"empty", "", "empty document"},
  };
  for (const BadCase& c : cases) {
    const std::string path = write_temp(std::string(c.label) + ".yaml", c.text);
    const std::string message = error_of(path);
    EXPECT_NE(message.find(path), std::string::npos) << c.label << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.label << ": got `" << message << "`";
  }
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_NE(error_of("/nonexistent/x.yaml").find("/nonexistent/x.yaml: no such file"), std::string::npos);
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

}  // namespace
}  // namespace bevsim
