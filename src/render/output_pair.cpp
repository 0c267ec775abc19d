#include "render/output_pair.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "util/atomic_file.h"

namespace sbn::render {

namespace {

std::string directory_of(const std::string& prefix) {
  auto slash = prefix.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : prefix.substr(0, slash);
}

std::string staged_name(const std::string& target) { return target + ".staged." + std::to_string(getpid()); }

}  // namespace

void check_output_prefix(const std::string& prefix) {
  const std::string base = prefix.substr(prefix.rfind('/') == std::string::npos ? 0 : prefix.rfind('/') + 1);
  if (base.empty() || base == "." || base == "..")
    throw std::invalid_argument("--out '" + prefix + "' names no file (want a prefix such as dir/name)");
  const std::string dir = directory_of(prefix);
  for (const char* ext : {".exr", ".png"}) {
    const std::string target = prefix + ext;
    struct stat st;
    if (::stat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      throw std::runtime_error("cannot write " + target + ": it is a directory");
  }
  // A probe file tells what stat and access cannot all say (read-only mounts, ACLs).
  const std::string probe = staged_name(prefix + ".exr") + ".probe";
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write " + prefix + ".exr: " + std::strerror(errno) + " (directory " + dir + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

void write_output_pair(const std::string& prefix, const std::string& exr_bytes, const std::string& png_bytes) {
  const std::string exr = prefix + ".exr", png = prefix + ".png";
  const std::string exr_staged = staged_name(exr), png_staged = staged_name(png);
  auto clean = [&] {
    ::unlink(exr_staged.c_str());
    ::unlink(png_staged.c_str());
  };
  try {
    write_file_atomically(exr_staged, exr_bytes);
    write_file_atomically(png_staged, png_bytes);
  } catch (const std::exception& e) {
    clean();
    throw std::runtime_error(std::string("cannot write ") + exr + " and " + png + ": " + e.what());
  }
  if (std::rename(exr_staged.c_str(), exr.c_str()) != 0) {
    std::string reason = std::strerror(errno);
    clean();
    throw std::runtime_error("cannot write " + exr + ": " + reason);
  }
  if (std::rename(png_staged.c_str(), png.c_str()) != 0) {
    std::string reason = std::strerror(errno);
    ::unlink(exr.c_str());  // the pair's first half: neither file, not half of them
    clean();
    throw std::runtime_error("cannot write " + png + ": " + reason + " (" + exr + " removed again)");
  }
}

}  // namespace sbn::render
