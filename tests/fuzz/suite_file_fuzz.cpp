// libFuzzer target: suite files (bench::loadSuiteFile: parsing, the grid expansion and the
// scenarios it names), through a temporary file per input at TMP/peacock_fuzz_suite_PID/
// bench/suites/, beside links to the source tree's env/ and tests/, so the shipped suites'
// relative scenario paths (../../env/scenarios/...) resolve as in bench/suites/. Built with
// -DPEACOCK_FUZZ=ON (clang); see docs/bad_input.md. Any outcome but
// a loaded suite or an env::InputError is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench/suite/suite_file.hpp"
#include "env/core/input_error.hpp"

namespace {

std::filesystem::path suiteFile() {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("peacock_fuzz_suite_" + std::to_string(::getpid()));
  std::filesystem::create_directories(root / "bench" / "suites");
  for (const char* folder : {"env", "tests"}) {
    std::error_code ec;
    std::filesystem::create_directory_symlink(std::filesystem::path(PEACOCK_SOURCE_DIR) / folder,
                                              root / folder, ec);  // exists from a rerun: fine
  }
  return root / "bench" / "suites" / "fuzz.yaml";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = suiteFile();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    peacock::bench::loadSuiteFile(file);
  } catch (const peacock::env::InputError&) {
  }
  return 0;
}
