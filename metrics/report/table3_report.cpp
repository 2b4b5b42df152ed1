#include "metrics/report/table3_report.hpp"

#include <cstdio>

namespace peacock::metrics {

Table3Row paperMbpRow() { return {"MBP (paper)", {326.90, 773.642, 2.37, 11641.75, 35.61, 15.05}}; }

Table3Row paperPeacockRow() {
  // As printed; the other columns imply 21,712 m^3 (see the header).
  return {"Ours (paper)", {140.24, 467.327, 3.33, 27712.125, 154.82, 46.46}, 21712.0};
}

double impliedMappedVolume(const Table3Metrics& m) {
  if (!(m.duration_s > 0.0) || !(m.flight_length_m > 0.0)) return 0.0;
  return 0.5 * (m.average_rate_of_mapping_m3ps * m.duration_s +
                m.mapping_efficiency_m3pm * m.flight_length_m);
}

std::string table3Markdown(const std::vector<Table3Row>& rows) {
  std::string out =
      "| Algorithm | Duration (s) | Flight length (m) | Avg. velocity (m/s) | Mapped volume (m^3) "
      "| Avg. rate of mapping (m^3/s) | Mapping efficiency (m^3/m) |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  std::string notes;
  for (const Table3Row& row : rows) {
    const Table3Metrics& m = row.metrics;
    char volume[96];
    if (row.implied_mapped_volume_m3 > 0.0) {
      std::snprintf(volume, sizeof volume, "%.3f (implied %.1f)*", m.mapped_volume_m3,
                    row.implied_mapped_volume_m3);
      char note[320];
      std::snprintf(note, sizeof note,
                    "\n* %s: as printed. Its own rate x duration (%.2f x %.2f = %.1f) and "
                    "efficiency x length (%.2f x %.3f = %.1f) imply %.1f m^3, not %.3f.\n",
                    row.label.c_str(), m.average_rate_of_mapping_m3ps, m.duration_s,
                    m.average_rate_of_mapping_m3ps * m.duration_s, m.mapping_efficiency_m3pm,
                    m.flight_length_m, m.mapping_efficiency_m3pm * m.flight_length_m,
                    row.implied_mapped_volume_m3, m.mapped_volume_m3);
      notes += note;
    } else {
      std::snprintf(volume, sizeof volume, "%.3f", m.mapped_volume_m3);
    }
    char line[384];
    std::snprintf(line, sizeof line, "| %s | %.2f | %.3f | %.2f | %s | %.2f | %.2f |\n",
                  row.label.c_str(), m.duration_s, m.flight_length_m, m.average_velocity_mps,
                  volume, m.average_rate_of_mapping_m3ps, m.mapping_efficiency_m3pm);
    out += line;
  }
  return out + notes;
}

}  // namespace peacock::metrics
