#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace peacock::bench {

/// Checks before anything is flown or written that results can be written under `dir`: the
/// nearest existing folder on its path accepts a new entry (a probe folder is made and removed
/// there: a read-only file system, /proc or a folder without write permission fails here), and
/// `dir` plus the longest name written below it (`longest_below` bytes) fits PATH_MAX. Throws
/// env::InputError naming `field` and the reason (issue 27: these failed only after the
/// episode had flown, with a raw file-system error).
void requireWritableFolder(const std::filesystem::path& dir, const std::string& field,
                           std::size_t longest_below);

}  // namespace peacock::bench
