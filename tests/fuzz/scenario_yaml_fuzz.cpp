// libFuzzer target: scenario YAML (env::loadScenario). Built with -DPEACOCK_FUZZ=ON (clang);
// see docs/bad_input.md. Any outcome but a loaded scenario or an
// env::InputError (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // loadScenario reads a file (and resolves paths against its folder): one per process.
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("peacock_fuzz_scenario_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    peacock::env::loadScenario(file);
  } catch (const peacock::env::InputError&) {
  }
  return 0;
}
