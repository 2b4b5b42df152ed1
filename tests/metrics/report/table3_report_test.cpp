#include "metrics/report/table3_report.hpp"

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

TEST(Table3Report, PaperOursRowImplies21712CubicMetresAndMbpIsConsistent) {
  // Rate x duration and efficiency x length agree with each other, not with the printed volume.
  const Table3Metrics ours = paperPeacockRow().metrics;
  EXPECT_NEAR(ours.average_rate_of_mapping_m3ps * ours.duration_s, 21712.0, 0.1);
  EXPECT_NEAR(ours.mapping_efficiency_m3pm * ours.flight_length_m, 21712.0, 0.1);
  EXPECT_NEAR(impliedMappedVolume(ours), paperPeacockRow().implied_mapped_volume_m3, 0.1);
  EXPECT_GT(ours.mapped_volume_m3 - impliedMappedVolume(ours), 5999.0);
  const Table3Metrics mbp = paperMbpRow().metrics;
  EXPECT_NEAR(impliedMappedVolume(mbp), mbp.mapped_volume_m3, 1.5);
  EXPECT_EQ(paperMbpRow().implied_mapped_volume_m3, 0.0);
}

TEST(Table3Report, MarkdownHasHeaderAndRows) {
  const std::string table = table3Markdown({paperPeacockRow(), paperMbpRow()});
  EXPECT_NE(table.find("| Algorithm | Duration (s)"), std::string::npos);
  EXPECT_NE(table.find("| Ours (paper) | 140.24 | 467.327 | 3.33 | 27712.125 (implied 21712.0)* | "
                       "154.82 | 46.46 |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| MBP (paper) | 326.90 | 773.642 | 2.37 | 11641.750 | 35.61 | 15.05 |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("imply 21712.0 m^3, not 27712.125"), std::string::npos) << table;
}

TEST(Table3Report, RowsWithoutAnImpliedVolumeHaveNoNote) {
  const std::string table = table3Markdown({paperMbpRow()});
  EXPECT_EQ(table.find('*'), std::string::npos) << table;
}

}  // namespace
}  // namespace peacock::metrics
