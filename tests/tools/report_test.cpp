// `bevsim report` on hand-made fixtures (tests/tools/fixtures/report/: idm and cv, two and three
// scenarios): the paper table's values and bold cells, the CSVs, the pages, pictures and errors.
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/report/report.hpp"

namespace {
namespace fs = std::filesystem;
using bevsim::tools::ReportInput;

const std::string kFixtures = std::string(BEVSIM_SOURCE_DIR) + "/tests/tools/fixtures/report";
const std::string kIdm = kFixtures + "/idm/results.json";
const std::string kCv = kFixtures + "/cv/results.json";

std::string tmp(const std::string& name) {
  const fs::path p = bevsim::test::test_tmp_dir("report") / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p.string();
}

std::vector<ReportInput> fixture_inputs() {
  return {bevsim::tools::load_report_input(kIdm), bevsim::tools::load_report_input(kCv)};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool has_line(const std::string& text, const std::string& line) {
  for (const std::string& l : lines_of(text))
    if (l == line) return true;
  return false;
}

// The message of the bevsim::Error that `f` throws, or "" when it throws none.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const bevsim::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Report, LoadsBothSummaryFormsAndProvenance) {
  const auto inputs = fixture_inputs();
  // idm's summary holds {"value", "count"} objects, cv's plain numbers.
  EXPECT_DOUBLE_EQ(inputs[0].summary.at("L2@1s"), 0.25);
  EXPECT_DOUBLE_EQ(inputs[1].summary.at("L2@1s"), 0.2);
  EXPECT_DOUBLE_EQ(inputs[0].summary.at("ADE@avg"), 1.05);
  EXPECT_EQ(inputs[1].summary.count("ADE@avg"), 0u);
  EXPECT_EQ(inputs[0].policy, "idm");
  EXPECT_EQ(inputs[0].suite, "fixture");
  EXPECT_EQ(inputs[1].scenarios.size(), 3u);
  EXPECT_EQ(inputs[1].scenarios[2].status, "failed");
  EXPECT_EQ(inputs[0].provenance.at("model_hash"), "0011223344556677");
  EXPECT_TRUE(inputs[1].provenance.is_null()) << "cv has no run.json";
}

TEST(Report, SummaryIsComputedWhenTheDocumentHasNone) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"scenarios": [
      {"name": "a", "seed": 1, "metrics": {"L2@1s": 1.0, "CR@1s": 1}},
      {"name": "b", "seed": 1, "metrics": {"L2@1s": 3.0}},
      {"name": "c", "seed": 1, "status": "failed", "metrics": {}}]})");
  const auto summary = bevsim::tools::summary_metrics(doc, "x.json");
  EXPECT_DOUBLE_EQ(summary.at("L2@1s"), 2.0);
  EXPECT_DOUBLE_EQ(summary.at("CR@1s"), 1.0) << "the mean over scenarios that have the key";
  EXPECT_EQ(summary.size(), 2u);

  const nlohmann::json invalid = nlohmann::json::parse(
      R"({"summary": {"metrics": {"L2@4s": {"value": null, "valid": false}, "L2@1s": {"value": 0.5, "valid": true}}}})");
  const auto s2 = bevsim::tools::summary_metrics(invalid, "x.json");
  EXPECT_EQ(s2.count("L2@4s"), 0u);
  EXPECT_DOUBLE_EQ(s2.at("L2@1s"), 0.5);

  const nlohmann::json bad = nlohmann::json::parse(R"({"summary": {"metrics": {"L2@1s": "fast"}}})");
  const std::string msg = error_of([&] { bevsim::tools::summary_metrics(bad, "x.json"); });
  EXPECT_NE(msg.find("x.json: summary.metrics.L2@1s"), std::string::npos) << msg;
}

TEST(Report, PaperTableValuesAndBoldCells) {
  const bevsim::tools::PaperTable table = bevsim::tools::paper_table(fixture_inputs());
  EXPECT_EQ(table.metrics_without_data, (std::vector<std::string>{"FDE", "FDR", "ADR"}));
  ASSERT_EQ(table.rows.size(), 8u);  // ADE, L2, CR, OR for two policies
  EXPECT_EQ(table.rows[0].metric, "ADE");
  EXPECT_EQ(table.rows[0].label, "idm");
  EXPECT_EQ(table.rows[7].metric, "OR");
  EXPECT_EQ(table.rows[7].label, "cv");

  const std::string md = bevsim::tools::paper_table_markdown(table);
  EXPECT_TRUE(has_line(md, "| Metric | Policy | @0.5s | @1s | @2s | @3s | @4s | Average | @full |")) << md;
  // ADE: idm's Average is its own ADE@avg (1.05, not the horizon mean 1.02); cv has no @avg, so
  // its Average is the mean of its five horizons. The tie at @1s makes both bold.
  EXPECT_TRUE(has_line(md, "| ADE (m) | idm | 0.300 | **0.500** | **0.900** | **1.400** | **2.000** | **1.050** | — |"))
      << md;
  EXPECT_TRUE(has_line(md, "| ADE (m) | cv | **0.200** | **0.500** | 1.000 | 1.600 | 2.500 | 1.160 | — |")) << md;
  // L2: Average = mean over horizons (0.69 and 0.844).
  EXPECT_TRUE(has_line(md, "| L2 (m) | idm | **0.100** | 0.250 | **0.600** | **1.000** | **1.500** | **0.690** | **1.750** |"))
      << md;
  EXPECT_TRUE(has_line(md, "| L2 (m) | cv | 0.120 | **0.200** | 0.700 | 1.200 | 2.000 | 0.844 | 2.300 |")) << md;
  EXPECT_TRUE(has_line(md, "| CR (share) | idm | **0.000** | **0.000** | 0.500 | 0.500 | **0.500** | 0.300 | **0.500** |")) << md;
  EXPECT_TRUE(has_line(md, "| CR (share) | cv | **0.000** | **0.000** | **0.000** | **0.000** | **0.500** | **0.100** | **0.500** |"))
      << md;
  EXPECT_TRUE(has_line(md, "| OR (share) | idm | **0.000** | **0.000** | **0.000** | **0.500** | **0.500** | **0.200** | **0.500** |"))
      << md;
  EXPECT_TRUE(has_line(md, "| OR (share) | cv | **0.000** | 0.500 | 0.500 | **0.500** | 1.000 | 0.500 | 1.000 |")) << md;
}

TEST(Report, MissingMetricIsADashAndNeverBold) {
  auto inputs = fixture_inputs();
  inputs[1].summary.erase("L2@2s");
  const std::string md = bevsim::tools::paper_table_markdown(bevsim::tools::paper_table(inputs));
  // Without all five horizons there is no Average either.
  EXPECT_TRUE(has_line(md, "| L2 (m) | cv | 0.120 | **0.200** | — | 1.200 | 2.000 | — | 2.300 |")) << md;
}

TEST(Report, SummaryCsvRows) {
  const std::string csv = bevsim::tools::summary_csv(fixture_inputs());
  const auto lines = lines_of(csv);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "policy,metric,value");
  EXPECT_EQ(lines.size(), 1u + 26u + 24u);  // header + idm's and cv's summary keys
  EXPECT_TRUE(has_line(csv, "idm,L2@1s,0.25"));
  EXPECT_TRUE(has_line(csv, "idm,ADE@avg,1.05"));
  EXPECT_TRUE(has_line(csv, "idm,progress@full,70"));
  EXPECT_TRUE(has_line(csv, "cv,L2@full,2.3"));
  EXPECT_TRUE(has_line(csv, "cv,OR@4s,1"));
  EXPECT_FALSE(has_line(csv, "cv,ADE@avg,1.16")) << "cv's results have no ADE@avg; the CSV holds only what they have";
}

TEST(Report, ScenariosCsvRows) {
  const std::string csv = bevsim::tools::scenarios_csv(fixture_inputs());
  const auto lines = lines_of(csv);
  ASSERT_EQ(lines.size(), 1u + 2u + 3u);
  // Every metric key of any scenario is a column, sorted.
  EXPECT_EQ(lines[0].rfind("policy,scenario,seed,status,ADE@0.5s,ADE@1s,ADE@2s,ADE@3s,ADE@4s,ADE@avg,CR@0.5s,", 0), 0u)
      << lines[0];
  std::vector<std::string> header;
  {
    std::istringstream in(lines[0]);
    for (std::string f; std::getline(in, f, ',');) header.push_back(f);
  }
  EXPECT_EQ(header.size(), 4u + 26u);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const auto field = [&](const std::string& line, std::size_t i) {
    std::istringstream in(line);
    std::string f;
    for (std::size_t k = 0; k <= i; ++k)
      if (!std::getline(in, f, ',')) return std::string("<none>");
    return f;
  };
  EXPECT_EQ(lines[2].rfind("idm,merge,2,ok,", 0), 0u) << lines[2];
  EXPECT_EQ(field(lines[2], column("CR@full")), "1");
  EXPECT_EQ(field(lines[2], column("L2@3s")), "1.2");
  EXPECT_EQ(field(lines[2], column("max_jerk@full")), "4.5");
  EXPECT_EQ(lines[5], "cv,roundabout,1,failed" + std::string(26, ','));
  EXPECT_EQ(field(lines[3], column("max_jerk@full")), "") << "cv has no max_jerk";
}

TEST(Report, LabelsAreMadeUnique) {
  std::vector<ReportInput> inputs(3);
  inputs[0].policy = inputs[1].policy = inputs[2].policy = "gpt";
  inputs[0].results_path = "/r/a/results.json";
  inputs[1].results_path = "/r/b/results.json";
  inputs[2].results_path = "/s/b/results.json";
  EXPECT_EQ(bevsim::tools::unique_labels(inputs),
            (std::vector<std::string>{"gpt (a)", "gpt (b) #1", "gpt (b) #2"}));
  inputs[1].policy = "idm";
  EXPECT_EQ(bevsim::tools::unique_labels(inputs), (std::vector<std::string>{"gpt (a)", "idm", "gpt (b)"}));
}

TEST(Report, MissingOrGarbledResultsFileNamesTheFile) {
  const std::string missing = kFixtures + "/nowhere/results.json";
  std::string msg = error_of([&] { bevsim::tools::load_report_input(missing); });
  EXPECT_NE(msg.find(missing + ": results file not found"), std::string::npos) << msg;

  const std::string garbled = kFixtures + "/garbled/results.json";
  msg = error_of([&] { bevsim::tools::load_report_input(garbled); });
  EXPECT_NE(msg.find(garbled + ": results file is not valid JSON"), std::string::npos) << msg;

  const std::string dir = tmp("bad-docs");
  fs::create_directories(dir);
  const std::string not_results = dir + "/list.json";
  std::ofstream(not_results) << R"({"format": "bevsim-results-1", "scenarios": {"a": 1}})";
  msg = error_of([&] { bevsim::tools::load_report_input(not_results); });
  EXPECT_NE(msg.find(not_results + ": scenarios: missing or not a list"), std::string::npos) << msg;

  const std::string bad_entry = dir + "/entry.json";
  std::ofstream(bad_entry) << R"({"scenarios": [{"name": "a", "seed": 1}, {"name": "b", "seed": "one"}]})";
  msg = error_of([&] { bevsim::tools::load_report_input(bad_entry); });
  EXPECT_NE(msg.find(bad_entry + ": scenarios[1]:"), std::string::npos) << msg;

  const std::string other_format = dir + "/other.json";
  std::ofstream(other_format) << R"({"format": "junit", "scenarios": []})";
  msg = error_of([&] { bevsim::tools::load_report_input(other_format); });
  EXPECT_NE(msg.find(other_format + ": format:"), std::string::npos) << msg;

  // A bad input stops the report before anything is written.
  const std::string out = tmp("not-written");
  bevsim::tools::ReportOptions options;
  options.out_dir = out;
  msg = error_of([&] { bevsim::tools::write_report({kIdm, garbled}, options); });
  EXPECT_NE(msg.find(garbled), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Report, GarbledTrajectoryNamesTheFile) {
  const std::string dir = tmp("bad-trace");
  fs::create_directories(dir + "/trajectories");
  std::ofstream(dir + "/results.json") << R"({"policy": "cv", "scenarios": [{"name": "a", "seed": 3}]})";
  std::ofstream(dir + "/trajectories/a-s3.json") << R"({"ego_path": [[0, 0], [1]]})";
  const std::string msg = error_of([&] { bevsim::tools::load_trajectory(dir + "/results.json", "a", 3); });
  EXPECT_NE(msg.find(dir + "/trajectories/a-s3.json: ego_path[1]: expected [x, y]"), std::string::npos) << msg;
  EXPECT_FALSE(bevsim::tools::load_trajectory(dir + "/results.json", "b", 3).has_value());
}

TEST(Report, ScenarioPictureMarksCollisionsAndPaths) {
  const auto trace = bevsim::tools::load_trajectory(kIdm, "merge", 2);
  ASSERT_TRUE(trace.has_value());
  ASSERT_EQ(trace->events.size(), 1u);
  const cv::Scalar colour = bevsim::tools::policy_colour(0);
  const auto picture =
      bevsim::tools::scenario_picture("merge, seed 2", {{"idm", colour, &*trace}}, nullptr, "map unavailable", 600);
  const auto& view = picture.view;
  EXPECT_EQ(std::max(view.width, view.height), 600);
  EXPECT_GT(picture.image.rows, view.height) << "a legend strip below the map area";
  // The collision point is at the centre of a red cross.
  const cv::Point2d c = view.pixel_from_world({trace->events[0].x, trace->events[0].y});
  const cv::Vec3b at = picture.image.at<cv::Vec3b>(static_cast<int>(std::lround(c.y)), static_cast<int>(std::lround(c.x)));
  EXPECT_GT(at[2], 170) << "red";
  EXPECT_LT(at[0], 100);
  EXPECT_LT(at[1], 100);
  // A point of the executed path far from the collision carries the policy's colour.
  const bevsim::Vec2 mid = trace->ego_path[5];
  const cv::Point2d m = view.pixel_from_world(mid);
  const cv::Vec3b pm = picture.image.at<cv::Vec3b>(static_cast<int>(std::lround(m.y)), static_cast<int>(std::lround(m.x)));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(pm[k], colour[k], 40) << k;
  // North up: the path's start (west, south) is left of and below its end (east, north).
  const cv::Point2d first = view.pixel_from_world(trace->ego_path.front()), last = view.pixel_from_world(trace->ego_path.back());
  EXPECT_LT(first.x, last.x);
  EXPECT_GT(first.y, last.y);
}

TEST(Report, FitViewKeepsAspectAndMargin) {
  const auto view = bevsim::tools::fit_top_down_view({{0, 0}, {100, 50}}, 500, 10.0);
  EXPECT_EQ(view.width, 500);
  EXPECT_EQ(view.height, 292);  // (50 + 20) / (100 + 20) * 500
  EXPECT_DOUBLE_EQ(view.min_x, -10.0);
  EXPECT_DOUBLE_EQ(view.max_y, 60.0);
  const cv::Point2d p = view.pixel_from_world({0, 0});
  EXPECT_NEAR(p.x, 10 * 500.0 / 120, 1e-9);
  EXPECT_NEAR(p.y, 60 * 500.0 / 120, 1e-9);
  // A long straight run is widened (centred) to 0.45 of its length: 220 m long, 99 m tall.
  const auto road = bevsim::tools::fit_top_down_view({{0, 0}, {200, 0}}, 880, 10.0);
  EXPECT_EQ(road.width, 880);
  EXPECT_EQ(road.height, 396);
  EXPECT_DOUBLE_EQ(road.max_y, 49.5);
}

TEST(Report, Base64) {
  using bevsim::tools::base64;
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(Report, WritesEveryFileOnFixtures) {
  const std::string out = tmp("fixtures");
  bevsim::tools::ReportOptions options;
  options.out_dir = out;
  const auto summary = bevsim::tools::write_report({kIdm, kCv}, options);
  for (const char* f : {"report.md", "index.html", "report.json", "summary.csv", "scenarios.csv",
                        "plots/horizon-L2.png", "plots/horizon-CR.png", "plots/horizon-OR.png", "plots/horizon-ADE.png",
                        "plots/scenario-crossing-s1.png", "plots/scenario-merge-s2.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
    EXPECT_NE(std::find(summary.files.begin(), summary.files.end(), f), summary.files.end()) << f;
  }
  EXPECT_FALSE(fs::exists(out + "/plots/horizon-FDE.png")) << "no input has FDE";
  EXPECT_FALSE(fs::exists(out + "/plots/scenario-roundabout-s1.png")) << "failed, no trajectory";
  const cv::Mat png = cv::imread(out + "/plots/scenario-merge-s2.png");
  EXPECT_EQ(png.cols, 900);

  // The fixtures' scenario files do not exist: the pictures are drawn without a map, and a note says so.
  bool noted = false;
  for (const std::string& n : summary.notes)
    noted = noted || n.find("map unavailable: scenario file not found: /nonexistent/scenarios/merge.yaml") != std::string::npos;
  EXPECT_TRUE(noted);

  const std::string md = bevsim::read_file(out + "/report.md");
  EXPECT_TRUE(has_line(md, "| L2 (m) | cv | 0.120 | **0.200** | 0.700 | 1.200 | 2.000 | 0.844 | 2.300 |"));
  EXPECT_NE(md.find("| merge | 2 | idm | ok | 62.000 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("[picture](plots/scenario-merge-s2.png)"), std::string::npos);
  EXPECT_NE(md.find("| roundabout | 1 | cv | failed: SUMO: ego never departed |"), std::string::npos);
  EXPECT_NE(md.find("| model checkpoint hash | 0011223344556677 | — |"), std::string::npos) << md;
  EXPECT_NE(md.find("| wall time | 12.5 s | — |"), std::string::npos) << md;
  EXPECT_NE(md.find("| seeds | 1, 2 | — |"), std::string::npos) << "distinct seeds of run.json's [2, 1, 2]";

  const std::string page = bevsim::read_file(out + "/index.html");
  EXPECT_EQ(page.find("http://"), std::string::npos) << "no external assets";
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src=\"plots/"), std::string::npos) << "images are embedded";
  EXPECT_NE(page.find("src=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"#scenario-merge-s2\">picture</a>"), std::string::npos);
  EXPECT_NE(page.find("<figure id=\"scenario-merge-s2\">"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"num best\"><b>1.050</b></td>"), std::string::npos);

  const auto report = nlohmann::json::parse(bevsim::read_file(out + "/report.json"));
  EXPECT_EQ(report["paper_table"][2]["metric"], "L2");
  EXPECT_EQ(report["paper_table"][2]["cells"]["Average"]["value"], 0.69);
  EXPECT_EQ(report["paper_table"][2]["cells"]["Average"]["best"], true);
  EXPECT_EQ(bevsim::read_file(out + "/summary.csv"), bevsim::tools::summary_csv(fixture_inputs()));
}

// Runs with other settings go side by side, as asked, with a note that says so.
TEST(Report, RunsWithOtherSettingsGetANote) {
  const std::string dir = tmp("settings");
  fs::create_directories(dir + "/a");
  auto doc = nlohmann::json::parse(bevsim::read_file(kCv));
  doc["settings"] = {{"background", "scenario"}, {"decide_every", 1}, {"duration_s", 3.0}};
  bevsim::write_file_atomic(dir + "/a/results.json", doc.dump());
  bevsim::tools::ReportOptions options;
  options.out_dir = dir + "/out";
  const auto summary = bevsim::tools::write_report({kIdm, dir + "/a/results.json"}, options);
  bool noted = false;
  for (const std::string& n : summary.notes)
    noted = noted || n == "cv ran with settings {\"background\":\"scenario\",\"decide_every\":1,\"duration_s\":3.0}, "
                          "idm with none recorded: their metrics do not compare one to one";
  EXPECT_TRUE(noted) << (summary.notes.empty() ? "no notes" : summary.notes.back());
  // The same settings: no such note.
  const auto same = bevsim::tools::write_report({kIdm, kCv}, options);
  for (const std::string& n : same.notes) EXPECT_EQ(n.find("settings"), std::string::npos) << n;
}

TEST(Report, LabelCountMustMatch) {
  bevsim::tools::ReportOptions options;
  options.out_dir = tmp("labels");
  options.labels = {"only-one"};
  const std::string msg = error_of([&] { bevsim::tools::write_report({kIdm, kCv}, options); });
  EXPECT_NE(msg.find("--label: 1 labels for 2 results files"), std::string::npos) << msg;
}

// A hand-made prediction.json with one strip, as `bevsim predict` writes them.
std::string prediction_fixture(const std::string& dir, const std::string& summary_model) {
  fs::create_directories(dir + "/strips");
  cv::imwrite(dir + "/strips/x-s1-t7.png", cv::Mat(30, 60, CV_8UC3, cv::Scalar(10, 200, 30)));
  std::ofstream(dir + "/prediction.json")
      << R"({"format": "bevsim-prediction-1", "suite": "paper4", "model": "m.pt", "actions": "logged",
          "horizon_s": 1.0, "horizons_s": [0.5, 1.0], "methods": ["model", "copy_last", "cv"],
          "scenes": [{"scenario": "x", "seed": 1, "t0_tick": 7, "strip": "strips/x-s1-t7.png",
                      "metrics": {"model": {"IoU@1s": 0.4}, "copy_last": {"IoU@1s": 0.2}, "cv": {"IoU@1s": 0.8}}}],
          "summary": {"scenes": 1, "model": )"
      << summary_model << R"(, "copy_last": {"IoU@0.5s": 0.3, "IoU@1s": 0.2, "MSE@0.5s": 0.01, "MSE@1s": 0.02},
          "cv": {"IoU@0.5s": 0.9, "IoU@1s": 0.8}}})";
  return dir + "/prediction.json";
}

TEST(Report, PredictionFilesGetASectionWithTablePlotsAndStrips) {
  const std::string pred = prediction_fixture(tmp("pred-in"), R"({"IoU@0.5s": 0.5, "IoU@1s": 0.4, "MSE@0.5s": 0.005})");
  EXPECT_TRUE(bevsim::tools::is_prediction_file(pred));
  EXPECT_FALSE(bevsim::tools::is_prediction_file(kIdm));
  const std::string out = tmp("pred-out");
  bevsim::tools::ReportOptions options;
  options.out_dir = out;
  bevsim::tools::write_report({kIdm, kCv, pred}, options);
  for (const char* f : {"plots/prediction1-IoU.png", "plots/prediction1-MSE.png", "plots/prediction1-SignalIoU.png",
                        "plots/prediction1-x-s1-t7.png"})
    EXPECT_TRUE(fs::is_regular_file(out + "/" + f)) << f;
  EXPECT_EQ(cv::imread(out + "/plots/prediction1-x-s1-t7.png").cols, 60);
  const std::string md = bevsim::read_file(out + "/report.md");
  EXPECT_NE(md.find("## Driving-scenario prediction"), std::string::npos);
  EXPECT_NE(md.find("### paper4 (m.pt, logged actions)"), std::string::npos) << md;
  EXPECT_TRUE(has_line(md, "| IoU | model | 0.500 | 0.400 |")) << md;
  EXPECT_TRUE(has_line(md, "| MSE | model | 0.0050 | — |")) << md;
  EXPECT_TRUE(has_line(md, "| IoU | cv | 0.900 | 0.800 |")) << md;
  EXPECT_NE(md.find("![x-s1-t7](plots/prediction1-x-s1-t7.png)"), std::string::npos);
  // The results files' part is as without the prediction file.
  EXPECT_TRUE(has_line(md, "| L2 (m) | cv | 0.120 | **0.200** | 0.700 | 1.200 | 2.000 | 0.844 | 2.300 |"));
  const auto report = nlohmann::json::parse(bevsim::read_file(out + "/report.json"));
  EXPECT_EQ(report["predictions"][0]["summary"]["copy_last"]["MSE@1s"], 0.02);
  EXPECT_NE(bevsim::read_file(out + "/index.html").find("<h2 id=\"prediction\">"), std::string::npos);

  // A prediction file alone makes a report too.
  bevsim::tools::ReportOptions alone;
  alone.out_dir = tmp("pred-alone");
  EXPECT_NO_THROW(bevsim::tools::write_report({pred}, alone));

  const std::string bad = prediction_fixture(tmp("pred-bad"), R"({"IoU@0.5s": "high"})");
  const std::string msg = error_of([&] { bevsim::tools::load_prediction_input(bad); });
  EXPECT_NE(msg.find(bad + ": summary.model.IoU@0.5s: expected a number"), std::string::npos) << msg;

  // Results of eval-open name scenes `<scenario>:<ego>`: a report takes them.
  const std::string eval = tmp("eval-open") + "/results.json";
  fs::create_directories(fs::path(eval).parent_path());
  std::string doc = bevsim::read_file(kCv);
  for (std::size_t at = doc.find("\"name\": \"merge\""); at != std::string::npos; at = doc.find("\"name\": \"merge\"", at + 1))
    doc.replace(at, std::string("\"name\": \"merge\"").size(), "\"name\": \"merge:ego\"");
  std::ofstream(eval) << doc;
  bool colon = false;
  for (const auto& s : bevsim::tools::load_report_input(eval).scenarios) colon = colon || s.name == "merge:ego";
  EXPECT_TRUE(colon) << doc;
}

TEST(ReportCurves, TrainAndFinetuneCurvesBecomePlotsOfTheirSeries) {
  const std::string dir = tmp("curves");
  fs::create_directories(dir);
  const std::string train = dir + "/m.train.csv", finetune = dir + "/m2.finetune.csv";
  std::ofstream(train) << "step,split,total,decision_mse,prediction_mse,lr,samples_per_s\n"
                       << "0,val,1.0,0.5,0.02,0.001,\n"
                       << "10,train,0.8,0.4,0.01,0.001,12.5\n"
                       << "20,train,0.6,0.3,0.008,0.001,12.0\n"
                       << "20,val,0.7,0.35,0.009,0.001,\n";
  std::ofstream(finetune)
      << "step,kind,scenario,seed,status,ticks,cr,orda,progress_m,total,decision_mse,prediction_mse,rollout_samples,lr\n"
      << "0,eval,a,1,ok,300,1.0,0.0,100.0,,,,0,0.0001\n"
      << "0,eval,b,1,ok,300,0.0,1.0,200.0,,,,0,0.0001\n"
      << "0,eval,c,1,failed,0,,,,,,,0,0.0001\n"
      << "1,rollout,a,1,ok,300,0.0,0.0,90.0,0.3,0.05,0.002,16,0.0001\n"
      << "2,rollout,b,1,ok,300,1.0,0.0,80.0,0.4,0.07,0.004,16,0.0001\n"
      << "2,eval,a,1,ok,300,0.0,0.0,120.0,,,,0,0.0001\n"
      << "2,eval,b,1,ok,300,0.0,0.0,220.0,,,,0,0.0001\n";
  ASSERT_TRUE(bevsim::tools::is_curves_file(train));
  ASSERT_TRUE(bevsim::tools::is_curves_file(finetune));
  EXPECT_FALSE(bevsim::tools::is_curves_file(kIdm));

  using Points = std::vector<std::pair<double, double>>;
  const bevsim::tools::CurvesInput t = bevsim::tools::load_curves_input(train);
  EXPECT_EQ(t.kind, "train");
  ASSERT_EQ(t.plots.size(), 2u);
  EXPECT_EQ(t.plots[0].series[0].points, (Points{{10, 0.4}, {20, 0.3}}));  // decision, train
  EXPECT_EQ(t.plots[0].series[1].points, (Points{{0, 0.5}, {20, 0.35}}));  // decision, val
  EXPECT_EQ(t.plots[1].series[1].points, (Points{{0, 0.02}, {20, 0.009}}));

  const bevsim::tools::CurvesInput f = bevsim::tools::load_curves_input(finetune);
  EXPECT_EQ(f.kind, "finetune");
  ASSERT_EQ(f.plots.size(), 3u);
  // Evaluations: the mean over the scenarios that were scored (the failed one has no value).
  EXPECT_EQ(f.plots[0].series[0].points, (Points{{0, 0.5}, {2, 0.0}}));  // CR
  EXPECT_EQ(f.plots[0].series[1].points, (Points{{0, 0.5}, {2, 0.0}}));  // ORda
  EXPECT_EQ(f.plots[1].series[0].points, (Points{{0, 150.0}, {2, 170.0}}));
  // Rollout losses; prediction MSE drawn x 100.
  EXPECT_EQ(f.plots[2].series[0].points, (Points{{1, 0.05}, {2, 0.07}}));
  ASSERT_EQ(f.plots[2].series[1].points.size(), 2u);
  EXPECT_DOUBLE_EQ(f.plots[2].series[1].points[1].second, 0.4);

  // A report with them has a training-curves section with one 640 x 380 plot per curve plot.
  bevsim::tools::ReportOptions options;
  options.out_dir = tmp("curves-report");
  options.draw_maps = false;
  bevsim::tools::write_report({kIdm, train, finetune}, options);
  const std::string md = bevsim::read_file(options.out_dir + "/report.md");
  EXPECT_NE(md.find("## Training curves"), std::string::npos) << md;
  EXPECT_NE(md.find("![decision MSE ((10 m)^2)](plots/curves-1-1.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("(plots/curves-2-3.png)"), std::string::npos) << md;
  const cv::Mat plot = cv::imread(options.out_dir + "/plots/curves-2-1.png");
  EXPECT_EQ(plot.cols, 640);
  EXPECT_EQ(plot.rows, 380);
  const auto report = nlohmann::json::parse(bevsim::read_file(options.out_dir + "/report.json"));
  ASSERT_EQ(report["curves"].size(), 2u);
  EXPECT_EQ(report["curves"][1]["kind"], "finetune");
  EXPECT_EQ(report["curves"][1]["plots"].size(), 3u);

  // Bad rows name the file, the line and the field.
  std::ofstream(train, std::ios::app) << "30,train,0.5,abc,0.007,0.001,11.0\n";
  std::string msg = error_of([&] { bevsim::tools::load_curves_input(train); });
  EXPECT_NE(msg.find(train + ":6: decision_mse: `abc` is not a finite number"), std::string::npos) << msg;
  std::ofstream(finetune, std::ios::app) << "3,rollout,a\n";
  msg = error_of([&] { bevsim::tools::load_curves_input(finetune); });
  EXPECT_NE(msg.find(finetune + ":9: 3 fields, expected 14"), std::string::npos) << msg;
}

TEST(Report, MarkupInNamesFromAResultsFileIsTextInReportMd) {
  const std::string dir = tmp("markup");
  fs::create_directories(dir + "/r");
  nlohmann::json doc = nlohmann::json::parse(bevsim::read_file(kIdm));
  doc["suite"] = "<script>alert(1)</script>";
  std::ofstream(dir + "/r/results.json") << doc.dump();
  bevsim::tools::ReportOptions options;
  options.out_dir = dir + "/out";
  options.draw_maps = false;
  options.labels = {"a\n<img src=x>"};
  bevsim::tools::write_report({dir + "/r/results.json"}, options);
  const std::string md = bevsim::read_file(options.out_dir + "/report.md");
  EXPECT_EQ(md.find("<script>"), std::string::npos) << md;
  EXPECT_EQ(md.find("<img"), std::string::npos) << md;
  EXPECT_NE(md.find("# bevsim report: &lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos) << md;
  EXPECT_NE(md.find("Compared: a &lt;img src=x&gt; (1 results files)."), std::string::npos) << md;
}

}  // namespace
