#pragma once

#include <filesystem>
#include <ostream>

namespace peacock::bench {

/// `suite report DIR`: reads every episode folder under DIR/episodes however it was produced
/// (suite run, GNU parallel, Slurm, copied from other hosts) and writes DIR/table.md,
/// DIR/table.csv (deterministic: metrics/report/suite_tables.hpp), DIR/timing.md (measured costs),
/// DIR/ompl_benchmark.<scenario>.<mode>.log (one OMPL benchmark log per experiment) and
/// DIR/build.txt. With plots: DIR/plots/ via scripts/plot_suite.py, after exporting each
/// group's median-duration episode's occupied map to DIR/plots/data/. A folder that fails to
/// read (a truncated or hand-edited episode.json, timing.json, suite_episode.json or
/// volume.csv; with plots, a corrupt map.bt) is named on err and the report refused: InputError,
/// nothing written; so is a folder with no episode folders (or none at all). Returns the number
/// of episodes read.
std::size_t writeSuiteReport(const std::filesystem::path& dir, bool plots, std::ostream& out,
                             std::ostream& err);

/// The python3 that can import matplotlib ("python3" on PATH, else /usr/bin/python3), or ""
/// when none can.
std::string plottingPython();

}  // namespace peacock::bench
