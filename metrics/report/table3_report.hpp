#pragma once

#include <string>
#include <vector>

#include "metrics/io/episode_record.hpp"

namespace peacock::metrics {

/// A labelled Table 3 row.
struct Table3Row {
  std::string label;
  Table3Metrics metrics;
  // > 0: the mapped volume that the row's own rate x duration and efficiency x length imply,
  // when it differs from the printed one (a typo in the source). Shown beside it, with a note.
  double implied_mapped_volume_m3 = 0.0;
};

/// The paper's published Table 3 rows (MBP and Ours), as printed. The "Ours" row is
/// inconsistent with itself: 154.82 m^3/s x 140.24 s = 21,712.0 m^3 and 46.46 m^3/m x
/// 467.327 m = 21,712.0 m^3, not the printed 27,712.125 (a 2 for a 7 in the second digit,
/// presumably); its implied_mapped_volume_m3 is 21,712. The MBP row is consistent
/// (35.61 x 326.90 = 11,640.9).
Table3Row paperMbpRow();
Table3Row paperPeacockRow();

/// The volume a row's other columns imply: the mean of rate x duration and efficiency x
/// length (0 when either is missing).
double impliedMappedVolume(const Table3Metrics& metrics);

/// A Markdown table with the paper's columns, one line per row. A row with an implied volume
/// shows it beside the printed one, and a note under the table says why.
std::string table3Markdown(const std::vector<Table3Row>& rows);

}  // namespace peacock::metrics
