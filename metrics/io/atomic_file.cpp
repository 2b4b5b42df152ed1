#include "metrics/io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>

#include "env/core/input_error.hpp"

namespace peacock::metrics {
namespace {

// A name to write may be new or a regular file. Renaming over a symlink or a device node would
// replace it (as root, `--out /dev/stdout` would replace the system's node), and opening a
// symlinked temporary would write through it: both are refused before anything is written.
void requireRegularOrAbsent(const std::filesystem::path& path, const std::filesystem::path& shown) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::symlink_status(path, ec);
  if (ec || status.type() == std::filesystem::file_type::not_found ||
      status.type() == std::filesystem::file_type::regular)
    return;
  const char* what = status.type() == std::filesystem::file_type::symlink ? "a symbolic link"
                     : status.type() == std::filesystem::file_type::directory
                         ? "a folder"
                         : "a device or special file";
  throw env::InputError(shown.string(), 0, "file",
                        "expected a regular file or a new name to write, found " +
                            std::string(what) + " at " + path.string() +
                            "; refused so that nothing it points to is replaced");
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, std::string_view content) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  requireRegularOrAbsent(file, file);
  requireRegularOrAbsent(temporary, file);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + temporary.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + file.string());
  }
}

}  // namespace peacock::metrics
