// The report's tables: the paper's table (metric x horizon per policy, best in bold) and the
// summary and per-scenario CSVs.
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

namespace bevsim::tools {

using namespace report_detail;

std::string format_value(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  if (std::string(buf) == "-0.000") return "0.000";
  return buf;
}

PaperTable paper_table(const std::vector<ReportInput>& inputs) {
  PaperTable table;
  for (const char* metric : kPaperMetrics) {
    std::vector<PaperRow> rows;
    bool any = false;
    for (const ReportInput& in : inputs) {
      PaperRow row;
      row.metric = metric;
      row.label = in.label;
      double sum = 0.0;
      bool all = true;
      for (std::size_t c = 0; c < kPaperHorizonsS.size(); ++c) {
        const auto it = in.summary.find(metric_key(metric, kPaperHorizonsS[c]));
        if (it == in.summary.end()) {
          all = false;
          continue;
        }
        row.cells[c].value = it->second;
        sum += it->second;
        any = true;
      }
      const std::string avg_key = std::string(metric) + "@avg";  // metric_average_key() is open-loop only
      if (const auto it = in.summary.find(avg_key); it != in.summary.end()) {
        row.cells[kPaperAverageColumn].value = it->second;
        any = true;
      } else if (all) {
        row.cells[kPaperAverageColumn].value = sum / kPaperHorizonsS.size();
      }
      if (const auto it = in.summary.find(std::string(metric) + "@full"); it != in.summary.end()) {
        row.cells[kPaperFullColumn].value = it->second;
        any = true;
      }
      rows.push_back(row);
    }
    if (!any) {
      table.metrics_without_data.push_back(metric);
      continue;
    }
    // Best = lowest shown value, so that two values printed alike are both bold.
    for (std::size_t c = 0; c < kPaperColumns; ++c) {
      std::optional<std::string> best;
      double best_value = 0.0;
      for (const PaperRow& row : rows)
        if (row.cells[c].value) {
          const double shown = std::stod(format_value(*row.cells[c].value));
          if (!best || shown < best_value) {
            best_value = shown;
            best = format_value(shown);
          }
        }
      for (PaperRow& row : rows)
        row.cells[c].best = row.cells[c].value && best && format_value(*row.cells[c].value) == *best;
    }
    table.rows.insert(table.rows.end(), rows.begin(), rows.end());
  }
  return table;
}

std::string paper_table_markdown(const PaperTable& table) {
  std::ostringstream md;
  md << "| Metric | Policy |";
  for (std::size_t c = 0; c < kPaperColumns; ++c) md << " " << column_title(c) << " |";
  md << "\n|---|---|";
  for (std::size_t c = 0; c < kPaperColumns; ++c) md << "---:|";
  md << "\n";
  for (const PaperRow& row : table.rows) {
    md << "| " << row.metric << " (" << unit_label(row.metric) << ") | " << md_escape(row.label) << " |";
    for (const PaperCell& cell : row.cells) {
      if (!cell.value) md << " — |";
      else if (cell.best) md << " **" << format_value(*cell.value) << "** |";
      else md << " " << format_value(*cell.value) << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string summary_csv(const std::vector<ReportInput>& inputs) {
  std::string out = "policy,metric,value\n";
  for (const ReportInput& in : inputs)
    for (const auto& [key, v] : in.summary) out += csv_field(in.label) + "," + csv_field(key) + "," + number_text(v) + "\n";
  return out;
}

std::string scenarios_csv(const std::vector<ReportInput>& inputs) {
  std::set<std::string> keys;
  for (const ReportInput& in : inputs)
    for (const ScenarioResult& r : in.scenarios)
      for (const auto& [key, v] : r.metrics) keys.insert(key);
  std::string out = "policy,scenario,seed,status";
  for (const std::string& k : keys) out += "," + csv_field(k);
  out += "\n";
  for (const ReportInput& in : inputs)
    for (const ScenarioResult& r : in.scenarios) {
      out += csv_field(in.label) + "," + csv_field(r.name) + "," + std::to_string(r.seed) + "," + csv_field(r.status);
      for (const std::string& k : keys) {
        const auto it = r.metrics.find(k);
        out += "," + (it == r.metrics.end() ? std::string() : number_text(it->second));
      }
      out += "\n";
    }
  return out;
}

}  // namespace bevsim::tools
