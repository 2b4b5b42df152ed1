#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace peacock::testing {

/// A path in the temporary folder that no other test process uses: ctest runs tests in
/// parallel processes, each with its own counters.
inline std::filesystem::path uniqueTempPath(const std::string& stem,
                                            const std::string& extension = "") {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         (stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + extension);
}

}  // namespace peacock::testing
