#include "bench/suite/suite_folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "bench/sim/writable_folder.hpp"
#include "env/core/input_error.hpp"

namespace peacock::bench {
namespace fs = std::filesystem;

namespace {

std::string holderOf(const fs::path& dir) {
  std::ifstream in(dir / "suite.lock");
  std::stringstream text;
  text << in.rdbuf();
  std::string holder = text.str();
  while (!holder.empty() && holder.back() == '\n') holder.pop_back();
  for (char& c : holder)
    if (c == '\n') c = ',';
  return holder.empty() ? "another process" : holder;
}

}  // namespace

SuiteFolderLock::SuiteFolderLock(const fs::path& dir, const std::string& command, bool create) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw env::InputError("", 0, "--out", "--out " + dir.string() + " exists and is not a folder");
  if (!fs::exists(dir, ec) && !create) return;
  // episodes/<id of <= 200 bytes>.partial.<pid>/.writing/<file>.tmp.<pid> below it.
  requireWritableFolder(dir, "--out", 320);
  if (!fs::exists(dir, ec)) fs::create_directories(dir, ec);
  if (ec)
    throw env::InputError("", 0, "--out",
                          "cannot create the folder " + dir.string() + ": " + ec.message());
  fd_ = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0)
    throw env::InputError("", 0, "--out",
                          "cannot open the folder " + dir.string() + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw env::InputError("", 0, "--out",
                            dir.string() + " is in use by " + holderOf(dir) +
                                ": wait for it to finish, or choose another folder");
    throw env::InputError("", 0, "--out",
                          "cannot lock the folder " + dir.string() + ": " + std::strerror(error));
  }
  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::time(nullptr);
  char when[32] = "";
  std::strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  // Written in place, not renamed: only its holder writes it, and only for messages.
  holder_file_ = dir / "suite.lock";
  std::ofstream(holder_file_) << "pid " << getpid() << " on " << host << " since " << when << " ("
                              << command << ")\n";
}

SuiteFolderLock::~SuiteFolderLock() {
  if (fd_ < 0) return;
  std::error_code ec;
  fs::remove(holder_file_, ec);  // while still held: the next holder writes its own
  close(fd_);                    // releases the flock
}

}  // namespace peacock::bench
