#include "render/output_pair.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "util/atomic_file.h"
#include "util/fault_point.h"

namespace sbn::render {

namespace {

std::string directory_of(const std::string& prefix) {
  auto slash = prefix.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : prefix.substr(0, slash);
}

std::string base_of(const std::string& prefix) {
  auto slash = prefix.rfind('/');
  return slash == std::string::npos ? prefix : prefix.substr(slash + 1);
}

// The names one run uses beside PREFIX; `pid` is the run's.
struct PairFiles {
  std::string exr, png, exr_staged, png_staged, exr_previous, png_previous, marker;
  PairFiles(const std::string& prefix, long pid) {
    const std::string p = std::to_string(pid);
    exr = prefix + ".exr";
    png = prefix + ".png";
    exr_staged = exr + ".staged." + p;
    png_staged = png + ".staged." + p;
    exr_previous = exr + ".previous." + p;
    png_previous = png + ".previous." + p;
    marker = prefix + ".pair-commit." + p;
  }
};

bool exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

void fsync_directory(const std::string& dir) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Refuses a target that exists and is not a regular file: renaming over it would replace
// a FIFO, a device or a symlink (and through the symlink's name, not its target).
void check_target(const std::string& target) {
  struct stat st;
  if (::lstat(target.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) throw std::runtime_error("cannot write " + target + ": it is a directory");
  if (!S_ISREG(st.st_mode))
    throw std::runtime_error("cannot write " + target + ": it exists and is not a regular file (" +
                             (S_ISLNK(st.st_mode) ? "a symlink" : "a FIFO, socket or device") +
                             "); refusing to replace it");
}

int step(const char* name, const std::string& file, int (*call)(const char*, const char*), const std::string& from) {
  if (int injected = fault_at(name, file.c_str())) return injected;
  return call(from.c_str(), file.c_str()) == 0 ? 0 : errno;
}

// The old file, kept under another name until the new pair is in place (a hard link: the
// target itself is never missing). False if there is none.
bool keep_previous(const std::string& target, const std::string& previous) {
  if (!exists(target)) return false;
  ::unlink(previous.c_str());
  if (::link(target.c_str(), previous.c_str()) != 0)
    throw std::runtime_error("cannot keep the previous " + target + ": " + std::strerror(errno));
  return true;
}

bool alive(long pid) { return pid == long(getpid()) || ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

}  // namespace

int recover_output_pair(const std::string& prefix) {
  const std::string dir = directory_of(prefix), base = base_of(prefix);
  std::set<long> pids;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      for (const char* tag : {".exr.staged.", ".png.staged.", ".exr.previous.", ".png.previous.", ".pair-commit."}) {
        const std::string head = base + tag;
        if (name.size() <= head.size() || name.compare(0, head.size(), head) != 0) continue;
        const std::string digits = name.substr(head.size());
        if (digits.find_first_not_of("0123456789") == std::string::npos && digits.size() < 10)
          pids.insert(std::stol(digits));
      }
    }
    ::closedir(d);
  }
  int cleaned = 0;
  for (long pid : pids) {
    if (alive(pid)) continue;  // that run may still be writing
    const PairFiles f(prefix, pid);
    if (exists(f.marker)) {  // the commit point was passed: finish it
      if (exists(f.exr_staged)) std::rename(f.exr_staged.c_str(), f.exr.c_str());
      if (exists(f.png_staged)) std::rename(f.png_staged.c_str(), f.png.c_str());
    }
    for (const std::string* s : {&f.exr_staged, &f.png_staged, &f.exr_previous, &f.png_previous}) ::unlink(s->c_str());
    fsync_directory(dir);
    ::unlink(f.marker.c_str());  // last: while it exists, the roll forward is still owed
    fsync_directory(dir);
    ++cleaned;
  }
  return cleaned;
}

void check_output_prefix(const std::string& prefix) {
  const std::string base = base_of(prefix);
  if (base.empty() || base == "." || base == "..")
    throw std::invalid_argument("--out '" + prefix + "' names no file (want a prefix such as dir/name)");
  const std::string dir = directory_of(prefix);
  for (const char* ext : {".exr", ".png"}) check_target(prefix + ext);
  // A probe file tells what stat and access cannot all say (read-only mounts, ACLs).
  const std::string probe = prefix + ".exr.staged." + std::to_string(getpid()) + ".probe";
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write " + prefix + ".exr: " + std::strerror(errno) + " (directory " + dir + ")");
  ::close(fd);
  ::unlink(probe.c_str());
  recover_output_pair(prefix);
}

void write_output_pair(const std::string& prefix, const std::string& exr_bytes, const std::string& png_bytes) {
  recover_output_pair(prefix);
  const PairFiles f(prefix, getpid());
  const std::string dir = directory_of(prefix);
  auto clean = [&] {
    for (const std::string* s : {&f.exr_staged, &f.png_staged, &f.exr_previous, &f.png_previous, &f.marker})
      ::unlink(s->c_str());
  };
  bool had_exr = false;
  try {
    check_target(f.exr);
    check_target(f.png);
    if (int e = fault_at("pair-stage", f.exr_staged.c_str())) throw std::runtime_error(std::strerror(e));
    write_file_atomically(f.exr_staged, exr_bytes);
    write_file_atomically(f.png_staged, png_bytes);
    had_exr = keep_previous(f.exr, f.exr_previous);
    if (int e = fault_at("pair-commit", f.marker.c_str())) throw std::runtime_error(std::strerror(e));
    write_file_atomically(f.marker, "");
    fsync_directory(dir);
  } catch (const std::exception& e) {
    clean();
    throw std::runtime_error("cannot write " + f.exr + " and " + f.png + ": " + e.what());
  }
  if (int e = step(
          "pair-rename-exr", f.exr, [](const char* a, const char* b) { return std::rename(a, b); }, f.exr_staged)) {
    clean();
    throw std::runtime_error("cannot write " + f.exr + ": " + std::strerror(e));
  }
  if (int e = step(
          "pair-rename-png", f.png, [](const char* a, const char* b) { return std::rename(a, b); }, f.png_staged)) {
    // The pair's first half is new: put the previous EXR back (or remove the new one).
    bool restored = had_exr ? std::rename(f.exr_previous.c_str(), f.exr.c_str()) == 0 : ::unlink(f.exr.c_str()) == 0;
    clean();
    fsync_directory(dir);
    throw std::runtime_error(
        "cannot write " + f.png + ": " + std::strerror(e) +
        (restored ? (had_exr ? " (the previous " + f.exr + " is back)" : " (" + f.exr + " removed again)")
                  : " (and " + f.exr + " could not be put back)"));
  }
  fsync_directory(dir);
  clean();  // the marker and the kept previous files
  fsync_directory(dir);
}

}  // namespace sbn::render
