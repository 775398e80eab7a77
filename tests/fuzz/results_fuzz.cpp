// libFuzzer target: results and baseline JSON (sim/world/results.hpp: results_from_json,
// scenario_result_from_json; tools/regress.hpp: check_baseline, compare_results, junit_xml,
// merge_results), the readers behind `bevsim regress --baseline`, `merge` and the workers. The
// input is read from a file with read_json_file, as the commands read theirs.
//
// An input that is a JSON list of two documents is compared as [baseline, current]; any other
// document is compared with itself and with the smoke suite's baseline, in both roles.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "sim/world/io.hpp"
#include "sim/world/results.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/regress.hpp"

namespace {

using nlohmann::json;

const json& smoke_baseline() {
  static const json doc = json::parse(bevsim::read_file(BEVSIM_SOURCE_DIR "/scenarios/suites/smoke.idm.baseline.json"));
  return doc;
}

void compare(const json& baseline, const json& current) {
  using namespace bevsim::tools;
  bevsim::fuzz::expect_clean_errors("compare_results", [&] {
    const bevsim::ResultsDocument base = bevsim::results_from_json(baseline, "baseline.json");
    check_baseline(base, base.policy, base.suite, "baseline.json");
    CompareOptions options;
    options.baseline_name = "baseline.json";
    const Comparison c = compare_results(baseline, current, ToleranceTable{}, options);
    (void)c.exit_code();
    (void)format_comparison(c);
    (void)junit_xml(current, c, "fuzz");
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bevsim::fuzz::expect_clean_errors;
  // Read as the commands read a file (read_json_file), so that every way JSON parsing can fail
  // must come back as a bevsim::Error that names the file.
  const std::string path = bevsim::fuzz::write_input("results.json", data, size);
  json doc;
  try {
    doc = bevsim::read_json_file(path, "results file");
  } catch (const bevsim::Error& e) {
    if (std::string(e.what()).find(path) == std::string::npos)
      bevsim::fuzz::finding(std::string("an error that does not name the file: ") + e.what());
    return 0;
  } catch (const std::exception& e) {
    bevsim::fuzz::finding(std::string("read_json_file: uncaught ") + typeid(e).name() + ": " + e.what());
    return 0;
  }
  expect_clean_errors("results_from_json", [&] { bevsim::results_from_json(doc, "results.json"); });
  expect_clean_errors("scenario_result_from_json", [&] { bevsim::scenario_result_from_json(doc); });
  expect_clean_errors("merge_results", [&] {
    bevsim::tools::merge_results({{"a.json", doc}});
    bevsim::tools::merge_results({{"a.json", doc}, {"b.json", smoke_baseline()}});
  });
  if (doc.is_array() && doc.size() == 2) {
    compare(doc[0], doc[1]);
  } else {
    compare(doc, doc);
    compare(doc, smoke_baseline());
    compare(smoke_baseline(), doc);
  }
  return 0;
}
