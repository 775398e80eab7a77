// The HTML report in a real headless browser (Debian's chromium): the page loads offline, the
// paper table is in the DOM with the expected cells, and a screenshot shows it rendered.
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/io.hpp"
#include "tools/report/report.hpp"

namespace {
namespace fs = std::filesystem;

const std::string kFixtures = std::string(BEVSIM_SOURCE_DIR) + "/tests/tools/fixtures/report";
const char* kChromium = "/usr/bin/chromium";

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Flags that keep chromium from reaching the network or a user profile: the page must render
// from the file alone.
std::string chromium_command(const std::string& profile, const std::string& args) {
  return std::string("timeout 120 ") + kChromium +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --disable-dev-shm-usage --user-data-dir=" + profile + " " + args;
}

TEST(ReportBrowser, ChromiumLoadsThePageAndFindsTheTable) {
  ASSERT_TRUE(fs::exists(kChromium)) << kChromium << " is missing: run tools/install-deps.sh (it installs chromium)";
  const fs::path dir = bevsim::test::test_tmp_dir("report_browser");
  fs::remove_all(dir);
  fs::create_directories(dir);
  bevsim::tools::ReportOptions options;
  options.out_dir = (dir / "report").string();
  bevsim::tools::write_report({kFixtures + "/idm/results.json", kFixtures + "/cv/results.json"}, options);
  const std::string page = "file://" + fs::absolute(dir / "report" / "index.html").string();

  const std::string dom_path = (dir / "dom.html").string(), log = (dir / "chromium.log").string();
  ASSERT_EQ(shell(chromium_command((dir / "profile-dom").string(), "--dump-dom " + page) + " >" + dom_path + " 2>" + log), 0)
      << bevsim::read_file(log);
  const std::string dom = bevsim::read_file(dom_path);
  ASSERT_NE(dom.find("<table id=\"paper-table\">"), std::string::npos) << dom.substr(0, 2000);
  // The parsed table: its header, a rowspan'd metric and bold best cells.
  EXPECT_NE(dom.find("<th>@0.5s</th><th>@1s</th><th>@2s</th><th>@3s</th><th>@4s</th><th>Average</th>"),
            std::string::npos);
  EXPECT_NE(dom.find("<th rowspan=\"2\">L2 (m)</th><td>idm</td><td class=\"num best\"><b>0.100</b></td>"),
            std::string::npos);
  EXPECT_NE(dom.find("<td>cv</td><td class=\"num\">0.120</td><td class=\"num best\"><b>0.200</b></td>"),
            std::string::npos);
  EXPECT_NE(dom.find("<table id=\"scenario-table\">"), std::string::npos);
  EXPECT_NE(dom.find("<table id=\"provenance-table\">"), std::string::npos);
  EXPECT_NE(dom.find("0011223344556677"), std::string::npos);

  const std::string shot = (dir / "report.png").string();
  ASSERT_EQ(shell(chromium_command((dir / "profile-shot").string(),
                                   "--hide-scrollbars --window-size=1280,2000 --screenshot=" + shot + " " + page) +
                  " >" + log + " 2>&1"),
            0)
      << bevsim::read_file(log);
  const cv::Mat image = cv::imread(shot);
  ASSERT_FALSE(image.empty()) << shot;
  EXPECT_EQ(image.cols, 1280);
  EXPECT_EQ(image.rows, 2000);
  // The best cells' CSS background (#e7f5e7) shows that the page rendered with its inline style.
  int best_pixels = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) best_pixels += image.at<cv::Vec3b>(y, x) == cv::Vec3b(0xe7, 0xf5, 0xe7);
  EXPECT_GT(best_pixels, 2000) << shot;
}

}  // namespace
