#pragma once

#include <filesystem>
#include <string>

namespace peacock::bench {

/// An exclusive lock on a suite's --out folder for as long as the object lives, so two
/// `suite run`s (or a run and a report) never work in one folder at once (issue 27: they
/// deleted each other's episodes in progress and ran every episode two or three times).
///
/// The lock is flock(2) on the folder itself (created if missing), released by the kernel when
/// the process ends, however it ends; DIR/suite.lock records who holds it (pid, host, start
/// time, command) for the message another process gets, and is removed with the lock. Throws
/// env::InputError (field --out) when the folder is held, naming the holder, or cannot be created
/// or opened.
class SuiteFolderLock {
 public:
  /// `create`: make a missing folder (suite run, plan); else a missing folder is not locked
  /// (suite report, which then reports that it is missing).
  SuiteFolderLock(const std::filesystem::path& dir, const std::string& command, bool create);
  ~SuiteFolderLock();
  SuiteFolderLock(const SuiteFolderLock&) = delete;
  SuiteFolderLock& operator=(const SuiteFolderLock&) = delete;

 private:
  int fd_ = -1;
  std::filesystem::path holder_file_;
};

}  // namespace peacock::bench
