#pragma once

#include <filesystem>
#include <string_view>

namespace peacock::metrics {

/// Writes content to "<file>.tmp" and renames it over file, so a killed run never leaves a
/// half-written result. Throws std::runtime_error naming the file on any I/O failure, and
/// env::InputError, before writing anything, when file or its temporary exists and is not a
/// regular file (a symlink, a folder, a device node).
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

}  // namespace peacock::metrics
