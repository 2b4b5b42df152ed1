#include "bench/sim/writable_folder.hpp"

#include <climits>
#include <system_error>

#include <unistd.h>

#include "env/core/input_error.hpp"

namespace peacock::bench {
namespace fs = std::filesystem;

void requireWritableFolder(const fs::path& dir, const std::string& field,
                           std::size_t longest_below) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(dir, ec);
  if (ec)
    throw env::InputError("", 0, field, "cannot resolve " + dir.string() + ": " + ec.message());
  if (absolute.string().size() + 1 + longest_below >= PATH_MAX)
    throw env::InputError("", 0, field,
                          "expected a path of at most " +
                              std::to_string(PATH_MAX - 2 - longest_below) + " bytes, got " +
                              std::to_string(absolute.string().size()) +
                              " (PATH_MAX with the files written below it)");
  fs::path existing = absolute;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.root_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw env::InputError("", 0, field, "'" + existing.string() + "' exists and is not a folder");
  const fs::path probe = existing / (".peacock_probe." + std::to_string(getpid()));
  if (!fs::create_directory(probe, ec) || ec)
    throw env::InputError("", 0, field,
                          "cannot write in '" + existing.string() +
                              "': " + (ec ? ec.message() : std::string("the probe folder exists")));
  fs::remove(probe, ec);
}

}  // namespace peacock::bench
