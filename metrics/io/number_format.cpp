#include "metrics/io/number_format.hpp"

#include <charconv>
#include <cstdio>

namespace peacock::metrics {

void appendShortest(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string fixedDigits(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string shortestText(double value) {
  std::string out;
  appendShortest(out, value);
  return out;
}

}  // namespace peacock::metrics
