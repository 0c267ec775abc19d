#include "util/file_set_commit.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "util/fault_point.h"

namespace sbn {

namespace {

constexpr const char* kJournalTemp = ".sbn-commit.tmp";

std::string staged_name(const std::string& name) { return "." + name + ".sbn-new"; }

[[noreturn]] void fail(const std::string& what, const std::string& file, int err) {
  throw std::runtime_error(what + " '" + file + "': " + std::strerror(err));
}

// Runs a system call after its fault point; 0 on success, else the errno.
template <class Call>
int step(const char* name, const std::string& file, Call call) {
  if (int injected = fault_at(name, file.c_str())) return injected;
  for (;;) {
    if (call() >= 0) return 0;
    if (errno != EINTR) return errno;
  }
}

struct Dir {
  int fd;
  std::string path;
  ~Dir() { ::close(fd); }
  std::string operator/(const std::string& name) const { return path + "/" + name; }
};

std::string resolved(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
  char buf[PATH_MAX];
  if (!::realpath(dir.c_str(), buf)) fail("cannot resolve", dir, errno);
  return buf;
}

int open_dir(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail("cannot open directory", path, errno);
  return fd;
}

void fsync_dir(const Dir& d, const char* step_name) {
  if (int e = step(step_name, d.path, [&] { return ::fsync(d.fd); })) fail("fsync failed on", d.path, e);
}

std::string read_small(int dirfd, const char* name, bool* found) {
  *found = false;
  int fd = ::openat(dirfd, name, O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOFOLLOW);
  if (fd < 0) return "";
  *found = true;
  std::string bytes;
  char buf[4096];
  for (ssize_t got; (got = ::read(fd, buf, sizeof buf)) > 0 && bytes.size() < (1u << 20);)
    bytes.append(buf, size_t(got));
  ::close(fd);
  return bytes;
}

struct Journal {
  bool committed = false;
  std::vector<std::string> names;
};

// The journal's text: "sbn-commit 1 staging|commit", one file name per line, "end".
std::optional<Journal> read_journal(int dirfd, const std::string& where) {
  bool found = false;
  const std::string text = read_small(dirfd, kCommitJournalName, &found);
  if (!found) return std::nullopt;
  Journal j;
  std::vector<std::string> lines;
  for (size_t at = 0; at < text.size();) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) break;  // a last line without '\n' is not whole
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  if (lines.size() < 2 || lines.back() != "end" ||
      (lines[0] != "sbn-commit 1 staging" && lines[0] != "sbn-commit 1 commit"))
    throw std::runtime_error("'" + where + "/" + kCommitJournalName +
                             "' is not a commit journal this tool wrote; look at it and remove it by hand");
  j.committed = lines[0] == "sbn-commit 1 commit";
  j.names.assign(lines.begin() + 1, lines.end() - 1);
  return j;
}

void check_plain_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\n") != std::string::npos ||
      name == kCommitJournalName || name == kJournalTemp)
    throw std::runtime_error("'" + name + "' is not a plain file name");
}

// Writes bytes to dir/name, a fresh file, and fsyncs it.
void write_new_file(const Dir& d, const std::string& name, const std::string& bytes) {
  const std::string path = d / name;
  int fd = -1;
  if (int e = step("create", path, [&] {
        return fd = ::openat(d.fd, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0644);
      }))
    fail("cannot create", path, e);
  auto close_and_fail = [&](const char* what, int err) {
    ::close(fd);
    fail(what, path, err);
  };
  for (size_t done = 0; done < bytes.size();) {
    ssize_t w = 0;
    if (int e = step("write", path, [&] { return w = ::write(fd, bytes.data() + done, bytes.size() - done); }))
      close_and_fail("write failed on", e);
    done += size_t(w);
  }
  if (int e = step("fsync", path, [&] { return ::fsync(fd); })) close_and_fail("fsync failed on", e);
  if (::close(fd) != 0) fail("close failed on", path, errno);
}

// Replaces the journal in one rename (a kill leaves the old journal or the new one).
void write_journal(const Dir& d, bool committed, const std::vector<std::string>& names, const char* step_name) {
  std::string text = committed ? "sbn-commit 1 commit\n" : "sbn-commit 1 staging\n";
  for (const std::string& n : names) text += n + "\n";
  text += "end\n";
  ::unlinkat(d.fd, kJournalTemp, 0);
  write_new_file(d, kJournalTemp, text);
  if (int e = step(step_name, d / kCommitJournalName,
                   [&] { return ::renameat(d.fd, kJournalTemp, d.fd, kCommitJournalName); }))
    fail("cannot write", d / kCommitJournalName, e);
  fsync_dir(d, "fsync-dir");
}

bool same_bytes(int dirfd, const std::string& name, const std::string& bytes) {
  int fd = ::openat(dirfd, name.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st;
  bool same = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && size_t(st.st_size) == bytes.size();
  std::string got(same ? bytes.size() : 0, '\0');
  for (size_t done = 0; same && done < got.size();) {
    ssize_t r = ::read(fd, got.data() + done, got.size() - done);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0)
      same = false;
    else
      done += size_t(r);
  }
  ::close(fd);
  return same && got == bytes;
}

// Finishes (committed) or undoes (staging) what a killed or failed write left.
void recover(const Dir& d) {
  std::optional<Journal> j = read_journal(d.fd, d.path);
  if (j) {
    for (const std::string& name : j->names) {
      check_plain_name(name);
      const std::string staged = staged_name(name);
      int rc =
          j->committed ? ::renameat(d.fd, staged.c_str(), d.fd, name.c_str()) : ::unlinkat(d.fd, staged.c_str(), 0);
      if (rc != 0 && errno != ENOENT)
        fail(j->committed ? "cannot finish the interrupted commit of" : "cannot remove", d / staged, errno);
    }
    fsync_dir(d, "recover-fsync");
    if (::unlinkat(d.fd, kCommitJournalName, 0) != 0 && errno != ENOENT)
      fail("cannot remove", d / kCommitJournalName, errno);
    fsync_dir(d, "recover-fsync");
  }
  ::unlinkat(d.fd, kJournalTemp, 0);
}

}  // namespace

void check_directory_replaceable(const std::string& dir) {
  const std::string path = resolved(dir);
  Dir d{open_dir(path), path};
  // A probe: create, rename, remove. Whatever fails, neither name is left behind.
  const std::string a = ".sbn-probe." + std::to_string(::getpid()), b = a + ".renamed";
  int err = 0;
  int fd = -1;
  if ((err = step("probe-create", d / a, [&] {
         return fd = ::openat(d.fd, a.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
       })) == 0) {
    ::close(fd);
    err = step("probe-rename", d / b, [&] { return ::renameat(d.fd, a.c_str(), d.fd, b.c_str()); });
  }
  ::unlinkat(d.fd, a.c_str(), 0);
  ::unlinkat(d.fd, b.c_str(), 0);
  if (err)
    throw std::runtime_error("cannot create and rename files in '" + dir + "' (" + std::strerror(err) +
                             "); a table set is written there");
}

void replace_directory_files(const std::string& dir, const std::map<std::string, std::string>& files,
                             const std::string& last) {
  const std::string path = resolved(dir);
  Dir d{open_dir(path), path};
  recover(d);  // a killed run's journal: roll it forward or back before anything else

  std::vector<std::string> changed;
  for (const auto& [name, bytes] : files) {
    check_plain_name(name);
    struct stat st;
    if (::fstatat(d.fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode))
      throw std::runtime_error("'" + (d / name) + "' is not a regular file; refusing to replace it");
    if (!same_bytes(d.fd, name, bytes)) changed.push_back(name);  // unchanged files keep their mtime
  }
  if (changed.empty()) return;
  for (size_t i = 0; i + 1 < changed.size(); ++i)
    if (changed[i] == last) std::swap(changed[i], changed.back());  // `last` is renamed last

  std::string late_error;  // the commit stands, but its durability is in doubt
  try {
    write_journal(d, false, changed, "journal");
    for (const std::string& name : changed) {
      ::unlinkat(d.fd, staged_name(name).c_str(), 0);  // a name the journal owns
      write_new_file(d, staged_name(name), files.at(name));
    }
    fsync_dir(d, "fsync-dir");
    write_journal(d, true, changed, "commit");  // the commit point
  } catch (const std::exception& e) {
    bool committed = false;
    try {
      std::optional<Journal> j = read_journal(d.fd, d.path);
      committed = j && j->committed;
    } catch (const std::exception&) {
    }
    if (!committed) {  // undo: the old files were never touched
      for (const std::string& name : changed) ::unlinkat(d.fd, staged_name(name).c_str(), 0);
      ::unlinkat(d.fd, kCommitJournalName, 0);
      ::unlinkat(d.fd, kJournalTemp, 0);
      throw;
    }
    late_error = e.what();  // only the fsync after the commit rename failed: finish below
  }
  // From here on the new set is committed, whatever fails: readers see it through the
  // journal, and the next write finishes the renames.
  try {
    for (const std::string& name : changed)
      if (int e =
              step("rename", d / name, [&] { return ::renameat(d.fd, staged_name(name).c_str(), d.fd, name.c_str()); }))
        fail("cannot rename into place", d / name, e);
    fsync_dir(d, "fsync-renamed");
    if (int e = step("remove-journal", d / kCommitJournalName, [&] { return ::unlinkat(d.fd, kCommitJournalName, 0); }))
      fail("cannot remove", d / kCommitJournalName, e);
    fsync_dir(d, "fsync-renamed");
    if (!late_error.empty()) throw std::runtime_error(late_error);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("the new set is in place in '") + dir +
                             "' (committed; the next write finishes what is left) but: " + e.what());
  }
}

int open_committed(int dirfd, const std::string& name, int flags) {
  std::optional<Journal> j;
  try {
    j = read_journal(dirfd, ".");
  } catch (const std::exception&) {
    j.reset();  // not ours: plain files only
  }
  if (j && j->committed)
    for (const std::string& n : j->names)
      if (n == name) {
        int fd = ::openat(dirfd, staged_name(name).c_str(), flags);
        if (fd >= 0 || errno != ENOENT) return fd;
        break;  // renamed into place meanwhile
      }
  return ::openat(dirfd, name.c_str(), flags);
}

std::string commit_generation(int dirfd, const std::string& last) {
  auto id = [&](const char* name) {
    struct stat st;
    if (::fstatat(dirfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return std::string("-");
    return std::to_string(st.st_ino) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
           std::to_string(st.st_mtim.tv_nsec) + ":" + std::to_string(st.st_size);
  };
  return id(".") + "/" + id(kCommitJournalName) + "/" + id(last.c_str()) + "/" + id(staged_name(last).c_str());
}

}  // namespace sbn
