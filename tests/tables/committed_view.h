#pragma once
// What a reader of a table directory sees while or after a commit (util/file_set_commit.h):
// every file but the commit's own, each opened through open_committed. The kill tests of the
// writers (a set's write, a merge) compare it with the old and the new set.
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "table_fixtures.h"
#include "util/directory_lock.h"
#include "util/file_set_commit.h"

namespace sbn::test {

// The journal, and the staged ".NAME.sbn-new" files.
inline bool commit_file(const std::string& name) {
  return name.rfind(kCommitJournalName, 0) == 0 ||
         (name.size() > 8 && name[0] == '.' && name.compare(name.size() - 8, 8, ".sbn-new") == 0);
}

inline std::map<std::string, std::string> committed_view(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> out;
  int dirfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  const bool committed = fs::exists(dir / kCommitJournalName) &&
                         read_text(dir / kCommitJournalName).rfind("sbn-commit 1 commit\n", 0) == 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    if (committed && commit_file(name) && name.rfind(kCommitJournalName, 0) != 0)
      name = name.substr(1, name.size() - 9);  // a staged new file: readers see it under its name
    else if (name == kLockFileName || commit_file(name) || !e.is_regular_file())
      continue;
    int fd = open_committed(dirfd, name, O_RDONLY | O_CLOEXEC);
    std::string bytes;
    char buf[65536];
    for (ssize_t got; fd >= 0 && (got = ::read(fd, buf, sizeof buf)) > 0;) bytes.append(buf, size_t(got));
    if (fd >= 0) ::close(fd);
    out[name] = bytes;
  }
  ::close(dirfd);
  return out;
}

}  // namespace sbn::test
