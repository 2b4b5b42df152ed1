#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace peacock::bench {

/// The peacock-bench command line: `fly` (a scripted waypoint flight) and `run` (one
/// exploration episode). Returns the process exit status: 0 done, 2 bad input (the message
/// names file, line and field; nothing is written), 1 any other failure.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace peacock::bench
