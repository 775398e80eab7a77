// report.md: the paper's table, plots, per-scenario tables and provenance as Markdown.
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

// The prediction sections: per file, its summary table, plots and strips.
namespace {

void prediction_markdown(std::ostringstream& md, const std::vector<PredictionSection>& predictions) {
  if (predictions.empty()) return;
  md << "## Driving-scenario prediction\n\n" << kPredictionNote << "\n\n";
  for (const PredictionSection& p : predictions) {
    md << "### " << md_escape(p.input.label) << "\n\n" << p.input.scenes << " scenes from `" << md_escape(p.input.path)
       << "`.\n\n";
    const PredictionTable t = prediction_table(p.input);
    md << "| Measure | Method |";
    for (const std::string& c : t.columns) md << " @" << c << " |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < t.columns.size(); ++i) md << "---:|";
    md << "\n";
    for (const PredictionTable::Row& r : t.rows) {
      md << "| " << r.measure << " | " << md_escape(r.method) << " |";
      for (const std::string& c : r.cells) md << " " << c << " |";
      md << "\n";
    }
    md << "\n";
    for (const Plot& plot : p.plots) md << "![" << plot.metric << " versus horizon](" << plot.file << ")\n";
    for (const PredictionSection::Strip& s : p.strips) md << "\n![" << md_escape(s.caption) << "](" << s.file << ")\n";
    md << "\n";
  }
}

void curves_markdown(std::ostringstream& md, const std::vector<CurvesSection>& curves) {
  if (curves.empty()) return;
  md << "## Training curves\n\n" << kCurvesNote << "\n\n";
  for (const CurvesSection& c : curves) {
    md << "### `" << md_escape(c.input.path) << "` (" << c.input.kind << ")\n\n";
    for (const Plot& plot : c.plots) md << "![" << md_escape(plot.metric) << "](" << plot.file << ")\n";
    md << "\n";
  }
}

}  // namespace

std::string markdown(const std::vector<ReportInput>& inputs, const std::vector<PredictionSection>& predictions,
                     const std::vector<CurvesSection>& curves, const PaperTable& table, const std::vector<Plot>& plots,
                     const std::vector<ScenarioGroup>& groups, const std::vector<std::string>& notes) {
  std::ostringstream md;
  md << "# bevsim report: " << md_escape(suites_text(inputs)) << "\n\n";
  md << "Compared: " << md_escape(join_labels(inputs)) << " (" << inputs.size() << " results files).\n\n";
  md << "## Metrics in the paper's layout\n\n" << paper_table_markdown(table) << "\n" << kTableNote << "\n\n";
  if (!table.metrics_without_data.empty()) {
    md << "No input has ";
    for (std::size_t i = 0; i < table.metrics_without_data.size(); ++i)
      md << (i ? ", " : "") << table.metrics_without_data[i];
    md << "; those rows are left out.\n\n";
  }
  const DrivingRecord record = driving_record(inputs);
  md << "## Driving record\n\n| Policy |";
  for (const std::string& c : record.columns) md << " " << c << " |";
  md << "\n|---|";
  for (std::size_t c = 0; c < record.columns.size(); ++c) md << "---:|";
  md << "\n";
  for (std::size_t i = 0; i < record.rows.size(); ++i) {
    md << "| " << md_escape(record.rows[i][0]) << (record.stalls[i] ? " **(stalls)**" : "") << " |";
    for (std::size_t c = 1; c < record.rows[i].size(); ++c) md << " " << record.rows[i][c] << " |";
    md << "\n";
  }
  md << "\n" << kDrivingRecordNote << "\n\n";
  if (!plots.empty()) {
    md << "## Metrics versus horizon\n\n";
    for (const Plot& p : plots) md << "![" << p.metric << " versus horizon](" << p.file << ")\n";
    md << "\n";
  }
  prediction_markdown(md, predictions);
  curves_markdown(md, curves);
  const std::vector<std::string> columns = scenario_columns(inputs);
  md << "## Scenarios\n\n| Scenario | Seed | Policy | Status | distance (m) | collisions |";
  for (const std::string& c : columns) md << " " << c << " |";
  md << " Picture |\n|---|---:|---|---|---:|---:|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---:|";
  md << "---|\n";
  for (const ScenarioGroup& g : groups)
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const ScenarioResult* r = g.results[i];
      if (!r) continue;
      md << "| " << md_escape(g.name) << " | " << g.seed << " | " << md_escape(inputs[i].label) << " | "
         << md_escape(r->status + (r->error.empty() ? "" : ": " + r->error)) << " | "
         << format_value(r->ego_distance_m) << " | " << collision_count(*r) << " |";
      for (const std::string& c : columns) {
        const auto it = r->metrics.find(c);
        md << " " << (it == r->metrics.end() ? "—" : format_value(it->second)) << " |";
      }
      md << " " << (g.picture.empty() ? "—" : "[picture](" + g.picture + ")") << " |\n";
    }
  md << "\n## Scenario pictures\n\nEach picture shows the road map, the reference (expert) path dashed in black, "
        "every policy's executed path in its colour (a dot where it ends), and collisions as red crosses.\n\n";
  for (const ScenarioGroup& g : groups) {
    if (g.picture.empty()) continue;
    md << "### " << g.name << ", seed " << g.seed << "\n\n![" << g.name << " seed " << g.seed << "](" << g.picture
       << ")\n\n";
    if (!g.map_note.empty()) md << "*" << g.map_note << "*\n\n";
  }
  md << "## Provenance\n\n| |";
  for (const ReportInput& in : inputs) md << " " << md_escape(in.label) << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < inputs.size(); ++i) md << "---|";
  md << "\n";
  for (const ProvenanceRow& row : provenance_rows()) {
    md << "| " << row.title << " |";
    for (const ReportInput& in : inputs) md << " " << md_escape(row.value(in)) << " |";
    md << "\n";
  }
  if (!notes.empty()) {
    md << "\n## Notes\n\n";
    for (const std::string& n : notes) md << "- " << md_escape(n) << "\n";
  }
  return md.str();
}

}  // namespace bevsim::tools::report_detail
