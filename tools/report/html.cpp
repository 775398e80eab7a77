// index.html: the same content as report.md in one self-contained page (CSS inline, pictures
// as data: URIs), so that it can be attached to a CI run or mailed.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "sim/score/metrics.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "tools/common.hpp"
#include "tools/report/parts.hpp"

namespace bevsim::tools::report_detail {
namespace {

const char* kCss = R"(body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:24px auto;max-width:1200px;color:#222;padding:0 16px}
h1{font-size:1.6em;margin-bottom:.2em}h2{margin-top:1.6em;border-bottom:1px solid #ddd;padding-bottom:.2em}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}
th,td{border:1px solid #ccc;padding:4px 9px}th{background:#f0f2f5;text-align:left}
tr.stalls td{background:#fde8e8}
td.num{text-align:right;font-variant-numeric:tabular-nums}td.best{background:#e7f5e7}
tr.group-start td{border-top:2px solid #888}
.note{color:#555;font-size:.9em;max-width:900px}.status-failed{color:#b00020;font-weight:600}
figure{display:inline-block;margin:8px 12px 16px 0;vertical-align:top}figcaption{font-size:.9em;color:#444}
img{max-width:100%;border:1px solid #ddd}.plots figure{width:calc(50% - 16px);margin-right:8px}.swatch{display:inline-block;width:12px;height:12px;margin-right:4px;vertical-align:middle}
)";

// Markdown's `code` spans as HTML <code>, for text shared by both pages.
std::string code_spans(const std::string& escaped) {
  std::string out;
  bool open = false;
  for (char c : escaped) {
    if (c != '`') {
      out += c;
      continue;
    }
    out += open ? "</code>" : "<code>";
    open = !open;
  }
  return open ? out + "</code>" : out;
}

std::string img_tag(const std::string& png, const std::string& alt) {
  return "<img alt=\"" + markup_escape(alt) + "\" src=\"data:image/png;base64," + base64(png) + "\">";
}

}  // namespace

namespace {

void prediction_html(std::ostringstream& h, const std::vector<PredictionSection>& predictions) {
  if (predictions.empty()) return;
  h << "<h2 id=\"prediction\">Driving-scenario prediction</h2>\n<p class=\"note\">" << markup_escape(kPredictionNote)
    << "</p>\n";
  for (const PredictionSection& p : predictions) {
    h << "<h3>" << markup_escape(p.input.label) << "</h3>\n<p>" << p.input.scenes << " scenes from <code>"
      << markup_escape(p.input.path) << "</code>.</p>\n<table>\n<thead><tr><th>Measure</th><th>Method</th>";
    const PredictionTable t = prediction_table(p.input);
    for (const std::string& c : t.columns) h << "<th>@" << markup_escape(c) << "</th>";
    h << "</tr></thead>\n<tbody>\n";
    for (const PredictionTable::Row& r : t.rows) {
      h << "<tr><td>" << r.measure << "</td><td>" << markup_escape(r.method) << "</td>";
      for (const std::string& c : r.cells) h << "<td class=\"num\">" << c << "</td>";
      h << "</tr>\n";
    }
    h << "</tbody>\n</table>\n<div class=\"plots\">\n";
    for (const Plot& plot : p.plots)
      h << "<figure>" << img_tag(plot.png, plot.metric + " versus horizon") << "<figcaption>" << markup_escape(plot.metric)
        << " versus horizon</figcaption></figure>\n";
    h << "</div>\n";
    for (const PredictionSection::Strip& s : p.strips)
      h << "<figure>" << img_tag(s.png, s.caption) << "<figcaption>" << markup_escape(s.caption) << "</figcaption></figure>\n";
  }
}

void curves_html(std::ostringstream& h, const std::vector<CurvesSection>& curves) {
  if (curves.empty()) return;
  h << "<h2 id=\"curves\">Training curves</h2>\n<p class=\"note\">" << markup_escape(kCurvesNote) << "</p>\n";
  for (const CurvesSection& c : curves) {
    h << "<h3><code>" << markup_escape(c.input.path) << "</code> (" << markup_escape(c.input.kind)
      << ")</h3>\n<div class=\"plots\">\n";
    for (const Plot& plot : c.plots)
      h << "<figure>" << img_tag(plot.png, plot.metric) << "<figcaption>" << markup_escape(plot.metric)
        << "</figcaption></figure>\n";
    h << "</div>\n";
  }
}

}  // namespace

std::string html(const std::vector<ReportInput>& inputs, const std::vector<PredictionSection>& predictions,
                 const std::vector<CurvesSection>& curves, const PaperTable& table, const std::vector<Plot>& plots,
                 const std::vector<ScenarioGroup>& groups, const std::vector<std::string>& notes) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>bevsim report: "
    << markup_escape(suites_text(inputs)) << "</title>\n<style>\n" << kCss << "</style>\n</head>\n<body>\n";
  h << "<h1>bevsim report: " << markup_escape(suites_text(inputs)) << "</h1>\n<p>Compared: ";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const cv::Scalar c = policy_colour(i);
    char rgb[16];
    std::snprintf(rgb, sizeof rgb, "#%02x%02x%02x", static_cast<int>(c[2]), static_cast<int>(c[1]),
                  static_cast<int>(c[0]));
    h << (i ? ", " : "") << "<span class=\"swatch\" style=\"background:" << rgb << "\"></span>"
      << markup_escape(inputs[i].label);
  }
  h << " (" << inputs.size() << " results files).</p>\n";

  h << "<h2 id=\"paper\">Metrics in the paper's layout</h2>\n<table id=\"paper-table\">\n<thead><tr><th>Metric</th>"
       "<th>Policy</th>";
  for (std::size_t c = 0; c < kPaperColumns; ++c) h << "<th>" << column_title(c) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const PaperRow& row = table.rows[i];
    const bool first = i == 0 || table.rows[i - 1].metric != row.metric;
    h << "<tr" << (first ? " class=\"group-start\"" : "") << ">";
    if (first) {
      std::size_t span = 0;
      while (i + span < table.rows.size() && table.rows[i + span].metric == row.metric) ++span;
      h << "<th rowspan=\"" << span << "\">" << row.metric << " (" << unit_label(row.metric) << ")</th>";
    }
    h << "<td>" << markup_escape(row.label) << "</td>";
    for (const PaperCell& cell : row.cells) {
      if (!cell.value) h << "<td class=\"num\">—</td>";
      else if (cell.best) h << "<td class=\"num best\"><b>" << format_value(*cell.value) << "</b></td>";
      else h << "<td class=\"num\">" << format_value(*cell.value) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n<p class=\"note\">" << code_spans(markup_escape(kTableNote)) << "</p>\n";
  if (!table.metrics_without_data.empty()) {
    h << "<p class=\"note\">No input has ";
    for (std::size_t i = 0; i < table.metrics_without_data.size(); ++i)
      h << (i ? ", " : "") << table.metrics_without_data[i];
    h << "; those rows are left out.</p>\n";
  }

  const DrivingRecord record = driving_record(inputs);
  h << "<h2 id=\"record\">Driving record</h2>\n<table id=\"record-table\">\n<thead><tr><th>Policy</th>";
  for (const std::string& c : record.columns) h << "<th>" << markup_escape(c) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < record.rows.size(); ++i) {
    h << "<tr" << (record.stalls[i] ? " class=\"stalls\"" : "") << "><td>" << markup_escape(record.rows[i][0])
      << (record.stalls[i] ? " <b>(stalls)</b>" : "") << "</td>";
    for (std::size_t c = 1; c < record.rows[i].size(); ++c) h << "<td class=\"num\">" << record.rows[i][c] << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n<p class=\"note\">" << markup_escape(kDrivingRecordNote) << "</p>\n";

  if (!plots.empty()) {
    h << "<h2 id=\"plots\">Metrics versus horizon</h2>\n<div class=\"plots\">\n";
    for (const Plot& p : plots)
      h << "<figure>" << img_tag(p.png, p.metric + " versus horizon") << "<figcaption>" << markup_escape(p.metric)
        << " versus horizon</figcaption></figure>\n";
    h << "</div>\n";
  }

  prediction_html(h, predictions);
  curves_html(h, curves);
  const std::vector<std::string> columns = scenario_columns(inputs);
  h << "<h2 id=\"scenarios\">Scenarios</h2>\n<table id=\"scenario-table\">\n<thead><tr><th>Scenario</th><th>Seed</th>"
       "<th>Policy</th><th>Status</th><th>distance (m)</th><th>collisions</th>";
  for (const std::string& c : columns) h << "<th>" << markup_escape(c) << "</th>";
  h << "<th>Picture</th></tr></thead>\n<tbody>\n";
  for (const ScenarioGroup& g : groups) {
    bool first = true;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const ScenarioResult* r = g.results[i];
      if (!r) continue;
      h << "<tr" << (first ? " class=\"group-start\"" : "") << "><td>" << markup_escape(g.name) << "</td><td class=\"num\">"
        << g.seed << "</td><td>" << markup_escape(inputs[i].label) << "</td><td"
        << (r->status == "ok" ? "" : " class=\"status-failed\"") << ">"
        << markup_escape(r->status + (r->error.empty() ? "" : ": " + r->error)) << "</td><td class=\"num\">"
        << format_value(r->ego_distance_m) << "</td><td class=\"num\">" << collision_count(*r) << "</td>";
      for (const std::string& c : columns) {
        const auto it = r->metrics.find(c);
        h << "<td class=\"num\">" << (it == r->metrics.end() ? "—" : format_value(it->second)) << "</td>";
      }
      h << "<td>" << (g.picture.empty() ? "—" : "<a href=\"#" + g.anchor() + "\">picture</a>") << "</td></tr>\n";
      first = false;
    }
  }
  h << "</tbody>\n</table>\n";

  h << "<h2 id=\"pictures\">Scenario pictures</h2>\n<p class=\"note\">The road map, the reference (expert) path "
       "dashed in black, every policy's executed path in its colour (a dot where it ends), and collisions as red "
       "crosses. North is up.</p>\n";
  for (const ScenarioGroup& g : groups) {
    if (g.picture.empty()) continue;
    h << "<figure id=\"" << g.anchor() << "\">" << img_tag(g.png, g.name + " seed " + std::to_string(g.seed))
      << "<figcaption>" << markup_escape(g.name) << ", seed " << g.seed
      << (g.map_note.empty() ? "" : " — " + markup_escape(g.map_note)) << "</figcaption></figure>\n";
  }

  h << "<h2 id=\"provenance\">Provenance</h2>\n<table id=\"provenance-table\">\n<thead><tr><th></th>";
  for (const ReportInput& in : inputs) h << "<th>" << markup_escape(in.label) << "</th>";
  h << "</tr></thead>\n<tbody>\n";
  for (const ProvenanceRow& row : provenance_rows()) {
    h << "<tr><th>" << row.title << "</th>";
    for (const ReportInput& in : inputs) h << "<td>" << markup_escape(row.value(in)) << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n";
  if (!notes.empty()) {
    h << "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
    for (const std::string& n : notes) h << "<li>" << markup_escape(n) << "</li>\n";
    h << "</ul>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace bevsim::tools::report_detail
