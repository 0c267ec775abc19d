#pragma once
// An exclusive advisory lock (flock) on a directory, so that two processes never write the
// same table set at once. It is held on DIR/.sbn-tables.lock, a file the table-set commit
// (util/file_set_commit.h) never replaces.
#include <stdexcept>
#include <string>

namespace sbn {

inline constexpr const char* kLockFileName = ".sbn-tables.lock";

// Thrown by a non-waiting lock when another process holds the directory.
class DirectoryBusy : public std::runtime_error {
 public:
  DirectoryBusy(const std::string& message, long holder) : std::runtime_error(message), holder_pid(holder) {}
  long holder_pid;  // the pid the holder wrote into the lock file, 0 if unknown
};

class DirectoryLock {
 public:
  enum class Wait { Block, Fail };
  // DIR must exist. Re-entrant: a process that already holds DIR's lock gets it again at
  // once. Wait::Fail throws DirectoryBusy instead of waiting; other failures throw
  // std::runtime_error.
  explicit DirectoryLock(const std::string& dir, Wait wait = Wait::Block);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  unsigned long long dev_ = 0, ino_ = 0;
};

}  // namespace sbn
