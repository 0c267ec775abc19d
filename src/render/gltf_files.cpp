#include "render/gltf_files.h"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace sbn::render {

namespace {

std::string canonical_directory(const std::string& dir, const char* what) {
  char buf[PATH_MAX];
  if (!::realpath(dir.empty() ? "." : dir.c_str(), buf))
    throw std::runtime_error(std::string("cannot open ") + what + " '" + dir + "': " + std::strerror(errno));
  return buf;
}

// The path `uri` names below the root, checked by its words alone: the kernel check
// (RESOLVE_BENEATH) comes on top of this and also covers symlinks.
std::string lexically_inside(const std::string& model_rel, const std::string& uri) {
  if (uri.empty()) throw std::runtime_error("an empty URI");
  if (uri.find('\0') != std::string::npos)
    throw std::runtime_error("URI '" + uri.substr(0, uri.find('\0')) + "...' holds a NUL byte");
  if (uri[0] == '/')
    throw std::runtime_error("URI '" + uri + "' is an absolute path; buffer and image URIs must be relative");
  std::string joined = model_rel.empty() ? uri : model_rel + "/" + uri;
  long depth = 0;
  for (size_t at = 0; at <= joined.size();) {
    size_t end = joined.find('/', at);
    if (end == std::string::npos) end = joined.size();
    std::string word = joined.substr(at, end - at);
    if (word == "..")
      --depth;
    else if (!word.empty() && word != ".")
      ++depth;
    if (depth < 0) break;
    at = end + 1;
  }
  if (depth < 0)
    throw std::runtime_error("URI '" + uri + "' leads out of the model's folder (--asset-root names a wider one)");
  return joined;
}

}  // namespace

AssetFolder::AssetFolder(const std::string& root, const std::string& model_dir, uint64_t max_file_bytes)
    : max_file_bytes_(max_file_bytes) {
  const std::string model = canonical_directory(model_dir, "the model's folder");
  model_ = model;
  root_ = root.empty() ? model : canonical_directory(root, "asset root");
  if (model != root_) {
    const std::string prefix = root_ == "/" ? "/" : root_ + "/";
    if (model.compare(0, prefix.size(), prefix) != 0)
      throw std::runtime_error("the model's folder " + model + " is not inside the asset root " + root_);
    model_rel_ = model.substr(prefix.size());
  }
  root_fd_ = ::open(root_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (root_fd_ < 0) throw std::runtime_error("cannot open '" + root_ + "': " + std::strerror(errno));
}

AssetFolder::~AssetFolder() {
  if (root_fd_ >= 0) ::close(root_fd_);
}

int AssetFolder::open_confined(const std::string& uri) const {
  const std::string rel = lexically_inside(model_rel_, uri);
  open_how how{};
  how.flags = O_RDONLY | O_NONBLOCK | O_CLOEXEC;  // O_NONBLOCK: opening a FIFO must not wait
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  int fd = int(::syscall(SYS_openat2, root_fd_, rel.c_str(), &how, sizeof how));
  if (fd >= 0) return fd;
  if (errno == EXDEV || errno == ELOOP)
    throw std::runtime_error("URI '" + uri + "' leads out of the asset root " + root_ + " (through a symlink)");
  if (errno != ENOSYS && errno != EPERM) {
    if (errno == ENOENT || errno == ENOTDIR) return -1;
    throw std::runtime_error("cannot open URI '" + uri + "': " + std::strerror(errno));
  }
  // No openat2 (a kernel before 5.6, or a sandbox that filters it): resolve, then compare.
  char buf[PATH_MAX];
  if (!::realpath((root_ + "/" + rel).c_str(), buf)) {
    if (errno == ENOENT || errno == ENOTDIR) return -1;
    throw std::runtime_error("cannot open URI '" + uri + "': " + std::strerror(errno));
  }
  const std::string real = buf, prefix = root_ == "/" ? "/" : root_ + "/";
  if (real.compare(0, prefix.size(), prefix) != 0)
    throw std::runtime_error("URI '" + uri + "' leads out of the asset root " + root_ + " (through a symlink)");
  fd = ::open(buf, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0 && errno != ENOENT) throw std::runtime_error("cannot open URI '" + uri + "': " + std::strerror(errno));
  return fd;
}

bool AssetFolder::exists(const std::string& uri) const {
  int fd = open_confined(uri);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

std::vector<unsigned char> AssetFolder::read(const std::string& uri) const {
  int fd = open_confined(uri);
  if (fd < 0) throw std::runtime_error("URI '" + uri + "': no such file");
  return read_open_file(fd, max_file_bytes_, "URI '" + uri + "'");
}

std::vector<unsigned char> read_open_file(int fd, uint64_t max_bytes, const std::string& what) {
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error(what + " is not a regular file");
  }
  if (uint64_t(st.st_size) > max_bytes) {
    ::close(fd);
    throw std::runtime_error(what + " is " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                             std::to_string(max_bytes) + " (--max-file-bytes)");
  }
  std::vector<unsigned char> bytes(size_t(st.st_size));
  size_t done = 0;
  for (;;) {
    if (done == bytes.size()) bytes.resize(done + 1);  // one byte more shows whether it grew
    ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      int err = errno;
      ::close(fd);
      throw std::runtime_error(what + ": read failed: " + std::strerror(err));
    }
    if (got == 0) break;
    done += size_t(got);
    if (done > max_bytes) {
      ::close(fd);
      throw std::runtime_error(what + " grew past the limit of " + std::to_string(max_bytes) + " bytes while read");
    }
  }
  ::close(fd);
  bytes.resize(done);
  return bytes;
}

}  // namespace sbn::render
