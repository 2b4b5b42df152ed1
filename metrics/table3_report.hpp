#pragma once

#include <string>
#include <vector>

#include "metrics/episode_record.hpp"

namespace peacock::metrics {

/// A labelled Table 3 row.
struct Table3Row {
  std::string label;
  Table3Metrics metrics;
};

/// The paper's published Table 3 rows (MBP and Ours).
Table3Row paperMbpRow();
Table3Row paperPeacockRow();

/// A Markdown table with the paper's columns, one line per row.
std::string table3Markdown(const std::vector<Table3Row>& rows);

}  // namespace peacock::metrics
