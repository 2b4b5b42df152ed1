#include "metrics/number_format.hpp"

#include <charconv>

namespace peacock::metrics {

void appendShortest(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace peacock::metrics
