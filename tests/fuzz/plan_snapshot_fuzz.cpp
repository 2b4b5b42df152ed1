// libFuzzer target: the plan-snapshot loader (bench::loadPlanSnapshot: snapshot.yaml and the
// OctoMap .ot it names). An input is snapshot.yaml up to the first line "--- snapshot.ot ---",
// and the bytes after that line are written as snapshot.ot (no such line: no .ot file), both
// in a temporary folder per process, so a mutation can corrupt the YAML, the map or both.
// Built with -DPEACOCK_FUZZ=ON (clang); see docs/bad_input.md. Any
// outcome but a loaded snapshot or an env::InputError is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "bench/sim/plan_snapshot.hpp"
#include "env/core/input_error.hpp"

namespace {

void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                    ("peacock_fuzz_snapshot_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  static constexpr std::string_view kSeparator = "--- snapshot.ot ---\n";
  const std::size_t at = input.find(kSeparator);
  writeFile(dir / "snapshot.yaml", input.substr(0, at));
  std::filesystem::remove(dir / "snapshot.ot");  // no map left over from the previous input
  if (at != std::string_view::npos)
    writeFile(dir / "snapshot.ot", input.substr(at + kSeparator.size()));
  try {
    peacock::bench::loadPlanSnapshot(dir / "snapshot.yaml");
  } catch (const peacock::env::InputError&) {
  }
  return 0;
}
