#pragma once

#include <string>

namespace peacock::metrics {

/// Appends value in its shortest round-trip form (std::to_chars), the one number format of
/// every result file, so equal values always give equal bytes.
void appendShortest(std::string& out, double value);
/// The same as a string.
std::string shortestText(double value);

/// value with `digits` decimals (printf "%.*f"): the tables' display format.
std::string fixedDigits(double value, int digits);

}  // namespace peacock::metrics
