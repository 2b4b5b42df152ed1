#include "env/core/input_error.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace peacock::env {
namespace {

// "file:line: field 'x': message", omitting the parts that are unknown.
std::string formatInputError(const std::string& file, int line, const std::string& field,
                             const std::string& message) {
  // An option (field "--out") with no file is the command line's.
  const std::string source = field.starts_with("-") ? "command line" : "<input>";
  std::string text = file.empty() ? source : file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += "field '" + field + "': ";
  return text + message;
}

}  // namespace

std::string numberText(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

void requirePositiveNumber(const std::string& file, int line, const std::string& field,
                           double value) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError(file, line, field, "expected a finite number > 0, got " + numberText(value));
}

std::string roundedText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

InputError::InputError(std::string file, int line, std::string field, const std::string& message)
    : std::runtime_error(formatInputError(file, line, field, message)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      message_(message) {}

}  // namespace peacock::env
