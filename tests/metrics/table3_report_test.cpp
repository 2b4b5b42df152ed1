#include "metrics/table3_report.hpp"

#include <gtest/gtest.h>

namespace peacock::metrics {
namespace {

TEST(Table3Report, PaperRowsAreTheirPublishedValues) {
  const Table3Metrics ours = paperPeacockRow().metrics;
  EXPECT_EQ(ours.duration_s, 140.24);
  EXPECT_EQ(ours.flight_length_m, 467.327);
  EXPECT_EQ(ours.mapped_volume_m3, 27712.125);
  EXPECT_EQ(paperMbpRow().metrics.mapping_efficiency_m3pm, 15.05);
}

TEST(Table3Report, MarkdownHasHeaderAndRows) {
  const std::string table = table3Markdown({paperPeacockRow()});
  EXPECT_NE(table.find("| Algorithm | Duration (s)"), std::string::npos);
  EXPECT_NE(table.find("| Ours (paper) | 140.24 | 467.327 | 3.33 | 27712.125 | 154.82 | 46.46 |"),
            std::string::npos);
}

}  // namespace
}  // namespace peacock::metrics
