#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace peacock::env {

/// The offset of the first byte of `text` that does not start or continue a well-formed UTF-8
/// sequence (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or npos when
/// all of it is valid. Every string that can reach a JSON result file is checked at input, so
/// a result is always valid JSON (issue 27: a model named with the bytes \xe9\xff made every
/// episode that crashed into it unreadable, and the suite reran it forever).
std::size_t firstInvalidUtf8(std::string_view text);

/// `text` with every byte that firstInvalidUtf8 would stop at replaced by U+FFFD, for strings
/// no input check covers (file paths, host names).
std::string validUtf8(std::string_view text);

}  // namespace peacock::env
