#include "metrics/table3_report.hpp"

#include <cstdio>

namespace peacock::metrics {

Table3Row paperMbpRow() { return {"MBP (paper)", {326.90, 773.642, 2.37, 11641.75, 35.61, 15.05}}; }

Table3Row paperPeacockRow() {
  return {"Ours (paper)", {140.24, 467.327, 3.33, 27712.125, 154.82, 46.46}};
}

std::string table3Markdown(const std::vector<Table3Row>& rows) {
  std::string out =
      "| Algorithm | Duration (s) | Flight length (m) | Avg. velocity (m/s) | Mapped volume (m^3) "
      "| Avg. rate of mapping (m^3/s) | Mapping efficiency (m^3/m) |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Table3Row& row : rows) {
    const Table3Metrics& m = row.metrics;
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %.2f | %.3f | %.2f | %.3f | %.2f | %.2f |\n",
                  row.label.c_str(), m.duration_s, m.flight_length_m, m.average_velocity_mps,
                  m.mapped_volume_m3, m.average_rate_of_mapping_m3ps, m.mapping_efficiency_m3pm);
    out += line;
  }
  return out;
}

}  // namespace peacock::metrics
