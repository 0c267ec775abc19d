#include "util/directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <utility>

namespace sbn {

namespace {

struct Held {
  int fd = -1;
  int count = 0;
  pid_t owner = 0;  // a forked child inherits this map, not the lock
};
// flock locks belong to open files, so a second open in the same process would wait for
// itself: the process keeps one descriptor per lock inode and counts its holders.
std::mutex g_mutex;
std::map<std::pair<unsigned long long, unsigned long long>, Held> g_held;

long read_pid(int fd) {
  char buf[32] = {};
  ssize_t got = ::pread(fd, buf, sizeof buf - 1, 0);
  return got > 0 ? std::strtol(buf, nullptr, 10) : 0;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& dir, Wait wait) {
  const std::string path = dir + "/" + kLockFileName;
  int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw std::runtime_error("cannot open lock file '" + path + "': " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("lock file '" + path + "' is not a regular file");
  }
  dev_ = st.st_dev;
  ino_ = st.st_ino;
  std::lock_guard<std::mutex> guard(g_mutex);
  Held& h = g_held[{dev_, ino_}];
  if (h.count > 0 && h.owner != ::getpid()) h = Held{};  // the parent's entry, in a forked child
  if (h.count > 0) {
    ::close(fd);
    ++h.count;
    return;
  }
  while (::flock(fd, LOCK_EX | (wait == Wait::Fail ? LOCK_NB : 0)) != 0) {
    if (errno == EINTR) continue;
    int err = errno;
    long pid = read_pid(fd);
    ::close(fd);
    g_held.erase({dev_, ino_});
    if (err == EWOULDBLOCK)
      throw DirectoryBusy("'" + dir + "' is locked by another process" +
                              (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()),
                          pid);
    throw std::runtime_error("cannot lock '" + path + "': " + std::strerror(err));
  }
  // Who holds it, for the message a waiting process prints. Best effort.
  std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
  }
  h.fd = fd;
  h.count = 1;
  h.owner = ::getpid();
}

DirectoryLock::~DirectoryLock() {
  std::lock_guard<std::mutex> guard(g_mutex);
  auto it = g_held.find({dev_, ino_});
  if (it == g_held.end() || it->second.owner != ::getpid() || --it->second.count > 0) return;
  ::close(it->second.fd);  // releases the flock
  g_held.erase(it);
}

}  // namespace sbn
