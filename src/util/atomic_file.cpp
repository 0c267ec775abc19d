#include "util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace sbn {

std::string temporary_name(const std::string& path) {
  std::filesystem::path p(path);
  std::string name = ".";  // appended piece by piece: gcc 12 warns (-Wrestrict) on "." + s + ...
  name += p.filename().string();
  name += ".sbn-tmp-";
  name += std::to_string(getpid());
  return (p.parent_path() / name).string();
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  // Only regular files are replaced: renaming over a symlink, FIFO or device node would
  // silently turn it into a plain file (sbn-gen --out /dev/full once replaced /dev/full).
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error("'" + path + "' exists and is not a regular file; refusing to replace it");
  std::string tmp = temporary_name(path);
  auto fail = [&](const char* what) {
    std::string msg = std::string(what) + " '" + path + "': " + std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  };
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      errno = err;
      fail("write failed on");
    }
    done += size_t(w);
  }
  if (::fsync(fd) != 0) {
    int err = errno;
    ::close(fd);
    errno = err;
    fail("fsync failed on");
  }
  if (::close(fd) != 0) fail("close failed on");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename failed for");
}

}  // namespace sbn
