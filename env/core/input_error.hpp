#pragma once

#include <concepts>
#include <stdexcept>
#include <string>

namespace peacock::env {

/// A problem with user input (a world, scenario, waypoint or parameter file): which file,
/// which line (0 when unknown), which field, and what was expected. The CLI prints what()
/// and exits with status 2 without writing anything.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  /// The message without the file/line/field prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string message_;
};

/// A number for a message: shortest round-trip form ("0.25", "1e+308"), where std::to_string
/// prints six decimals, and 1e308 as 309 digits (issue 27). Integers print as integers.
std::string numberText(double value);
template <std::integral T>
std::string numberText(T value) {
  return std::to_string(value);
}

/// Throws InputError(file, line, field, "expected a finite number > 0, got v") unless value is
/// finite and > 0.
void requirePositiveNumber(const std::string& file, int line, const std::string& field,
                           double value);

/// A number as a person reads it in a message about sizes: six significant digits
/// ("2e+300", "1.5e+06"), as std::ostream prints it.
std::string roundedText(double value);

/// Exit status of the CLI for any bad input.
inline constexpr int kBadInputExitStatus = 2;

}  // namespace peacock::env
