#include "util/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sbn {

void write_file_atomically(const std::string& path, std::string_view bytes) {
  std::string tmp = path + ".tmp." + std::to_string(getpid());
  auto fail = [&](const char* what) {
    std::string msg = std::string(what) + " '" + tmp + "': " + std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  };
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write failed on");
    }
    done += size_t(w);
  }
  if (::fsync(fd) != 0) { ::close(fd); fail("fsync failed on"); }
  if (::close(fd) != 0) fail("close failed on");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename failed for");
}

}  // namespace sbn
