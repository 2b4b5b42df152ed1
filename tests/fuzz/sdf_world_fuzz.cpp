// libFuzzer target: SDF worlds (env::loadWorld, with the census before sdformat), written to
// a temporary file per input; model:// resolves to tests/env/data/models. Built with
// -DPEACOCK_FUZZ=ON (clang). Any outcome but a loaded world or an env::InputError is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "env/core/input_error.hpp"
#include "env/world/world_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("peacock_fuzz_world_" + std::to_string(::getpid()) + ".world");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    peacock::env::loadWorld(file, {PEACOCK_SOURCE_DIR "/tests/env/data/models"});
  } catch (const peacock::env::InputError&) {
  }
  return 0;
}
