#include "metrics/report/episode_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "env/core/input_error.hpp"
#include "metrics/io/number_format.hpp"
#include "metrics/report/suite_tables.hpp"

namespace peacock::metrics {
namespace {

constexpr const char* kTextColumns[] = {"scenario", "planner", "label",  "variant",
                                        "mode",     "seed",    "status", "collisions"};
constexpr std::size_t kTextColumnCount = std::size(kTextColumns);

std::vector<std::string> headerColumns() {
  std::vector<std::string> columns(std::begin(kTextColumns), std::end(kTextColumns));
  for (const std::string& c : episodeTableValueColumns()) columns.push_back(c);
  return columns;
}

// Labels are letters, digits and "-_=.+" (bench/suite/suite_file.cpp), statuses and scenario names
// are names too; a field that holds a separator anyway is refused rather than written
// ambiguously.
void appendField(std::string& out, const std::string& text) {
  if (text.find_first_of(",\"\n\r") != std::string::npos)
    throw std::invalid_argument("episodes.csv: a name holds a comma, quote or line break: " + text);
  out += text;
}

void appendValue(std::string& out, double value) {
  if (std::isfinite(value)) appendShortest(out, value);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

const std::vector<std::string>& episodeTableValueColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"end_time_s"};
    for (const SuiteMetric& m : suiteMetrics()) c.emplace_back(m.csv_name);
    c.emplace_back("planning_cpu_median_ms");
    c.emplace_back("planning_cpu_p99_ms");
    return c;
  }();
  return columns;
}

double EpisodeRow::value(const std::string& column) const {
  const auto it = values.find(column);
  return it == values.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

std::string episodeTableCsv(const std::vector<SuiteEpisode>& episodes) {
  std::string out;
  const std::vector<std::string> header = headerColumns();
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += "\n";
  const double undefined = std::numeric_limits<double>::quiet_NaN();
  for (const SuiteEpisode& e : episodes) {
    for (const std::string* text :
         {&e.meta.scenario, &e.meta.planner, &e.meta.label, &e.meta.variant, &e.meta.mode}) {
      appendField(out, *text);
      out += ",";
    }
    out += std::to_string(e.meta.seed) + ",";
    appendField(out, e.record.status);
    out += "," + std::to_string(e.record.collisions) + ",";
    appendValue(out, e.has_metrics ? e.record.end_time_s : undefined);
    for (const SuiteMetric& m : suiteMetrics()) {
      out += ",";
      appendValue(out, e.has_metrics ? m.value(e.record) : undefined);
    }
    out += ",";
    appendValue(out, e.timing ? e.timing->planning_cpu_ms.p50 : undefined);
    out += ",";
    appendValue(out, e.timing ? e.timing->planning_cpu_ms.p99 : undefined);
    out += "\n";
  }
  return out;
}

std::vector<EpisodeRow> parseEpisodeTableCsv(const std::string& text, const std::string& file) {
  const std::vector<std::string> header = headerColumns();
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  if (!std::getline(in, line))
    throw env::InputError(file, 1, "header", "expected the episodes.csv header, got an empty file");
  ++line_number;
  if (splitFields(line) != header)
    throw env::InputError(file, 1, "header",
                          "expected the header written by this build's `suite report` (" +
                              std::to_string(header.size()) +
                              " columns beginning scenario,planner,label); rerun `peacock-bench "
                              "suite report` on the results folder");
  std::vector<EpisodeRow> rows;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> fields = splitFields(line);
    if (fields.size() != header.size())
      throw env::InputError(file, line_number, "line",
                            "expected " + std::to_string(header.size()) + " fields, got " +
                                std::to_string(fields.size()));
    const auto whole = [&](std::size_t column) {
      const std::string& f = fields[column];
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), value);
      if (f.empty() || error != std::errc() || end != f.data() + f.size())
        throw env::InputError(file, line_number, header[column],
                              "expected a whole number >= 0, got '" + f + "'");
      return value;
    };
    EpisodeRow row;
    row.scenario = fields[0];
    row.planner = fields[1];
    row.label = fields[2];
    row.variant = fields[3];
    row.mode = fields[4];
    row.seed = whole(5);
    row.status = fields[6];
    row.collisions = whole(7);
    if (row.scenario.empty() || row.label.empty() || row.mode.empty() || row.status.empty())
      throw env::InputError(file, line_number, "line",
                            "expected a scenario, label, mode and status in every line");
    for (std::size_t c = kTextColumnCount; c < header.size(); ++c) {
      const std::string& f = fields[c];
      double value = std::numeric_limits<double>::quiet_NaN();
      if (!f.empty()) {
        const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), value);
        if (error != std::errc() || end != f.data() + f.size() || !std::isfinite(value))
          throw env::InputError(file, line_number, header[c],
                                "expected a finite number or an empty field, got '" + f + "'");
      }
      row.values[header[c]] = value;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<EpisodeRow> readEpisodeTableCsv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw env::InputError(file.string(), 0, "file", "expected an episodes.csv file to read");
  std::stringstream text;
  text << in.rdbuf();
  return parseEpisodeTableCsv(text.str(), file.string());
}

}  // namespace peacock::metrics
