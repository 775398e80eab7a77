// The bad-input suite: one table of hostile inputs to every command and every file format, each
// with the exit code it must give and the fragments its message must hold (the file, field or
// flag at fault, and why). A case passes only with that exit code: a crash (a signal), a silent
// acceptance (exit 0) or a wrong code fails it. Most cases fail before SUMO starts; the few that
// need a run or a log are at the end. Fixtures: tests/tools/fixtures/bad/ (good inputs the cases
// start from); bad variants are written into each case's scratch folder.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/log/log.hpp"
#include "sim/world/io.hpp"
#include "tests/support/log_edit.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const std::string kRoot = BEVSIM_SOURCE_DIR;
const std::string kFixtures = kRoot + "/tests/tools/fixtures/bad";

// ---- inputs the cases write -----------------------------------------------------------------

const std::string kNet = "{root}/scenarios/redlight_queue/redlight_queue.net.xml";
const std::string kTrips = "{root}/scenarios/redlight_queue/queue.trips.xml";
const std::string kIntersection = "{root}/scenarios/intersection/intersection.net.xml";

// A scenario on the red-light queue: `head` replaces the name line, `tail` is appended.
std::string scenario(const std::string& head = "name: s", const std::string& tail = "") {
  return head + "\nnetwork: " + kNet + "\nroutes: [" + kTrips +
         "]\nduration_s: 2\nego:\n  id: ego\n" + tail;
}
// A scenario on the intersection whose ego bevsim adds: `ego` is the ego mapping's body.
std::string od_scenario(const std::string& ego) {
  return "name: od\nnetwork: " + kIntersection + "\nego:\n" + ego;
}

// The fixture results document, edited.
std::string results(const std::function<void(json&)>& edit) {
  json doc = json::parse(bevsim::read_file(kFixtures + "/results.json"));
  edit(doc);
  return doc.dump(2);
}

// A prediction.json of one scene, as `bevsim predict` writes it: `strip` (none when empty) and
// the model's IoU@1s.
std::string prediction_json(const std::string& strip, double model_iou = 0.5) {
  json scores = {{"IoU@1s", model_iou}, {"MSE@1s", 0.01}, {"SignalIoU@1s", 1.0}};
  json scene = {{"scenario", "s"}, {"seed", 1}, {"t0_tick", 7},
                {"metrics", {{"model", scores}, {"copy_last", scores}, {"cv", scores}}}};
  if (!strip.empty()) scene["strip"] = strip;
  json summary = {{"scenes", 1}, {"model", {{"IoU@1s", 0.5}}}};
  return json{{"format", "bevsim-prediction-1"}, {"suite", "s"}, {"model", "m.pt"}, {"actions", "logged"},
              {"horizon_s", 1.0}, {"horizons_s", {1.0}}, {"methods", {"model", "copy_last", "cv"}},
              {"scenes", {scene}}, {"summary", summary}}
      .dump(2);
}

// ---- logs -----------------------------------------------------------------------------------

using bevsim::test::exec_sql;

// A log of one run of 80 frames (8 s) on the red-light queue's network: the ego drives east at
// 10 m/s past one parked car. One scene, the ego's.
void write_log(const std::string& path) {
  const std::string net = kRoot + "/scenarios/redlight_queue/redlight_queue.net.xml";
  bevsim::LogWriter writer = bevsim::LogWriter::open(path);
  writer.begin_run({"bad_log", 1, net, bevsim::file_hash(net), 0.1});
  for (int i = 0; i < 80; ++i) {
    bevsim::Frame f;
    f.t = 0.1 * i;
    f.ego.id = "ego";
    f.ego.pose = {10.0 + 1.0 * i, 0.0, 0.0};
    f.ego.speed = 10.0;
    f.ego.length = 4.5;
    f.ego.width = 1.8;
    bevsim::Actor parked = f.ego;
    parked.id = "parked";
    parked.pose = {60.0, 5.0, 0.0};
    parked.speed = 0.0;
    f.actors.push_back(parked);
    writer.add_frame(f);
  }
  writer.add_scene({"ego", 0, 79, {"left0A0", "A0right0"}});
  writer.commit_run();
}

// ---- the table ------------------------------------------------------------------------------

struct Case {
  using Files = std::map<std::string, std::string>;
  using Setup = std::function<void(const std::string& dir)>;
  Case(std::string name, std::string args, int exit_code, std::vector<std::string> fragments,
       Files files = {}, Setup setup = {})
      : name(std::move(name)),
        args(std::move(args)),
        exit_code(exit_code),
        fragments(std::move(fragments)),
        files(std::move(files)),
        setup(std::move(setup)) {}

  std::string name;  // the gtest name: [A-Za-z0-9_]
  std::string args;  // after `bevsim`; {root}, {fx} (fixtures/bad), {dir} (this case's folder)
  int exit_code;
  std::vector<std::string> fragments;  // each must be in the output (placeholders too)
  Files files;                         // written into {dir} first
  Setup setup;                         // more set-up, after the files
};

std::string substitute(std::string text, const std::string& dir);

std::vector<Case> cases() {
  const std::string run = "run --out {dir}/out ";
  const std::string regress = "regress {fx}/suite.yaml --policy expert --out {dir}/out ";
  // Each case: name, command line, exit code, message fragments[, files to write[, set-up]].
  std::vector<Case> c = {
      // ---- the command line -------------------------------------------------------------------
      {"UnknownCommandHelp", "fine-tune --help", 2, {"unknown command `bevsim fine-tune`", "run"}},
      {"UnknownCommand", "frobnicate x", 2, {"unknown command `bevsim frobnicate`"}},
      {"UnknownLogsCommand", "logs frob x.db", 2, {"unknown command `bevsim logs frob`", "info"}},
      {"NoCommand", "", 2, {"subcommand"}},
      {"RunWithoutInput", "run", 2, {"input", "required"}},
      {"UnknownOption", run + "{fx}/scenario.yaml --bogus 3", 2, {"--bogus"}},
      {"JobsZero",
       run + "{fx}/scenario.yaml -j 0",
       2,
       {"--jobs: must be an integer in [1, 1024], not `0`"}},
      {"JobsHuge",
       run + "{fx}/scenario.yaml -j 99999999999999999999",
       2,
       {"--jobs: must be an integer in [1, 1024]"}},
      {"JobsText", run + "{fx}/scenario.yaml -j two", 2, {"--jobs", "`two`"}},
      {"DurationNegative",
       run + "{fx}/scenario.yaml --duration -5",
       2,
       {"--duration: must be 0 or in [0.1, 3600] s"}},
      {"DurationNan",
       run + "{fx}/scenario.yaml --duration nan",
       2,
       {"--duration: must be 0 or in", "`nan`"}},
      {"DurationInf",
       run + "{fx}/scenario.yaml --duration inf",
       2,
       {"--duration: must be 0 or in", "`inf`"}},
      {"DurationHuge",
       run + "{fx}/scenario.yaml --duration 1e300",
       2,
       {"--duration: must be 0 or in [0.1, 3600] s"}},
      {"DurationTiny",
       run + "{fx}/scenario.yaml --duration 1e-300",
       2,
       {"--duration: must be 0 or in [0.1, 3600] s (at least a tick), not `1e-300`"}},
      {"DeviceUnknown",
       run + "{fx}/scenario.yaml --device tpu",
       2,
       {"--device: must be cpu, cuda or cuda:N (N from 0 to 9999), not `tpu`"}},
      {"SeedNegative",
       run + "{fx}/scenario.yaml --seed -5",
       2,
       {"--seed: must be an integer in [0, 2147483647]"}},
      {"TimeoutNegative",
       run + "{fx}/scenario.yaml --timeout -1",
       2,
       {"--timeout: must be a number in [0, 604800] s"}},
      {"TimeoutNan", run + "{fx}/scenario.yaml --timeout nan", 2, {"--timeout: must be a number"}},
      {"DecideEveryZero",
       run + "{fx}/scenario.yaml --decide-every 0",
       2,
       {"--decide-every: must be an integer in [1, 1000]"}},
      {"DecideEveryWithGpt",
       run + "{fx}/scenario.yaml --policy gpt:{root}/agent/models/bevgpt-small.pt --decide-every 5",
       2,
       {"--decide-every: a gpt policy decides every tick"}},
      {"UnknownPolicy",
       run + "{fx}/scenario.yaml --policy nonsense",
       2,
       {"--policy: unknown policy `nonsense`"}},
      {"GptWithoutModel",
       run + "{fx}/scenario.yaml --policy gpt:",
       2,
       {"--policy: `gpt:` needs a model file"}},
      {"GptMissingModel",
       run + "{fx}/scenario.yaml --policy gpt:{dir}/none.pt",
       2,
       {"{dir}/none.pt: no such model file"}},
      {"GptModelIsAFolder",
       run + "{fx}/scenario.yaml --policy gpt:{dir}",
       2,
       {"{dir}: is a folder, not a model"}},
      {"ShardOutOfRange", run + "{fx}/scenario.yaml --shard 3/2", 2, {"--shard: need 1 <= i <= n"}},
      {"ShardText", run + "{fx}/scenario.yaml --shard half", 2, {"--shard: expected i/n"}},
      {"InputIsAFolder", run + "{fx}", 2, {"input", "is a folder, not a file"}},
      {"InputIsTheOutsResults",
       "run {dir}/o/results.json --out {dir}/o",
       2,
       {"--out's results.json: {dir}/o/results.json is also the input"},
       {{"o/results.json", "name: x\n"}}},
      {"InputMissing", run + "{dir}/none.yaml", 2, {"no such file: {dir}/none.yaml"}},
      {"OutIsAFile",
       "run {fx}/scenario.yaml --out {fx}/results.json",
       2,
       {"--out: {fx}/results.json: exists and is not a folder"}},
      {"OutUnderAFile",
       "run {fx}/scenario.yaml --out {fx}/results.json/sub",
       2,
       {"--out: {fx}/results.json/sub: cannot create"}},

      // ---- scenario YAML (through `bevsim run`) -------------------------------------------------
      {"NameEscapesOut",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:1: name: `../../../x` must not start with `.`"},
       {{"s.yaml", scenario("name: '../../../x'")}}},
      {"CheckUnknownMetric",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:8: checks.wobble@full:", "wobble"},
       {{"s.yaml", scenario("name: s", "checks:\n  wobble: {max: 1}\n")}}},
      {"CheckOpenLoopMetric",
       "regress {dir}/s.yaml --policy expert --out {dir}/out --baseline {dir}/b.json --update-baseline",
       2,
       {"{dir}/s.yaml:8: checks.ADE@1s:", "open-loop"},
       {{"s.yaml", scenario("name: s", "checks:\n  ADE@1s: {max: 1}\n")}}},
      {"CheckBoundNotANumber",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:8: checks.red_light.max: cannot read 'zero' as a number"},
       {{"s.yaml", scenario("name: s", "checks:\n  red_light: {max: zero}\n")}}},
      {"CheckUnknownBound",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:8: checks.red_light.below: unknown field"},
       {{"s.yaml", scenario("name: s", "checks:\n  red_light: {below: 1}\n")}}},
      {"PredictHorizonTooLong",
       "predict {fx}/scenario.yaml --model {root}/agent/models/bevgpt-small.pt --out {dir}/p --horizon-s 7",
       2,
       {"--horizon-s: must be a number in [0.5, 6] s"}},
      {"PredictModelMissing",
       "predict {fx}/scenario.yaml --model {dir}/none.pt --out {dir}/p",
       2,
       {"--model", "{dir}/none.pt"}},
      {"PredictModelNotACheckpoint",
       "predict {fx}/scenario.yaml --model {fx}/results.json --out {dir}/p",
       2,
       {"{fx}/results.json"}},
      {"PredictBadActions",
       "predict {fx}/scenario.yaml --model {root}/agent/models/bevgpt-small.pt --out {dir}/p --actions dream",
       2,
       {"--actions", "dream"}},
      {"NameMakesSubfolders",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:1: name: `a/b` holds `/`"},
       {{"s.yaml", scenario("name: a/b")}}},
      {"NameEmpty",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:1: name: `` must not be empty"},
       {{"s.yaml", scenario("name: ''")}}},
      {"NameMissing",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: name: missing"},
       {{"s.yaml", scenario("# no name")}}},
      {"NameIsAList",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:1: name: expected a string, not a list"},
       {{"s.yaml", scenario("name: [a]")}}},
      {"DuplicateKey",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: name: duplicate key (first given at line 1)"},
       {{"s.yaml", scenario("name: s", "name: t\n")}}},
      {"DuplicateNestedKey",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: ego.id: duplicate key (first given at line 6)"},
       {{"s.yaml", scenario("name: s", "  id: other\n")}}},
      {"KeyIsAList",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7:", "a key must be a plain name"},
       {{"s.yaml", scenario("name: s", "? [a, b]\n: 1\n")}}},
      {"DepartHangs",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:6: ego.depart_s: must be in [0, 3600] s of SUMO time, not 1e9"},
       {{"s.yaml", od_scenario("  from: left0A0\n  to: A0right0\n  depart_s: 1e9\n")}}},
      {"DepartNegative",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:6: ego.depart_s: must be in [0, 3600]"},
       {{"s.yaml", od_scenario("  from: left0A0\n  to: A0right0\n  depart_s: -1\n")}}},
      {"DepartNan",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:6: ego.depart_s: '.nan' is not a finite number"},
       {{"s.yaml", od_scenario("  from: left0A0\n  to: A0right0\n  depart_s: .nan\n")}}},
      {"DurationFieldHuge",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: duration_s: must be in (0, 3600] s, not 1e300"},
       {{"s.yaml", "name: s\nduration_s: 1e300\nnetwork: " + kNet + "\nego:\n  id: ego\n"}}},
      {"DurationFieldNegative",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: duration_s: must be in (0, 3600] s, not -4"},
       {{"s.yaml", "name: s\nduration_s: -4\nnetwork: " + kNet + "\nego:\n  id: ego\n"}}},
      {"DurationFieldInf",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: duration_s: '.inf' is not a finite number"},
       {{"s.yaml", "name: s\nduration_s: .inf\nnetwork: " + kNet + "\nego:\n  id: ego\n"}}},
      {"DurationFieldText",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: duration_s: cannot read 'long' as a number"},
       {{"s.yaml", "name: s\nduration_s: long\nnetwork: " + kNet + "\nego:\n  id: ego\n"}}},
      {"DurationFieldShorterThanATick",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: duration_s: is shorter than one tick"},
       {{"s.yaml", "name: s\nduration_s: 0.01\nnetwork: " + kNet + "\nego:\n  id: ego\n"}}},
      {"SeedFieldNegative",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: seed: must be >= 0, not -5"},
       {{"s.yaml", scenario("name: s", "seed: -5\n")}}},
      {"SeedFieldFraction",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: seed: cannot read '1.5' as an integer"},
       {{"s.yaml", scenario("name: s", "seed: 1.5\n")}}},
      {"SeedFieldTooBig",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: seed: cannot read '99999999999' as an integer"},
       {{"s.yaml", scenario("name: s", "seed: 99999999999\n")}}},
      {"StepZero",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: step_length_s: must be in (0, 1] s"},
       {{"s.yaml", scenario("name: s", "step_length_s: 0\n")}}},
      {"UnknownField",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: durashun_s: unknown field"},
       {{"s.yaml", scenario("name: s", "durashun_s: 4\n")}}},
      {"EgoMissing",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:1: ego: missing"},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\n"}}},
      {"EgoNotAMapping",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:3: ego: expected a mapping"},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\nego: ego\n"}}},
      {"EgoUnknownToEdge",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:5: ego.to: edge `nowhere` is not in the network"},
       {{"s.yaml", od_scenario("  from: left0A0\n  to: nowhere\n")}}},
      {"EgoUnknownFromEdge",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:4: ego.from: edge `nowhere` is not in the network"},
       {{"s.yaml", od_scenario("  from: nowhere\n  to: A0right0\n")}}},
      {"EgoUnknownRouteEdge",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:4: ego.route: edge `nowhere` is not in the network"},
       {{"s.yaml", od_scenario("  route: [left0A0, nowhere]\n")}}},
      {"EgoFromWithoutTo",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:4: ego: `from:` and `to:` go together"},
       {{"s.yaml", od_scenario("  from: left0A0\n")}}},
      {"NetworkMissing",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: network: file not found"},
       {{"s.yaml", "name: s\nnetwork: none.net.xml\nego:\n  id: ego\n"}}},
      {"NetworkIsAFolder",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:2: network: not a file"},
       {{"s.yaml", "name: s\nnetwork: .\nego:\n  id: ego\n"}}},
      {"NetworkNotANetwork",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml", "not a SUMO network (no <edge> element)"},
       {{"s.yaml", "name: s\nnetwork: s.yaml\nego:\n  from: a\n  to: b\n"}}},
      {"RoutesMissing",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:3: routes: file not found"},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\nroutes: [none.xml]\nego:\n  id: ego\n"}}},
      {"BackgroundUnknown",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: background: must be `reactive` or `replay`, not `frozen`"},
       {{"s.yaml", scenario("name: s", "background: frozen\n")}}},
      {"SumoArgSeed",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: sumo_args: `--seed` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--seed, '4']\n")}}},
      {"SumoArgRandom",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:7: sumo_args: `--random` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--random]\n")}}},
      {"SumoArgWithValue",
       run + "{dir}/s.yaml",
       2,
       {"sumo_args: `--net-file=x.xml` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: ['--net-file=x.xml']\n")}}},
      {"YamlSyntax",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:3: (syntax): end of sequence flow not found"},
       {{"s.yaml", "name: s\nnetwork: [x\n"}}},
      {"YamlEmpty",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:1: (file): empty document"},
       {{"s.yaml", "# nothing\n"}}},
      {"YamlList",
       run + "{dir}/s.yaml",
       2,
       {"s.yaml:1: (file): expected a mapping (a scenario or a suite)"},
       {{"s.yaml", "- a\n- b\n"}}},
      {"ResultsGivenAsScenario", run + "{fx}/results.json", 2, {"results.json", "unknown field"}},

      // ---- suite YAML ---------------------------------------------------------------------------
      {"SuiteSeedTwice",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: seeds: seed 1 is listed twice"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nseeds: [1, 1]\n"}}},
      {"SuiteSeedNegative",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: seeds: must be >= 0, not -1"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nseeds: [-1]\n"}}},
      {"SuiteSeedText",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: seeds: cannot read 'x' as an integer"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nseeds: [x]\n"}}},
      {"SuiteSeedsNotAList",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: seeds: expected a non-empty list"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nseeds: 5\n"}}},
      {"SuiteNoScenarios",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:1: scenarios: must list at least one"},
       {{"suite.yaml", "scenarios: []\n"}}},
      {"SuiteGlobMatchesNothing",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:1: scenarios: glob matches no file"},
       {{"suite.yaml", "scenarios: ['zz*.yaml']\n"}}},
      {"SuiteScenarioMissing",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:1: scenarios: file not found"},
       {{"suite.yaml", "scenarios: [none.yaml]\n"}}},
      {"SuiteScenarioIsAFolder",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:1: scenarios: not a file"},
       {{"suite.yaml", "scenarios: ['{fx}']\n"}}},
      {"SuiteTwoScenariosOneName",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:1: scenarios: two scenarios are named `s`"},
       {{"suite.yaml", "scenarios: [a.yaml, b.yaml]\n"},
        {"a.yaml", scenario()},
        {"b.yaml", scenario()}}},
      {"SuiteDurationHuge",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: duration_s: must be in (0, 3600] s, not 1e300"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nduration_s: 1e300\n"}}},
      {"SuiteUnknownField",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: seed: unknown field"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nseed: 1\n"}}},
      {"SuiteDuplicateKey",
       run + "{dir}/suite.yaml",
       2,
       {"suite.yaml:2: scenarios: duplicate key"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nscenarios: [{fx}/scenario.yaml]\n"}}},
      {"SuiteBadScenarioNamesIt",
       run + "{dir}/suite.yaml",
       2,
       {"{dir}/a.yaml:1: name: `a/b` holds `/`"},
       {{"suite.yaml", "scenarios: [a.yaml]\n"}, {"a.yaml", scenario("name: a/b")}}},

      // ---- regress: baseline JSON, tolerance YAML, options
      // ----------------------------------------
      {"RegressWithoutBaseline", regress, 2, {"--baseline: required"}},
      {"BaselineMissing",
       regress + "--baseline {dir}/none.json",
       2,
       {"{dir}/none.json: baseline not found"}},
      {"BaselineIsAFolder",
       regress + "--baseline {dir}",
       2,
       {"{dir}: baseline is a folder, not a JSON file"}},
      {"BaselineNotJson",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: baseline is not valid JSON: parse error at line 1, column 12"},
       {{"b.json", "{\"format\": "}}},
      {"BaselineNotAnObject",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: not a bevsim results document"},
       {{"b.json", "[1, 2]"}}},
      {"BaselineIsTheOutsResults",
       regress + "--baseline {dir}/out/results.json",
       2,
       {"--out's results.json: {dir}/out/results.json is also --baseline"},
       {{"out/results.json", results([](json&) {})}}},
      {"BaselineIsTheJunit",
       regress + "--baseline {fx}/results.json --junit {fx}/results.json",
       2,
       {"--junit: {fx}/results.json is also --baseline"}},
      {"BaselineOfOtherSettings",
       regress + "--baseline {dir}/b.json",
       2,
       {"this run: settings.background: \"scenario\" differs from \"replay\" of {dir}/b.json"},
       {{"b.json", results([](json& d) {
           d["settings"] = {{"background", "replay"}, {"decide_every", 1}, {"duration_s", 0.0}};
         })}}},
      {"BaselineEmpty",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios: the baseline has none"},
       {{"b.json", results([](json& d) { d["scenarios"] = json::array(); })}}},
      {"BaselineWithoutFormat",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: format: missing"},
       {{"b.json", results([](json& d) { d.erase("format"); })}}},
      {"BaselineOtherFormat",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: format: \"bevsim-results-0\""},
       {{"b.json", results([](json& d) { d["format"] = "bevsim-results-0"; })}}},
      {"BaselineOtherPolicy",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: policy: the baseline is of policy `cv`, this run of `expert`"},
       {{"b.json", results([](json& d) {
           d["policy"] = "cv";
           for (json& scenario : d["scenarios"]) scenario["policy"] = "cv";
         })}}},
      {"BaselineOtherSuite",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: suite: the baseline is of suite `smoke`"},
       {{"b.json", results([](json& d) { d["suite"] = "smoke"; })}}},
      {"BaselineStringMetric",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: metrics.L2@full: expected a number, got a string (\"0.0\")"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["L2@full"] = "0.0"; })}}},
      {"BaselineStringSeed",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: seed: expected an integer"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["seed"] = "1"; })}}},
      {"BaselineNameless",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: name: missing"},
       {{"b.json", results([](json& d) { d["scenarios"][0].erase("name"); })}}},
      {"BaselineMetricsNotAnObject",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: metrics: expected an object"},
       {{"b.json", results([](json& d) {
           d["scenarios"][0]["metrics"] = json::array({1, 2});
         })}}},
      {"BaselineFailedScenario",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed=1): status: the baseline holds a failed scenario"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["status"] = "failed"; })}}},
      {"BaselineBadStatus",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: status: must be"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["status"] = "great"; })}}},
      {"BaselineScenarioTwice",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[1]: scenario bad_ok seed 1 appears twice"},
       {{"b.json", results([](json& d) { d["scenarios"].push_back(d["scenarios"][0]); })}}},
      {"BaselineEventTimeText",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: events[0].t: expected a number"},
       {{"b.json", results([](json& d) {
           d["scenarios"][0]["events"] = json::array({{{"type", "collision"}, {"t", "soon"}}});
         })}}},
      {"BaselineEventBeforeTheStart",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: events[0].t: expected a time >= 0"},
       {{"b.json", results([](json& d) {
           d["scenarios"][0]["events"] = json::array({{{"type", "collision"}, {"t", -1.0}}});
         })}}},
      {"BaselineOkWithNoTicks",
       regress + "--baseline {dir}/b.json",
       2,
       {"{dir}/b.json: scenarios[0]: ticks: 0 on an ok scenario"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["ticks"] = 0; })}}},
      {"UpdateBaselineWithShard",
       regress + "--update-baseline --baseline {dir}/b.json --shard 1/2",
       2,
       {"--update-baseline: not with --shard"}},
      {"UpdateBaselineWithoutFile",
       regress + "--update-baseline",
       2,
       {"--update-baseline: give --baseline FILE"}},
      {"AllowNewWhenUpdating",
       regress + "--update-baseline --baseline {dir}/b.json --allow-new",
       2,
       {"--allow-new: only applies"}},
      {"JunitIsAFolder",
       regress + "--baseline {fx}/results.json --junit {dir}",
       2,
       {"--junit: {dir}: is a folder"}},
      {"ToleranceMissing",
       regress + "--baseline {fx}/results.json --tolerance {dir}/none.yaml",
       2,
       {"--tolerance", "no such file: {dir}/none.yaml"}},
      {"ToleranceNegative",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:1: default.abs: must be >= 0, not -1"},
       {{"t.yaml", "default: {abs: -1}\n"}}},
      {"ToleranceNan",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:1: default.rel: '.nan' is not a finite number"},
       {{"t.yaml", "default: {rel: .nan}\n"}}},
      {"ToleranceBetterList",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:2: metrics.CR@*.better: expected a string, not a list"},
       {{"t.yaml", "metrics:\n  \"CR@*\": {better: [up]}\n"}}},
      {"ToleranceBetterSideways",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:1: default.better: must be `higher` or `lower`, not `sideways`"},
       {{"t.yaml", "default: {better: sideways}\n"}}},
      {"ToleranceUnknownField",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:1: defaults: unknown field"},
       {{"t.yaml", "defaults: {abs: 1}\n"}}},
      {"ToleranceDuplicateRule",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:3: metrics.CR@*: duplicate key"},
       {{"t.yaml", "metrics:\n  \"CR@*\": {abs: 0}\n  \"CR@*\": {abs: 1}\n"}}},
      {"ToleranceMetricsList",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:1: metrics: expected a mapping"},
       {{"t.yaml", "metrics: [CR]\n"}}},
      {"ToleranceSyntax",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:", "(syntax)"},
       {{"t.yaml", "default: {abs: 1\nmetrics: {}\n"}}},

      // ---- merge --------------------------------------------------------------------------------
      {"MergeStringMetric",
       "merge {fx}/results.json {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: metrics.L2@full: expected a number, got a string"},
       {{"b.json", results([](json& d) {
           d["scenarios"][0]["name"] = "other";
           d["scenarios"][0]["metrics"]["L2@full"] = "fast";
         })}}},
      // ---- found by the fourth hostile run: merge and report check every metric and setting ----
      {"MergeUnknownMetric",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.bogus@full: unknown metric 'bogus'"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["bogus@full"] = 1.0; })}}},
      {"ReportNonCanonicalMetric",
       "report {dir}/b.json --no-map --out {dir}/r",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.L2@1.0s: metric key 'L2@1.0s' is not "
        "canonical: write 'L2@1s'"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["L2@1.0s"] = 0.5; })}}},
      {"MergeNegativeCount",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.collisions@full: -3.0 is a count, so >= 0"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["collisions@full"] = -3; })}}},
      {"ReportShareAboveOne",
       "report {dir}/b.json --no-map --out {dir}/r",
       2,
       {"metrics.CR@full: 2.0 is a share, so in [0, 1]"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["CR@full"] = 2.0; })}}},
      {"MergeNegativeTicks",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: ticks: expected an integer >= 0, got -5 (scenario bad_ok)"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["ticks"] = -5; })}}},
      {"MergeNegativeCounter",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: counters.planner_fallbacks: expected a number >= 0, got -1"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["counters"]["planner_fallbacks"] = -1; })}}},
      {"MergeNoPolicy",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: policy: missing"},
       {{"b.json", results([](json& d) { d.erase("policy"); })}}},
      {"MergeSettingNotANumber",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: settings.duration_s: expected 0 (each scenario's own) or a duration in [0.1, 3600] s, as "
        "--duration takes, got a string (\"banana\")"},
       {{"b.json", results([](json& d) { d["settings"] = {{"duration_s", "banana"}}; })}}},
      {"ReportUnknownSetting",
       "report {dir}/b.json --no-map --out {dir}/r",
       2,
       {"{dir}/b.json: settings.frobnicate: unknown setting"},
       {{"b.json", results([](json& d) { d["settings"] = {{"frobnicate", {1, 2}}}; })}}},
      {"TrainPresetBesideConfig",
       "train --data {dir}/l.db --preset tiny --config {dir}/c.yaml --out {dir}/m.pt --steps 1",
       2,
       {"--preset excludes --config"},
       {{"c.yaml", "lr: 0.001\n"}}},
      {"TrainEmptyConfig",
       "train --data {dir}/l.db --config {dir}/c.yaml --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/c.yaml:1: model config: empty document"},
       {{"c.yaml", "# nothing\n"}},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"TrainConfigIsADevice",
       "train --data {dir}/l.db --config /dev/null --out {dir}/m.pt --steps 1",
       2,
       {"/dev/null: model config is not a regular file"},
       {},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"MergeOverlap",
       "merge {fx}/results.json {fx}/results.json --out {dir}/m.json",
       2,
       {"scenario bad_ok seed 1 is also in {fx}/results.json"}},
      {"MergeOtherPolicy",
       "merge {fx}/results.json {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: policy: `idm` differs from `expert` of {fx}/results.json"},
       {{"b.json", results([](json& d) {
           d["policy"] = "idm";
           d["scenarios"][0]["name"] = "other";
           for (json& scenario : d["scenarios"]) scenario["policy"] = "idm";
         })}}},
      {"MergeOtherSettings",
       "merge {dir}/a.json {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: settings.duration_s: 40.0 differs from 0.0 of {dir}/a.json"},
       {{"a.json", results([](json& d) {
           d["settings"] = {{"background", "scenario"}, {"decide_every", 1}, {"duration_s", 0.0}};
         })},
        {"b.json", results([](json& d) {
           d["settings"] = {{"background", "scenario"}, {"decide_every", 1}, {"duration_s", 40.0}};
           d["scenarios"][0]["name"] = "other";
         })}}},
      {"MergeSettingsOfOneOnly",
       "merge {dir}/a.json {fx}/results.json --out {dir}/m.json",
       2,
       {"{fx}/results.json: settings: missing, but {dir}/a.json records them"},
       {{"a.json", results([](json& d) {
           d["settings"] = {{"background", "replay"}, {"decide_every", 1}, {"duration_s", 0.0}};
           d["scenarios"][0]["name"] = "other";
         })}}},
      {"ReportInputIsItsOwnReportJson",
       "report {dir}/o/report.json --no-map --out {dir}/o",
       2,
       {"--out's report.json: {dir}/o/report.json is also an input"},
       {{"o/report.json", results([](json&) {})}}},
      {"EvalOpenDataIsTheOutsResults",
       "eval-open --data {dir}/o/results.json --out {dir}/o",
       2,
       {"--out's results.json: {dir}/o/results.json is also --data"},
       {{"o/results.json", "x"}}},
      {"PredictModelIsTheOutsPrediction",
       "predict {fx}/scenario.yaml --model {dir}/o/prediction.json --out {dir}/o",
       2,
       {"--out's prediction.json: {dir}/o/prediction.json is also --model"},
       {{"o/prediction.json", "x"}}},
      {"PlanOutIsTheIn",
       "plan --in {dir}/r.json --out {dir}/./r.json",
       2,
       {"--out: {dir}/./r.json is also --in ({dir}/r.json)"},
       {{"r.json", "{}"}}},
      {"MergeOutIsAFifo",
       "merge {fx}/results.json --out {dir}/fifo.json",
       2,
       {"--out: {dir}/fifo.json: exists and is not a regular file"},
       {},
       [](const std::string& dir) { ::mkfifo((dir + "/fifo.json").c_str(), 0644); }},
      {"RegressJunitIsASuiteMember",
       "regress {dir}/s.yaml --policy cv --baseline {fx}/results.json --junit {dir}/m.yaml --out {dir}/o",
       2,
       {"--junit: {dir}/m.yaml is also the scenario file of scenario bad_ok"},
       {{"s.yaml", "name: bad\nscenarios: [m.yaml]\n"},
        {"m.yaml", "name: bad_ok\nnetwork: {root}/scenarios/redlight_queue/redlight_queue.net.xml\n"
                   "routes: [{root}/scenarios/redlight_queue/queue.trips.xml]\nduration_s: 2\nseed: 1\n"
                   "ego:\n  id: ego\n"}}},
      {"MergeNotJson",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: results file is not valid JSON"},
       {{"b.json", "not json"}}},
      {"MergeInputIsAFolder",
       "merge {dir} --out {dir}/m.json",
       2,
       {"inputs", "is a folder, not a file: {dir}"}},
      {"MergeOutIsAFolder",
       "merge {fx}/results.json --out {dir}",
       2,
       {"--out: {dir}: is a folder, not a file"}},

      // ---- report -------------------------------------------------------------------------------
      {"ReportDifferentScenarios",
       "report {fx}/results.json {dir}/r/results.json --no-map --out {dir}/rep",
       2,
       {"{dir}/r/results.json: its scenarios differ from those of {fx}/results.json",
        "only in the first, e.g. bad_ok seed 1", "--allow-different-scenarios"},
       {{"r/results.json", results([](json& d) { d["scenarios"][0]["name"] = "other"; })}}},
      {"ReportStringMetric",
       "report {dir}/r/results.json --no-map --out {dir}/rep",
       2,
       {"{dir}/r/results.json: scenarios[0]: metrics.CR@full: expected a number, got a string"},
       {{"r/results.json",
         results([](json& d) { d["scenarios"][0]["metrics"]["CR@full"] = "none"; })}}},
      {"ReportStringSummaryMetric",
       "report {dir}/r/results.json --no-map --out {dir}/rep",
       2,
       {"{dir}/r/results.json: summary.metrics.L2@full: expected a number"},
       {{"r/results.json", results([](json& d) { d["summary"]["metrics"]["L2@full"] = "zero"; })}}},
      {"ReportPictureSize",
       "report {fx}/results.json --no-map --out {dir}/rep --picture-size 5",
       2,
       {"--picture-size: must be an integer in [200, 4000], not `5`"}},
      {"ReportOutIsAFile",
       "report {fx}/results.json --no-map --out {fx}/results.json",
       2,
       {"--out: {fx}/results.json: exists and is not a folder"}},
      {"ReportLabelCount",
       "report {fx}/results.json --no-map --out {dir}/rep --label a,b",
       2,
       {"--label: 2 labels for 1"}},
      {"ReportInputIsAFolder",
       "report {dir} --no-map --out {dir}/rep",
       2,
       {"{dir}: results file is a folder, not a JSON file"}},
      {"ReportInputMissing",
       "report {dir}/none.json --no-map --out {dir}/rep",
       2,
       {"{dir}/none.json: results file not found"}},

      // ---- render -------------------------------------------------------------------------------
      {"RenderEveryZero",
       "render {fx}/scenario.yaml --out {dir}/r --every 0",
       2,
       {"--every: must be an integer in [1, 1000000]"}},
      {"RenderScale",
       "render {fx}/scenario.yaml --out {dir}/r --scale 99",
       2,
       {"--scale: must be an integer in [1, 16]"}},
      {"RenderSeedNegative",
       "render {fx}/scenario.yaml --out {dir}/r --seed -1",
       2,
       {"--seed: must be an integer"}},
      {"RenderDurationNegative",
       "render {fx}/scenario.yaml --out {dir}/r --duration -1",
       2,
       {"--duration: must be 0 or in [0.1, 3600] s"}},
      {"RenderBadName",
       "render {dir}/s.yaml --out {dir}/r",
       2,
       {"{dir}/s.yaml:1: name: `a/b` holds `/`"},
       {{"s.yaml", scenario("name: a/b")}}},
      {"RenderSuite",
       "render {fx}/suite.yaml --out {dir}/r",
       2,
       {"suite.yaml:1: (file): this is a suite, not a scenario"}},
      {"RenderOutIsAFile",
       "render {fx}/scenario.yaml --out {fx}/results.json",
       2,
       {"--out: {fx}/results.json: exists"}},

      // ---- record (its options are another engineer's; its input files are the loader's) -------
      {"RecordSeedTwice",
       "record {dir}/suite.yaml --out {dir}/l.db",
       2,
       {"suite.yaml:2: seeds: seed 1 is listed twice"},
       {{"suite.yaml", "scenarios: [{fx}/scenario.yaml]\nseeds: [1, 1]\n"}}},
      {"RecordBadName",
       "record {dir}/s.yaml --out {dir}/l.db",
       2,
       {"{dir}/s.yaml:1: name: `../x` must not start"},
       {{"s.yaml", scenario("name: ../x")}}},

      // ---- logs ---------------------------------------------------------------------------------
      {"LogsInfoMissing",
       "logs info {dir}/none.db",
       2,
       {"{dir}/none.db: cannot open log: no such file"}},
      {"LogsInfoFolder", "logs info {dir}", 2, {"{dir}: cannot open log: not a regular file"}},
      {"LogsInfoJunk",
       "logs info {dir}/junk.db",
       2,
       {"{dir}/junk.db: not a bevsim log: not a SQLite database"},
       {{"junk.db", "this is not a database at all"}}},
      {"LogsInfoForeignDatabase",
       "logs info {dir}/other.db",
       2,
       {"{dir}/other.db: not a bevsim log"},
       {},
       [](const std::string& dir) {
         exec_sql(dir + "/other.db", "CREATE TABLE t(a); INSERT INTO t VALUES (1);");
       }},
      {"LogsInfoOtherVersion",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: log format version 99 is not supported"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE meta SET value = '99' WHERE key = 'format_version'");
       }},
      {"LogsInfoMissingFrames",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: run 1 (scenario bad_log, seed 1) should have 80 frames",
        "but 10 are stored"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db",
                  "DELETE FROM actor_state WHERE frame_id > 10; DELETE FROM frame WHERE id > 10;");
       }},
      {"LogsInfoSceneFrameCount",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: frame_count 10000000 does not match its frames [0, 79]"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE scene SET frame_count = 10000000");
       }},
      {"LogsInfoSceneOutsideRun",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: frames [0, 999] are not inside the run's 80 frames"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE scene SET last_frame = 999, frame_count = 1000");
       }},
      {"LogsInfoTextInOldLog",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: scene.frame_count is TEXT, not INTEGER"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         bevsim::test::make_pre_strict_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE scene SET frame_count = 'many'");
       }},

      // ---- eval-open ----------------------------------------------------------------------------
      {"EvalMaxSamplesNegative",
       "eval-open --data {dir}/l.db --out {dir}/e --max-samples -1",
       2,
       {"--max-samples: must be an integer in [0, 1000000000], not `-1`"}},
      {"EvalStrideZero",
       "eval-open --data {dir}/l.db --out {dir}/e --stride 0",
       2,
       {"--stride: must be an integer in [1, 1000000]"}},
      {"EvalContextZero",
       "eval-open --data {dir}/l.db --out {dir}/e --context 0",
       2,
       {"--context: must be an integer in [1, 1000]"}},
      {"EvalValFraction",
       "eval-open --data {dir}/l.db --out {dir}/e --val-fraction 2",
       2,
       {"--val-fraction: must be a number in [0, 1]"}},
      {"EvalSplit",
       "eval-open --data {dir}/l.db --out {dir}/e --split test",
       2,
       {"--split: must be val, train or all, not `test`"}},
      {"EvalPolicy",
       "eval-open --data {dir}/l.db --out {dir}/e --policy expert",
       2,
       {"--policy: eval-open takes cv, idm or gpt"}},
      {"EvalNoData",
       "eval-open --data , --out {dir}/e",
       2,
       {"--data: give one or more log databases"}},
      {"EvalDataMissing",
       "eval-open --data {dir}/none.db --out {dir}/e",
       2,
       {"{dir}/none.db: cannot open log: no such file"}},
      {"EvalSameLogTwice",
       "eval-open --data {dir}/l.db,{dir}/./l.db --out {dir}/e",
       2,
       {"{dir}/./l.db: this log is given twice (also as {dir}/l.db)"},
       {},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"EvalSameSceneTwice",
       "eval-open --data {dir}/l.db,{dir}/copy.db --out {dir}/e",
       2,
       {"{dir}/copy.db: scene 1 (scenario bad_log, seed 1, ego ego): the same scene is already in "
        "the data as {dir}/l.db"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         fs::copy_file(dir + "/l.db", dir + "/copy.db");
       }},
      {"EvalOutIsAFile",
       "eval-open --data {dir}/l.db --out {fx}/results.json",
       2,
       {"--out: {fx}/results.json: exists and is not a folder"}},
      // Slow: reads frames (after opening the network in SUMO for the map).
      {"EvalTextInARealColumn",
       "eval-open --data {dir}/l.db --out {dir}/e --context 2 --split all",
       2,
       {"{dir}/l.db: corrupt log: scene 1: frame id 6, actor 'ego': actor_state.x is TEXT, not a "
        "number"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         bevsim::test::make_pre_strict_log(dir + "/l.db");
         exec_sql(dir + "/l.db",
                  "UPDATE actor_state SET x = 'abc' WHERE frame_id = 6 AND actor_id = 'ego'");
       }},

      // ---- plan and train (their options are other engineers'; these only run the binary) -------
      {"PlanInputMissing", "plan --in {dir}/none.json", 2, {"{dir}/none.json"}},
      {"TrainDataMissing",
       "train --data {dir}/none.db --preset tiny --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/none.db: cannot open log: no such file"}},
      {"TrainOutIsTheData",
       "train --data {dir}/l.pt --preset tiny --out {dir}/l.pt --steps 1",
       2,
       {"--out: {dir}/l.pt is also --data ({dir}/l.pt)"}},
      // m.ckpt and m.pt would both have written their curves to m.train.csv.
      {"TrainOutNotPt",
       "train --data {dir}/l.db --preset tiny --out {dir}/m.ckpt --steps 1",
       2,
       {"--out: `{dir}/m.ckpt` does not end in .pt"}},
      {"FinetuneMixWithoutData",
       "finetune --model {root}/agent/models/bevgpt-small.pt --suite {fx}/scenario.yaml --out {dir}/m.pt",
       2,
       {"--mix 0.5 takes pre-training samples from --data"}},
      {"FinetuneModelMissing",
       "finetune --model {dir}/none.pt --suite {fx}/scenario.yaml --mix 0 --out {dir}/m.pt",
       2,
       {"{dir}/none.pt"}},
      {"FinetuneUnknownObjective",
       "finetune --model {root}/agent/models/bevgpt-small.pt --suite {fx}/scenario.yaml --objective best --out {dir}/m.pt",
       2,
       {"--objective", "best"}},
      {"FinetuneOutIsTheModel",
       "finetune --model {dir}/m.pt --suite {fx}/scenario.yaml --mix 0 --out {dir}/m.pt",
       2,
       {"--out: {dir}/m.pt is also --model ({dir}/m.pt)"}},
      {"FinetuneOldLogForARouteModel",
       "finetune --model {dir}/tiny.pt --suite {fx}/scenario.yaml --data {dir}/l.db --out {dir}/m.pt",
       2,
       {"{dir}/l.db: scene 1", "has no route"},
       {},
       [](const std::string& dir) {
         // A route model trained on the log while it had its routes, then the routes dropped (a
         // log recorded before they were stored).
         write_log(dir + "/l.db");
         ASSERT_EQ(bevsim::test::run_bevsim("train --data " + dir + "/l.db --preset tiny --steps 1 --val-samples 0 --out " + dir +
                                  "/pre.pt --export " + dir + "/tiny.pt",
                              dir + "/train.log"),
                   0);
         exec_sql(dir + "/l.db", "DROP TABLE scene_route");
       }},
      {"TrainOutOnlyPt",
       "train --data {dir}/l.db --preset tiny --out {dir}/.pt --steps 1",
       2,
       {"--out: `{dir}/.pt` does not end in .pt"}},
      {"TrainExportIsTheOut",
       "train --data {dir}/l.db --preset tiny --out {dir}/m.pt --export {dir}/./m.pt --steps 1",
       2,
       {"--export: {dir}/./m.pt is also --out ({dir}/m.pt)"}},
      {"TrainOutIsTheConfig",
       "train --data {dir}/l.db --config {dir}/c.pt --out {dir}/c.pt --steps 1",
       2,
       {"--out: {dir}/c.pt is also --config"},
       {{"c.pt", "preset: tiny\n"}}},
      {"TrainSameLogTwice",
       "train --data {dir}/l.db,{dir}/l.db --preset tiny --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/l.db: this log is given twice"},
       {},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      // ---- found by a hostile run of unseen inputs (each fixed since) ----------------------------
      {"JsonFromAFifo",
       "merge {dir}/fifo.json --out {dir}/m.json",
       2,
       {"{dir}/fifo.json: results file is not a regular file"},
       {},
       [](const std::string& dir) { ::mkfifo((dir + "/fifo.json").c_str(), 0644); }},
      {"CheckpointFromAFifo",
       run + "{fx}/scenario.yaml --policy gpt:{dir}/ff.pt",
       2,
       {"{dir}/ff.pt: checkpoint is not a regular file"},
       {},
       [](const std::string& dir) { ::mkfifo((dir + "/ff.pt").c_str(), 0644); }},
      {"ModelConfigFromAFifo",
       "train --data {dir}/l.db --config {dir}/ff.yaml --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/ff.yaml: model config is not a regular file"},
       {},
       [](const std::string& dir) { ::mkfifo((dir + "/ff.yaml").c_str(), 0644); }},
      {"BaselineFromADevice",
       regress + "--baseline /dev/zero",
       2,
       {"/dev/zero: baseline is not a regular file"}},
      {"YamlNullValue",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: background: empty (null); give a value or leave the key out"},
       {{"s.yaml", scenario("name: s", "background: ~\n")}}},
      {"YamlTwoDocuments",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: (file): holds more than one YAML document"},
       {{"s.yaml", scenario("name: s", "---\nname: other\n")}}},
      // An indented mapping, then a `,` where the mapping ends: yaml-cpp 0.7's LoadAll never
      // returns on this (it adds empty documents until memory runs out).
      {"YamlStrayCommaAfterTheDocument",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:2: (file): holds more than one YAML document"},
       {{"s.yaml", "  name: s\n,\n"}}},
      {"YamlAliasInsideItsOwnNode",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:", ": extra: nested more than 64 levels deep once aliases are expanded"},
       {{"s.yaml", scenario("name: s", "extra: &a [x, *a]\n")}}},
      {"YamlTooDeep",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:", "levels deep, past yaml-cpp's limit"},
       {{"s.yaml", "name: s\nnetwork: " + std::string(3000, '[') + "\n"}}},
      {"SumoArgEnd",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `--end` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--end, '1']\n")}}},
      {"SumoArgSaveConfiguration",
       run + "{dir}/s.yaml",
       2,
       {"sumo_args: `--save-configuration` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--save-configuration, x.sumocfg]\n")}}},
      {"MergeNegativeSeed",
       "merge {dir}/r.json --out {dir}/m.json",
       2,
       {"{dir}/r.json: scenarios[0]: seed: expected an integer in [0, 2147483647] (a SUMO seed), got -1"},
       {{"r.json", results([](json& d) { d["scenarios"][0]["seed"] = -1; })}}},
      {"MergeSummaryNotAnObject",
       "merge {dir}/r.json --out {dir}/m.json",
       2,
       {"{dir}/r.json: summary: expected an object, got a list"},
       {{"r.json", results([](json& d) { d["summary"] = json::array({1, 2}); })}}},
      {"MergeNameLeavesTheFolder",
       "merge {dir}/r.json --out {dir}/m.json",
       2,
       {"{dir}/r.json: scenarios[0]: name: `../../x` is empty, starts with `.` or holds `/`"},
       {{"r.json", results([](json& d) { d["scenarios"][0]["name"] = "../../x"; })}}},
      {"ReportEmptyLabel",
       "report {fx}/results.json --no-map --out {dir}/rep --label ''",
       2,
       {"--label: label 1 is empty"}},
      {"ReportSameLabelTwice",
       "report {fx}/results.json {dir}/r.json --no-map --out {dir}/rep --label a,a --allow-different-scenarios",
       2,
       {"--label: `a` is given twice"},
       {{"r.json", results([](json&) {})}}},
      {"CheckBoundOverflows",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:8: checks.red_light.max: '1e400' is too large for a double"},
       {{"s.yaml", scenario("name: s", "checks:\n  red_light: {max: 1e400}\n")}}},
      {"CheckBoundUnderflows",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:8: checks.red_light.max: '1e-400' is too small for a double"},
       {{"s.yaml", scenario("name: s", "checks:\n  red_light: {max: 1e-400}\n")}}},
      {"PlanUnknownField",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: field 'extra': unknown; known: initial, waypoints, dt, final, limits, fallback"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "extra": 1})"}}},
      // ---- found by the tenth hostile run ---------------------------------------------------------
      {"PlanInitialUnknownField",  // `theta0` for `theta` was ignored
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: field 'initial.theta0': unknown; known: x, y, vx, vy, ax, ay, theta"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0, "theta0": 1}, "waypoints": [[1, 0]], "dt": 0.1})"}}},
      {"PlanFinalUnknownField",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: field 'final.speed': unknown; known: vx, vy"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "final": {"vx": 1, "vy": 0, "speed": 1}})"}}},
      {"PlanInEmpty", "plan --in ''", 2, {"--in: the file name is empty"}},
      {"PlanOutEmpty",  // was taken for "not given", stdout
       "plan --in {dir}/p.json --out ''",
       2,
       {"--out: the file name is empty"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1})"}}},
      {"RegressJunitEmpty", regress + "--baseline {fx}/results.json --junit ''", 2, {"--junit: the file name is empty"}},
      {"EgoIdInNoRoutesFile",  // SUMO said, 120 s later, that it never entered the network
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:6: ego.id: `nobody` is no vehicle, trip or flow of the routes ("},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\nroutes: [" + kTrips + "]\nduration_s: 2\nego:\n  id: nobody\n"}}},
      {"RoutesListedTwice",  // SUMO's "vehicle 'queue0' already exists" named no file
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:3: routes: ", "queue.trips.xml is listed twice"},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\nroutes: [" + kTrips + ", " + kTrips +
                       "]\nduration_s: 2\nego:\n  id: ego\n"}}},
      {"GuiWithoutADisplay",  // sumo-gui retried for 60 s and died of SIGPIPE
       run + "--gui {fx}/scenario.yaml",
       2,
       {"--gui: no display to show sumo-gui on"},
       {},
       [](const std::string&) {
         ::unsetenv("DISPLAY");
         ::unsetenv("WAYLAND_DISPLAY");
       }},
      {"SumoArgsNoInternalLinks",  // libsumo segfaulted placing the ego
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:", "sumo_args", "`--no-internal-links` is set by bevsim itself, or would keep SUMO from running"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--no-internal-links, 'true']\n")}}},
      {"SumoArgsMesosim",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:", "`--mesosim` is set by bevsim itself, or would keep SUMO from running"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--mesosim]\n")}}},
      {"PlanFallbackUnknownField",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: field 'fallback.soft_weights': unknown; known: waypoint_tolerance"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "fallback": {"soft_weights": [1]}})"}}},
      {"PlanToleranceNegative",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: fallback.waypoint_tolerance: must be finite and >= 0"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "fallback": {"waypoint_tolerance": -1}})"}}},
      {"PlanCreepAboveVmax",
       "plan --in {dir}/p.json",
       2,
       {"limits.creep_speed: must be finite, >= 0 and at most limits.v_max (it is 1e+06, limits.v_max 55.55)"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "limits": {"creep_speed": 1e6}})"}}},
      {"PlanDecelAboveTheDefaultEmergencyNamesBoth",  // a given decel raises the default emergency_decel
       "plan --in {dir}/p.json",
       2,
       {"limits.emergency_decel: must be >= limits.decel and at most 1e4 m/s^2 (it is 8, limits.decel 9)"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "limits": {"decel": 9, "emergency_decel": 8}})"}}},
      {"MergeCheckTwice",
       "merge {dir}/r.json --out {dir}/m.json",
       2,
       {"{dir}/r.json: scenarios[0]: checks[1].metric: red_light@full is checked twice"},
       {{"r.json", results([](json& d) {
          const json c = {{"metric", "red_light@full"}, {"passed", true}, {"value", 0}, {"max", 0}};
          d["scenarios"][0]["checks"] = json::array({c, c});
        })}}},
      {"LogScenarioNameLeaves",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: run.scenario `../../x` must not start with `.`"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE run SET scenario = '../../x'");
       }},
      {"RegressShardEmpty",
       "regress {fx}/scenario.yaml --policy expert --out {dir}/out --baseline {fx}/results.json --shard 2/2",
       2,
       {"--shard 2/2: this slice of the suite's 1 item(s) is empty"}},
      {"ReportSameFileTwice",
       "report {fx}/results.json {fx}/results.json --no-map --out {dir}/rep",
       2,
       {"{fx}/results.json: given twice"}},
      {"ReportStripLeavesTheFolder",
       "report {dir}/p/prediction.json --no-map --out {dir}/rep",
       2,
       {"{dir}/p/prediction.json: strip `../../../../etc/passwd` is not inside the prediction file's folder"},
       {{"p/prediction.json", prediction_json("../../../../etc/passwd")}}},
      {"ReportStripNotAPng",
       "report {dir}/p/prediction.json --no-map --out {dir}/rep",
       2,
       {"strip `fake.png` of {dir}/p/prediction.json is not a PNG file"},
       {{"p/prediction.json", prediction_json("fake.png")}, {"p/fake.png", "not a picture\n"}}},
      {"ReportPredictionScoreOutOfRange",
       "report {dir}/p/prediction.json --no-map --out {dir}/rep",
       2,
       {"{dir}/p/prediction.json: scenes[0].metrics.", ".IoU@1s: out of range (IoU in [0, 1])"},
       {{"p/prediction.json", prediction_json("", 5.0)}}},
      {"ReportNoScenarios",
       "report {dir}/r.json --no-map --out {dir}/rep",
       2,
       {"{dir}/r.json: scenarios: the results file has none"},
       {{"r.json", results([](json& d) { d["scenarios"] = json::array(); d.erase("summary"); })}}},
      {"ToleranceEmptyRule",
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:2: metrics.L2@*: give `abs:`, `rel:` or `better:`"},
       {{"t.yaml", "metrics:\n  \"L2@*\": {}\n"}}},
      {"PlanPieceOfAnAge",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: dt_s: must be finite, > 0 and at most 3600 s"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0], [2, 0]], "dt": 1e300})"}}},
      {"PlanFasterThanSound",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: v0: faster than 1000 m/s"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1e200, "vy": 0}, "waypoints": [[1, 0], [2, 0]], "dt": 0.1})"}}},
      {"PlanTooManySamples",
       "plan --in {dir}/p.json --sample-dt 1e-9",
       2,
       {"--sample-dt: 1e-09 s over the", "makes more than 10^7 samples"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[0.1, 0], [0.2, 0]], "dt": 0.1})"}}},
      {"RenderVideoTooSlow",
       "render {fx}/scenario.yaml --out {dir}/r --every 1000000 --video",
       2,
       {"--every: 1000000 ticks between frames makes a", "with --video give at most 100 ticks"}},
      {"TrainSeedNegative",
       "train --data {dir}/l.db --preset tiny --out {dir}/m.pt --steps 1 --seed -1",
       2,
       {"--seed: must be an integer in [0, 9007199254740992]"},
       {},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"TrainUnknownValFamily",
       "train --data {dir}/l.db --preset tiny --out {dir}/m.pt --steps 1 --val-family bad_lgo",
       2,
       {"val family `bad_lgo`: no scene of the logs is of it (their families: bad_log)"},
       {},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"DeviceNumberTooLong",
       run + "{fx}/scenario.yaml --device cuda:99999999999999999999",
       2,
       {"--device: must be cpu, cuda or cuda:N (N from 0 to 9999)"}},
      {"LogsInfoTimeGoesBack",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: run 1: frame 1", "does not come after frame 0"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE frame SET t = 100.0 - t");
       }},
      {"LogsInfoInfiniteActor",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: frame id", "a value of actor_state is not finite"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE actor_state SET x = 9e999 WHERE actor_id = 'parked' AND frame_id = 5");
       }},
      // ---- found by the fifth hostile run (each fixed since) -------------------------------------
      {"SumoOutputIsTheNetwork",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `{dir}/net.xml` is also the network ({dir}/net.xml); SUMO could write over it"},
       {{"s.yaml", "name: s\nnetwork: net.xml\nroutes: [" + kTrips +
                       "]\nduration_s: 2\nego:\n  id: ego\nsumo_args: [--tripinfo-output, {dir}/net.xml]\n"}},
       [](const std::string& dir) { fs::copy_file(substitute(kNet, dir), dir + "/net.xml"); }},
      {"SumoOutputIsTheScenarioItself",
       run + "{dir}/s.yaml",
       2,
       {"sumo_args: `{dir}/s.yaml` is also the scenario file"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--fcd-output={dir}/s.yaml]\n")}}},
      {"AdditionalOutputIsTheScenarioItself",  // a detector's file= is SUMO's output too
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: additional: `file=\"s.yaml\"` in {dir}/add.xml is also the scenario file"},
       {{"s.yaml", scenario("name: s", "additional: [add.xml]\n")},
        {"add.xml", "<additional>\n  <edgeData id=\"d\" period=\"10\" file=\"s.yaml\"/>\n</additional>\n"}}},
      {"AdditionalOutputIsTheNetworkFromAnotherFolder",
       run + "{dir}/s.yaml",
       2,
       {"additional: `file=\"../net.xml\"` in {dir}/sub/add.xml is also the network ({dir}/net.xml)"},
       {{"s.yaml", "name: s\nnetwork: net.xml\nroutes: [" + kTrips +
                       "]\nduration_s: 2\nego:\n  id: ego\nadditional: [sub/add.xml]\n"},
        {"sub/add.xml", "<additional><laneData id='l' file='../net.xml'/></additional>\n"}},
       [](const std::string& dir) { fs::copy_file(substitute(kNet, dir), dir + "/net.xml"); }},
      // ---- found by the seventh hostile run (each fixed since) -----------------------------------
      {"EgoDepartSpeedNan",  // SUMO's own check lets it through, and its assertion aborts
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: ego.depart_speed: `nan` is neither a speed in [0, 1000] m/s nor one of SUMO's words"},
       {{"s.yaml", od_scenario("  id: me\n  from: left0A0\n  to: A0right0\n  depart_speed: nan\n")}}},
      {"EgoDepartLaneNotALane",  // SUMO refused it at run time, naming no file or field
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: ego.depart_lane: `-1` is not a lane index (0, 1, ...) or one of random"},
       {{"s.yaml", od_scenario("  id: me\n  from: left0A0\n  to: A0right0\n  depart_lane: '-1'\n")}}},
      {"EgoTypeEmpty",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: ego.type: must not be empty"},
       {{"s.yaml", od_scenario("  id: me\n  from: left0A0\n  to: A0right0\n  type: ''\n")}}},
      // ---- found by the ninth hostile run (U4) ---------------------------------------------------
      {"EgoIdAlsoATripOfTheRoutes",  // SUMO refused the second vehicle of that id at run time
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:6: ego.id: `queue1` is also a trip of "},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\nroutes: [" + kTrips +
                       "]\nduration_s: 2\nego:\n  id: queue1\n  from: left0A0\n  to: A0right0\n"}}},
      {"EgoDepartLaneBeyondItsFirstEdge",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: ego.depart_lane: lane 3 is not on the ego's first edge `left0A0`, which has 3 lanes (0 to 2)"},
       {{"s.yaml", od_scenario("  id: me\n  from: left0A0\n  to: A0right0\n  depart_lane: '3'\n")}}},
      {"SumoArgsEmptyEntry",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:", "sumo_args[0]: is empty"},
       {{"s.yaml", scenario("name: s", "sumo_args: ['']\n")}}},
      {"ResultsNameWithANulByte",  // the message used to end at the NUL
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"red\\0light"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["name"] = std::string("red\0light", 9); })}}},
      {"SumoOutputThroughASynonym",  // --tripinfo is SUMO's synonym of --tripinfo-output
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `{dir}/s.yaml` is also the scenario file"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--tripinfo, {dir}/s.yaml]\n")}}},
      {"SumoOutputOfADevice",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `{dir}/s.yaml` is also the scenario file"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--device.rerouting.output, {dir}/s.yaml]\n")}}},
      {"SumoOutputPrefix",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `--output-prefix` puts a prefix before the names of SUMO's outputs"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--output-prefix, {dir}/, --tripinfo-output, s.yaml]\n")}}},
      {"SumoSaveConfigSynonym",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `--save-config` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--save-config, {dir}/x.sumocfg]\n")}}},
      {"SumoOutputIsTheBaseline",
       "regress {dir}/s.yaml --policy expert --out {dir}/out --baseline {dir}/b.json",
       2,
       {"{dir}/s.yaml: sumo_args: `{dir}/b.json` is also --baseline"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--fcd-output, {dir}/b.json]\n")},
        {"b.json", results([](json&) {})}}},
      {"SumoOutputIsTheRecordedLog",
       "record {dir}/s.yaml --out {dir}/l.db",
       2,
       {"{dir}/s.yaml: sumo_args: `{dir}/l.db` is also --out"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--fcd-output, {dir}/l.db]\n")}}},
      // ---- found by the eighth hostile run (each fixed since) ------------------------------------
      {"SumoRemotePortWaitsForever",  // libsumo would wait for a TraCI client
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `--remote-port` is set by bevsim itself, or would keep SUMO from running"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--remote-port, '8813']\n")}}},
      {"SumoAbsRandIsRandom",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `--abs-rand` is set by bevsim itself"},
       {{"s.yaml", scenario("name: s", "sumo_args: [--abs-rand]\n")}}},
      {"SumoOutputThroughAHardLink",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `{dir}/hl.xml` is also the network"},
       {{"s.yaml", "name: s\nnetwork: net.xml\nroutes: [" + kTrips +
                       "]\nduration_s: 2\nego:\n  id: ego\nsumo_args: [--tripinfo-output, {dir}/hl.xml]\n"}},
       [](const std::string& dir) {
         fs::copy_file(substitute(kNet, dir), dir + "/net.xml");
         fs::create_hard_link(dir + "/net.xml", dir + "/hl.xml");
       }},
      {"SumoOutputThroughAnEnvironmentVariable",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: sumo_args: `${BEVSIM_TEST_DIR}/net.xml` is also the network"},
       {{"s.yaml", "name: s\nnetwork: net.xml\nroutes: [" + kTrips +
                       "]\nduration_s: 2\nego:\n  id: ego\nsumo_args: [--tripinfo-output, '${BEVSIM_TEST_DIR}/net.xml']\n"}},
       [](const std::string& dir) {
         fs::copy_file(substitute(kNet, dir), dir + "/net.xml");
         setenv("BEVSIM_TEST_DIR", dir.c_str(), 1);  // the bevsim child inherits it
       }},
      {"LogsInfoEgoMissingFromAFrame",  // eval-open refused it, logs info counted it
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: ego 'ego' is missing from frame id 42"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "DELETE FROM actor_state WHERE frame_id = 42 AND actor_id = 'ego'");
       }},
      {"RegressWildcardRuleKeepsTheMetricsDirection",  // `better:` for all is refused instead
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:1: default.better: one direction for every metric would make more collisions an improvement"},
       {{"t.yaml", "default: {better: higher}\n"}}},
      {"ReportTrajectoryFarBeyondAnyNetwork",
       "report {dir}/r/results.json --no-map --out {dir}/rep",
       2,
       {"{dir}/r/trajectories/bad_ok-s1.json: ego_path[1]: not a position within 1e10 m"},
       {{"r/results.json", results([](json&) {})},
        {"r/trajectories/bad_ok-s1.json",
         R"({"name": "bad_ok", "seed": 1, "policy": "expert", "ego_path": [[0, 0], [1e300, 0]]})"}}},
      {"ReportTrajectoryOfAnotherPolicy",
       "report {dir}/r/results.json --no-map --out {dir}/rep",
       2,
       {"{dir}/r/trajectories/bad_ok-s1.json: a trajectory of policy cv seed 1, but", "holds bad_ok of policy expert"},
       {{"r/results.json", results([](json&) {})},
        {"r/trajectories/bad_ok-s1.json", R"({"name": "bad_ok", "seed": 1, "policy": "cv", "ego_path": [[0, 0]]})"}}},
      {"MergeOutIsAnInput",
       "merge {dir}/a.json {dir}/b.json --out {dir}/a.json",
       2,
       {"--out: {dir}/a.json is also an input ({dir}/a.json)"},
       {{"a.json", results([](json&) {})}, {"b.json", results([](json&) {})}}},
      {"RegressJunitIsATrajectoryOfTheRun",
       regress + "--baseline {fx}/results.json --junit {dir}/out/trajectories/bad_ok-s1.json",
       2,
       {"--out's trajectory of", "is also --junit ({dir}/out/trajectories/bad_ok-s1.json)"}},
      {"PlanAccelBeyondAnyVehicle",
       "plan --in {dir}/p.json",
       2,
       {"limits.accel: must be in (0, 1e4] m/s^2"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0]], "dt": 0.1, "limits": {"accel": 1e300}})"}}},
      {"TrainLearningRateHuge",
       "train --data {dir}/l.db --config {dir}/c.yaml --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/c.yaml", "lr", "must be in (0, 10]"},
       {{"c.yaml", "preset: tiny\nlr: 1e300\n"}},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"StepLengthNotWholeMilliseconds",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: step_length_s: must be a whole number of milliseconds", "0.0015"},
       {{"s.yaml", scenario("name: s", "step_length_s: 0.0015\n")}}},
      {"DurationFlagShorterThanATick",
       run + "{dir}/s.yaml --duration 0.1",
       2,
       {"--duration: 0.1 s is shorter than one tick (step_length_s 0.7 s) of {dir}/s.yaml"},
       {{"s.yaml", scenario("name: s", "step_length_s: 0.7\n")}}},
      {"CheckNoRunCanPass",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: checks.CR@full: max -1.0 is below 0.0, the least a share can be"},
       {{"s.yaml", scenario("name: s", "checks: {CR: {max: -1}}\n")}}},
      {"CheckShareAboveOne",
       run + "{dir}/s.yaml",
       2,
       {"checks.planner_ok_share@full: min 2.0 is above 1.0, the most a share can be"},
       {{"s.yaml", scenario("name: s", "checks: {planner_ok_share: {min: 2}}\n")}}},
      {"MergeEventAfterTheRunEnds",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: events[0].t: 1000000000.0 s is after the run's end"},
       {{"b.json", results([](json& d) {
           d["scenarios"][0]["events"] = json::array({{{"type", "collision"}, {"t", 1e9}}});
         })}}},
      {"MergeEgoFasterThanAnyActor",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: ego_distance_m: 1000000000.0 m in"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["ego_distance_m"] = 1e9; })}}},
      {"BaselineSeedBeyondAnInt",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: seed: expected an integer in [0, 2147483647] (a SUMO seed), got 2147483648"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["seed"] = 2147483648LL; })}}},
      {"TrainWaypointScaleTiny",
       "train --data {dir}/l.db --config {dir}/c.yaml --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/c.yaml", "waypoint_scale_m", ">= 0.01"},
       {{"c.yaml", "preset: tiny\nwaypoint_scale_m: 1e-300\n"}},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"LogsInfoPositionBeyondAnyNetwork",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: frame id 5, actor 'parked': x 1.0e+300 m", "position within 1e10 m"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE actor_state SET x = 1e300 WHERE frame_id = 5 AND actor_id = 'parked'");
       }},
      {"EvalOpenHeadingBeyondFourPi",
       "eval-open --data {dir}/l.db --out {dir}/e --context 2 --split all",
       2,
       {"{dir}/l.db: corrupt log: scene 1: frame id", "yaw 1e+300", "heading within 4 pi"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE actor_state SET yaw = 1e300 WHERE actor_id = 'parked'");
       }},
      {"TrainAccelBeyondAnyActor",
       "train --data {dir}/l.db --preset tiny --out {dir}/m.pt --steps 1",
       2,
       {"{dir}/l.db: corrupt log:", "accel 1e+300 m/s^2", "acceleration below 1e6"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE actor_state SET accel = 1e300 WHERE actor_id = 'parked'");
       }},
      {"LogsInfoOverlappingScenes",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scenes 1 and 2 both hold ego 'ego' of run 1 over frames 10..60"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db",
                  "INSERT INTO scene(run_id, ego_id, first_frame, last_frame, frame_count, duration) "
                  "VALUES (1, 'ego', 10, 60, 51, 5.0)");
       }},
      {"EvalOpenSignalOfALaneNotInTheNetwork",
       "eval-open --data {dir}/l.db --out {dir}/e --context 2 --split all",
       2,
       {"corrupt log: run 1 holds signal states of lane 'nosuch', which is not a lane of its network"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "INSERT INTO signal_state(frame_id, lane_id, state) VALUES (1, 'nosuch', 0)");
       }},
      // ---- found by the ninth hostile run (each fixed since) -------------------------------------
      {"EvalOpenNetworkOfTheLogIsADevice",  // read whole, /dev/zero filled the memory
       "eval-open --data {dir}/l.db --out {dir}/e --context 2 --split all",
       2,
       {"network /dev/zero: /dev/zero: not a regular file (a FIFO, device or folder); scene 1 names it as its SUMO "
        "network (run.network_path)"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE run SET network_path = '/dev/zero'");
       }},
      {"RegressJunitIsTheModel",
       "regress {fx}/suite.yaml --policy gpt:{dir}/m.pt --out {dir}/out --baseline {dir}/b.json --junit {dir}/m.pt",
       2,
       {"--junit: {dir}/m.pt is also the model ({dir}/m.pt)"},
       {},
       [](const std::string& dir) { fs::copy_file(substitute("{root}/agent/models/bevgpt-small.pt", dir), dir + "/m.pt"); }},
      {"RunOutputIsTheModel",
       "run --out {dir}/o {fx}/scenario.yaml --policy gpt:{dir}/o/results.json",
       2,
       {"--out's results.json: {dir}/o/results.json is also the model ({dir}/o/results.json)"},
       {},
       [](const std::string& dir) {
         fs::create_directories(dir + "/o");
         fs::copy_file(substitute("{root}/agent/models/bevgpt-small.pt", dir), dir + "/o/results.json");
       }},
      {"RenderOverItsOwnScenario",  // the scenario file is the video render would write
       "render {dir}/o/vid.mp4 --out {dir}/o --video --every 10",
       2,
       {"--out: {dir}/o: render replaces its frame_*.png and vid.mp4, and the scenario file {dir}/o/vid.mp4 is one of "
        "them"},
       {{"o/vid.mp4", scenario("name: vid")}}},
      {"PredictWithNoScene",  // 0.3 s is shorter than K frames and the horizon: it used to empty --out
       "predict {fx}/scenario.yaml --model {root}/agent/models/bevgpt-small.pt --out {dir}/p --horizon-s 0.5 "
       "--duration 0.3",
       2,
       {"predict: no scene in 1 run(s); a run needs K = ", "{dir}/p is left as it was"}},
      {"ToleranceWildcardTurnsAMetricRound",  // "*" matched L2, and a worse L2 passed as an improvement
       regress + "--baseline {fx}/results.json --tolerance {dir}/t.yaml",
       2,
       {"{dir}/t.yaml:2: metrics.*.better: higher turns L2@full round (it gets better as it shrinks)"},
       {{"t.yaml", "metrics:\n  \"*\": {better: higher}\n"}}},
      {"RegressBaselineWithAMisspeltField",  // `metricz`: the entry had nothing to compare
       regress + "--baseline {dir}/b.json --allow-new",
       2,
       {"{dir}/b.json: scenarios[0]: metricz: unknown field of a scenario's result"},
       {{"b.json", results([](json& d) {
          json& s0 = d["scenarios"][0];
          s0["metricz"] = s0["metrics"];
          s0.erase("metrics");
        })}}},
      {"RegressBaselineOkScenarioWithoutMetrics",
       regress + "--baseline {dir}/b.json --allow-new",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed=1): metrics: missing or empty, so the baseline gates nothing for it"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"] = json::object(); })}}},
      {"MergeUnknownTopLevelField",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: zzz: unknown field of a results document"},
       {{"b.json", results([](json& d) { d["zzz"] = 1; })}}},
      {"RoutesFileWithACommaInItsName",  // SUMO split it and loaded a.xml and b.xml instead
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:3: routes: `a.xml,b.xml` holds `,`, which SUMO reads as a list separator"},
       {{"s.yaml", "name: s\nnetwork: " + kNet + "\nroutes: [\"a.xml,b.xml\"]\nduration_s: 2\nego: {id: ego}\n"},
        {"a.xml,b.xml", "<routes/>\n"}}},
      {"JunitEndingInASlash",  // it made the folder, ran the suite, then could not write "a folder"
       regress + "--baseline {fx}/results.json --junit {dir}/j/",
       2,
       {"--junit: {dir}/j/: ends with `/`, so it names a folder; give a file name"}},
      {"RecordResumeOfARunWithoutItsSettings",  // the log's meta rows of the run are gone
       "record {dir}/s.yaml --out {dir}/l.db --resume",
       2,
       {"--out: {dir}/l.db holds bad_log seed 1 without its record settings (meta row record:bad_log:1)"},
       {{"s.yaml", scenario("name: bad_log")}},
       [](const std::string& dir) { write_log(dir + "/l.db"); }},
      {"PredictModelInsideTheStripsItReplaces",
       "predict {dir}/s.yaml --model {dir}/p/strips/m.pt --out {dir}/p",
       2,
       {"--model: {dir}/p/strips/m.pt lies in {dir}/p/strips, which predict replaces whole"},
       {{"s.yaml", scenario()}, {"p/strips/m.pt", "not read"}}},
      {"YamlIntegerWithALeadingZero",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: seed: '010' has a leading zero, which yaml-cpp reads as octal"},
       {{"s.yaml", scenario("name: s", "seed: 010\n")}}},
      {"ScenarioSymlinkLoop",
       run + "{dir}/loop1.yaml",
       2,
       {"input: too many levels of symbolic links (a link loop): {dir}/loop1.yaml"},
       {},
       [](const std::string& dir) {
         std::filesystem::create_symlink("loop2.yaml", dir + "/loop1.yaml");
         std::filesystem::create_symlink("loop1.yaml", dir + "/loop2.yaml");
       }},
      {"LogSymlinkToNothing",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: cannot open log: a symbolic link to nothing"},
       {},
       [](const std::string& dir) { std::filesystem::create_symlink("gone.db", dir + "/l.db"); }},
      {"YamlHexInteger",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: seed: '0x10' is not a decimal integer"},
       {{"s.yaml", scenario("name: s", "seed: 0x10\n")}}},
      {"HexFloatFlag",
       run + "{fx}/scenario.yaml --duration 0x2",
       2,
       {"--duration", "(a decimal number), not `0x2`"}},
      {"SeedWithALeadingZero",
       run + "{fx}/scenario.yaml --seed 010",
       2,
       {"--seed: must be an integer in [0, 2147483647] without a leading zero (it would read as octal), not `010`"}},
      {"YamlNulByte",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:1: (file): holds a NUL byte; a YAML file is text"},
       {{"s.yaml", std::string("name: s\0x\n", 10) + scenario("").substr(1)}}},
      {"MergeNegativeDistance",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.L2@full: -1.0 is a distance, so >= 0"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["L2@full"] = -1.0; })}}},
      {"MergeCollisionsContradictingCR",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.collisions@full: 3.0 contradicts CR@full = 0.0"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["collisions@full"] = 3; })}}},
      {"MergeSceneCRBetweenZeroAndOne",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.CR@full: 0.5 for one scene, which is 0 or 1"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["CR@full"] = 0.5; })}}},
      {"MergeOffRoadThatUnhappensLater",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.ORda@full: 0.0 contradicts ORda@2s = 1.0"},
       {{"b.json", results([](json& d) {
          d["scenarios"][0]["metrics"]["ORda@2s"] = 1.0;
          d["scenarios"][0]["metrics"]["ORda@full"] = 0.0;
        })}}},
      {"MergePlannerSharesNotAddingUp",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.planner_*_share@full and policy_failure_share@full add "
        "up to 1.5, not 1"},
       {{"b.json", results([](json& d) {
          json& m = d["scenarios"][0]["metrics"];
          m["planner_ok_share@full"] = 0.9;
          m["planner_soft_share@full"] = 0.6;
          m["planner_stretched_share@full"] = 0.0;
          m["planner_infeasible_share@full"] = 0.0;
          m["policy_failure_share@full"] = 0.0;
        })}}},
      {"MergeCountNotWhole",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0] (bad_ok seed 1): metrics.near_miss@full: 2.5 is a count, so a whole number"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["metrics"]["near_miss@full"] = 2.5; })}}},
      {"MergeKeyGivenTwice",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: results file: key \"policy\" is given twice in one object"},
       {{"b.json", "{\"policy\": \"expert\", \"policy\": \"cv\", \"scenarios\": []}"}}},
      {"MergeNameTooLongForAFile",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: name: 300 bytes, longer than 238"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["name"] = std::string(300, 'n'); })}}},
      {"LogsInfoFramesMissingInTheMiddle",  // t jumps by 10 s between two frames
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: run 1: frame 40 (t = 14", "s) is not one tick of 0.1 s after frame 39 (t = 3.9"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE frame SET t = t + 10 WHERE idx >= 40");
       }},
      {"LogsInfoActorChangingItsKind",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: run 1: actor '", "' changes its kind between frames"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db",
                  "UPDATE actor_state SET kind = 1 WHERE frame_id = 5 AND actor_id <> (SELECT ego_id FROM scene LIMIT 1)");
       }},
      {"LogsInfoNegativeLength",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: frame id", "length -4.5 m", "out of any SUMO actor's range"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE actor_state SET length = -4.5 WHERE frame_id = 5");
       }},
      {"EvalOpenSpeedBeyondAnyActor",
       "eval-open --data {dir}/l.db --out {dir}/e --context 2 --split all",
       2,
       {"{dir}/l.db: corrupt log: scene 1: frame id", "speed 1e+300 m/s", "out of any SUMO actor's range"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE actor_state SET speed = 1e300 WHERE frame_id = 5");
       }},
      {"NetworkTruncated",
       run + "{dir}/s.yaml",
       2,
       {"SUMO could not start: Error: unexpected end of input In file '{dir}/net.xml' At line"},
       {{"s.yaml", "name: s\nnetwork: net.xml\nroutes: [" + kTrips + "]\nduration_s: 2\nego:\n  id: ego\n"}},
       [](const std::string& dir) {
         const std::string net = bevsim::read_file(substitute(kNet, dir));
         bevsim::write_file_atomic(dir + "/net.xml", net.substr(0, 11000));
       }},
      // ---- found by the sixth hostile run (each fixed since) -------------------------------------
      {"JunitBesideUpdateBaseline",
       regress + "--baseline {dir}/b.json --update-baseline --junit {dir}/j.xml",
       2,
       {"--junit: a report of the comparison, and --update-baseline compares nothing"}},
      {"EgoDepartSpeedOnAVehicleOfTheRoutes",
       run + "{dir}/s.yaml",
       2,
       {"{dir}/s.yaml:7: ego.depart_speed: only applies when bevsim adds the ego"},
       {{"s.yaml", scenario("name: s", "  depart_speed: \"0\"\n")}}},
      {"PlanFinalSpeedBeyondAnyVehicle",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: v_final: faster than 1000 m/s"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0}, "waypoints": [[1, 0], [2, 0]], "dt": 0.1,
                      "final": {"vx": 1e200, "vy": 0}})"}}},
      {"PlanInitialAccelBeyondAnyVehicle",
       "plan --in {dir}/p.json",
       2,
       {"{dir}/p.json: a0: beyond 1e4 m/s^2"},
       {{"p.json", R"({"initial": {"x": 0, "y": 0, "vx": 1, "vy": 0, "ax": 1e300, "ay": 0}, "waypoints": [[1, 0]],
                      "dt": 0.1})"}}},
      {"ShardCountBeyondAnInt",
       run + "{fx}/scenario.yaml --shard 1/2147483648",
       2,
       {"--shard: `1/2147483648`: i and n must be at most 2147483647"}},
      {"MergeSettingsDurationNoRunHas",  // --duration refuses anything in (0, 0.1)
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json", "settings.duration_s", "[0.1, 3600] s"},
       {{"b.json", results([](json& d) { d["settings"] = {{"duration_s", 1e-320}}; })}}},
      {"MergeScenarioOfAnotherPolicy",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: policy: `gpt` differs from the file's `expert`"},
       {{"b.json", results([](json& d) { d["scenarios"][0]["policy"] = "gpt"; })}}},
      {"MergeOkScenarioWithAnError",
       "merge {dir}/b.json --out {dir}/m.json",
       2,
       {"{dir}/b.json: scenarios[0]: error: \"boom\" on a scenario whose status is ok"},
       {{"b.json", results([](json& d) {
           d["scenarios"][0]["status"] = "ok";
           d["scenarios"][0]["error"] = "boom";
         })}}},
      {"LogsInfoSceneDurationOffItsFrames",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: duration 1000000.000000 s does not match its"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE scene SET duration = 1e6");
       }},
      {"LogsInfoNegativeSeed",
       "logs info {dir}/l.db",
       2,
       {"{dir}/l.db: corrupt log: scene 1: run.seed -5 is negative"},
       {},
       [](const std::string& dir) {
         write_log(dir + "/l.db");
         exec_sql(dir + "/l.db", "UPDATE run SET seed = -5");
       }},
  };
  if (::geteuid() != 0)  // root writes into a read-only folder anyway
    c.push_back({"OutReadOnly",
                 "run {fx}/scenario.yaml --out {dir}/ro/out",
                 2,
                 {"--out: {dir}/ro/out: cannot"},
                 {},
                 [](const std::string& dir) {
                   fs::create_directories(dir + "/ro");
                   ::chmod((dir + "/ro").c_str(), 0555);
                 }});
  return c;
}

std::string substitute(std::string text, const std::string& dir) {
  const std::pair<std::string, std::string> vars[] = {
      {"{root}", kRoot}, {"{fx}", kFixtures}, {"{dir}", dir}};
  for (const auto& [key, value] : vars)
    for (std::size_t at = text.find(key); at != std::string::npos;
         at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  return text;
}

// gtest prints a parameter as its bytes unless told otherwise.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name << ": bevsim " << c.args; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithAMessageNamingTheInput) {
  const Case& c = GetParam();
  const std::string dir = bevsim::test::test_tmp_dir("bad_input").string();
  fs::remove_all(dir);  // a re-run starts from nothing
  fs::create_directories(dir);
  for (const auto& [name, text] : c.files) {
    fs::create_directories(fs::path(dir + "/" + name).parent_path());
    std::ofstream(dir + "/" + name) << substitute(text, dir);
  }
  if (c.setup) c.setup(dir);
  const std::string log = dir + "/output.log";
  const int rc = bevsim::test::run_bevsim(substitute(c.args, dir), log);
  const std::string output = bevsim::read_file(log);
  EXPECT_NE(rc, -1) << "crashed (a signal):\n" << output;
  EXPECT_EQ(rc, c.exit_code) << output;
  for (const std::string& fragment : c.fragments)
    EXPECT_NE(output.find(substitute(fragment, dir)), std::string::npos)
        << "expected `" << substitute(fragment, dir) << "` in:\n"
        << output;
  // Messages that name nothing the user gave.
  for (const char* unclear : {"terminate called", "bad_alloc", "[json.exception", "bad conversion",
                              "Segmentation", "0.000000 to", "Process Error"})
    EXPECT_EQ(output.find(unclear), std::string::npos) << "unclear message `" << unclear << "`:\n"
                                                       << output;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

TEST(BadInputTable, HasEnoughCasesForEveryCommand) {
  const std::vector<Case> all = cases();
  EXPECT_GE(all.size(), 80u);
  std::map<std::string, int> per_command;
  for (const Case& c : all) per_command[c.args.substr(0, c.args.find(' '))] += 1;
  for (const char* command : {"run", "regress", "merge", "report", "render", "record", "logs",
                              "eval-open", "plan", "train"})
    EXPECT_GT(per_command[command], 0) << command;
}

// ---- the gate end to end (slow: three short runs of one scenario) ----------------------------

TEST(BadInputGate, MissingNewAndAllowedScenariosGiveTheirExitCodes) {
  const std::string dir = bevsim::test::test_tmp_dir("bad_input").string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string regress =
      "regress " + kFixtures + "/suite.yaml --policy expert --out " + dir + "/out ";
  const std::string base = dir + "/base.json";
  ASSERT_EQ(bevsim::test::run_bevsim(regress + "--update-baseline --baseline " + base,
                                     dir + "/update.log"),
            0)
      << bevsim::read_file(dir + "/update.log");
  json doc = json::parse(bevsim::read_file(base));
  ASSERT_EQ(doc["scenarios"].size(), 1u);
  // The baseline has a scenario the run lacks: a finding.
  json ghost = doc;
  ghost["scenarios"].push_back(doc["scenarios"][0]);
  ghost["scenarios"][1]["name"] = "ghost";
  std::ofstream(dir + "/ghost.json") << ghost.dump();
  EXPECT_EQ(bevsim::test::run_bevsim(
                regress + "--baseline " + dir + "/ghost.json --junit " + dir + "/j.xml",
                dir + "/ghost.log"),
            1);
  EXPECT_NE(bevsim::read_file(dir + "/ghost.log")
                .find("MISSING scenarios (in the baseline, not in the run) (1):\n  ghost seed=1"),
            std::string::npos)
      << bevsim::read_file(dir + "/ghost.log");
  EXPECT_NE(bevsim::read_file(dir + "/j.xml").find("name=\"ghost seed=1\""), std::string::npos);
  // The baseline lacks a metric the run has: a finding, unless --allow-new.
  json fewer = doc;
  fewer["scenarios"][0]["metrics"].erase("L2@full");
  std::ofstream(dir + "/fewer.json") << fewer.dump();
  EXPECT_EQ(
      bevsim::test::run_bevsim(regress + "--baseline " + dir + "/fewer.json", dir + "/fewer.log"),
      1);
  EXPECT_NE(bevsim::read_file(dir + "/fewer.log").find("bad_ok seed=1: L2@full"), std::string::npos)
      << bevsim::read_file(dir + "/fewer.log");
  EXPECT_EQ(bevsim::test::run_bevsim(regress + "--baseline " + dir + "/fewer.json --allow-new",
                                     dir + "/allow.log"),
            0)
      << bevsim::read_file(dir + "/allow.log");
}

}  // namespace
