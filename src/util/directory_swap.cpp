#include "util/directory_swap.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "util/fault_point.h"

namespace sbn {

namespace fs = std::filesystem;

namespace {

struct Place {
  fs::path dir, parent, stage;
};

Place place_of(const std::string& dir) {
  if (dir.empty()) throw std::runtime_error("empty directory name");
  fs::path p = fs::absolute(dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "a/b/" names b
  std::error_code ec;
  if (fs::is_symlink(p, ec)) p = fs::canonical(p);  // replace the directory the link names, keep the link
  std::string base = p.filename().string();
  if (base.empty() || base == "." || base == "..") throw std::runtime_error("cannot replace directory '" + dir + "'");
  return {p, p.parent_path(), p.parent_path() / ("." + base + ".sbn-stage")};
}

[[noreturn]] void fail(const std::string& what, const fs::path& file, int err) {
  throw std::runtime_error(what + " '" + file.string() + "': " + std::strerror(err));
}

// Runs a system call after its fault point; 0 on success, else the errno.
template <class Call>
int step(const char* name, const fs::path& file, Call call) {
  if (int injected = fault_at(name, file.c_str())) return injected;
  for (;;) {
    if (call() >= 0) return 0;
    if (errno != EINTR) return errno;
  }
}

struct Entry {
  std::string name;
  mode_t type;
};

// Every entry of dir; refuses anything replace_directory_files cannot carry over.
std::vector<Entry> scan(const fs::path& dir) {
  std::vector<Entry> out;
  DIR* d = ::opendir(dir.c_str());
  if (!d) fail("cannot read directory", dir, errno);
  while (dirent* e = ::readdir(d)) {
    std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    struct stat st;
    if (::fstatat(dirfd(d), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
      int err = errno;
      ::closedir(d);
      fail("cannot stat", dir / name, err);
    }
    if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
      ::closedir(d);
      throw std::runtime_error("'" + dir.string() + "' holds '" + name +
                               "', which is not a regular file or a symlink; a table set replaces its "
                               "directory as a whole, so the directory may hold only files");
    }
    out.push_back({name, st.st_mode & S_IFMT});
  }
  ::closedir(d);
  return out;
}

// Removes a staging directory: files, symlinks and the empty directories of the probe, as
// this file makes it; anything else is left for a person to look at.
void remove_stage(const fs::path& stage) {
  std::error_code ec;
  auto st = fs::symlink_status(stage, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw std::runtime_error("'" + stage.string() + "' is not a directory; remove it by hand");
  for (const auto& e : fs::directory_iterator(stage)) {
    bool sub = fs::is_directory(e.symlink_status());
    if ((sub ? ::rmdir(e.path().c_str()) : ::unlink(e.path().c_str())) != 0) fail("cannot remove", e.path(), errno);
  }
  if (::rmdir(stage.c_str()) != 0) fail("cannot remove", stage, errno);
}

void fsync_path(const char* step_name, const fs::path& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail("cannot open", path, errno);
  int err = step(step_name, path, [&] { return ::fsync(fd); });
  ::close(fd);
  if (err) fail("fsync failed on", path, err);
}

bool same_bytes(const fs::path& file, const std::string& bytes) {
  int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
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

void write_new_file(const fs::path& path, const std::string& bytes) {
  int fd = -1;
  if (int e = step("create", path,
                   [&] { return fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644); }))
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

void carry(const fs::path& from, const fs::path& to, mode_t type) {
  if (type == S_IFLNK) {
    std::error_code ec;
    fs::path target = fs::read_symlink(from, ec);
    if (ec) fail("cannot read link", from, ec.value());
    if (int e = step("link", to, [&] { return ::symlink(target.c_str(), to.c_str()); })) fail("cannot link", to, e);
    return;
  }
  if (int e = step("link", to, [&] { return ::link(from.c_str(), to.c_str()); })) fail("cannot link", to, e);
}

// Makes the two directories trade places (the commit point of a write).
int exchange(const fs::path& a, const fs::path& b) {
  return step("exchange", b, [&] { return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE); });
}

}  // namespace

std::string staging_directory(const std::string& dir) { return place_of(dir).stage.string(); }

void check_directory_replaceable(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
  Place p = place_of(dir);
  struct stat d, up;
  if (::stat(p.dir.c_str(), &d) != 0 || !S_ISDIR(d.st_mode))
    throw std::runtime_error("'" + dir + "' is not a directory");
  if (::stat(p.parent.c_str(), &up) != 0 || up.st_dev != d.st_dev)
    throw std::runtime_error("'" + dir +
                             "' is a mount point; the table set is replaced through a sibling "
                             "directory, so it cannot be the root of a file system");
  if (::access(p.dir.c_str(), W_OK) != 0) throw std::runtime_error("cannot write to directory '" + dir + "'");
  if (::access(p.parent.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write to '" + p.parent.string() + "', where the new set of '" + dir +
                             "' is staged before it replaces the old one");
  scan(p.dir);
  remove_stage(p.stage);
  // Probe RENAME_EXCHANGE on two empty directories inside the staging directory.
  fs::path a = p.stage / "a", b = p.stage / "b";
  if (::mkdir(p.stage.c_str(), 0700) != 0 || ::mkdir(a.c_str(), 0700) != 0 || ::mkdir(b.c_str(), 0700) != 0)
    fail("cannot create", p.stage, errno);
  int err = ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0 ? 0 : errno;
  ::rmdir(a.c_str());
  ::rmdir(b.c_str());
  ::rmdir(p.stage.c_str());
  if (err)
    throw std::runtime_error("the file system of '" + dir + "' cannot swap two directories in one step (" +
                             std::strerror(err) + "); a table set needs that to be replaced safely");
}

void replace_directory_files(const std::string& dir, const std::map<std::string, std::string>& files) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
  const Place p = place_of(dir);
  remove_stage(p.stage);  // a killed run's: it is either an unfinished new set or a retired old one
  struct stat d;
  if (::stat(p.dir.c_str(), &d) != 0) fail("cannot stat", p.dir, errno);
  std::vector<Entry> entries = scan(p.dir);
  for (const Entry& e : entries)
    if (files.count(e.name) && e.type != S_IFREG)
      throw std::runtime_error("'" + (p.dir / e.name).string() + "' is not a regular file; refusing to replace it");

  if (int e = step("mkdir", p.stage, [&] { return ::mkdir(p.stage.c_str(), 0700); })) fail("cannot create", p.stage, e);
  try {
    for (const Entry& e : entries)
      if (!files.count(e.name)) carry(p.dir / e.name, p.stage / e.name, e.type);
    for (const auto& [name, bytes] : files) {
      if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
        throw std::runtime_error("'" + name + "' is not a plain file name");
      if (same_bytes(p.dir / name, bytes))
        carry(p.dir / name, p.stage / name, S_IFREG);  // unchanged: keep the file (and its mtime)
      else
        write_new_file(p.stage / name, bytes);
    }
    if (::chmod(p.stage.c_str(), d.st_mode & 07777) != 0) fail("cannot set the mode of", p.stage, errno);
    if (::geteuid() == 0 && ::chown(p.stage.c_str(), d.st_uid, d.st_gid) != 0) {
    }  // best effort: keep the owner when root bakes into someone's directory
    fsync_path("fsync-dir", p.stage);
    if (int e = exchange(p.stage, p.dir)) fail("cannot swap in the new set for", p.dir, e);
  } catch (...) {
    try {
      remove_stage(p.stage);
    } catch (const std::exception&) {
    }  // the next run removes it
    throw;
  }
  // The switch has happened: from here on, DIR holds the new set whatever fails.
  try {
    fsync_path("fsync-parent", p.parent);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("the new set is in place in '") + dir +
                             "' but may not be on disk: " + e.what());
  }
  if (fault_at("remove-old", p.stage.c_str()) == 0) {
    try {
      remove_stage(p.stage);  // the retired set
    } catch (const std::exception&) {
    }  // harmless: the next run removes it
  }
}

}  // namespace sbn
