#include "util/read_file.h"

#include <sys/stat.h>

#include <fstream>
#include <stdexcept>

namespace sbn {

std::string read_file_bytes(const std::string& path) {
  struct stat st;  // a FIFO or device would block the read or never end: refused unopened
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) throw std::runtime_error("not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open file");
  std::string bytes;
  char buf[1 << 16];
  // read() reports a directory as badbit; istreambuf_iterator would throw from inside.
  while (in.read(buf, sizeof buf) || in.gcount() > 0) bytes.append(buf, size_t(in.gcount()));
  if (in.bad()) throw std::runtime_error("cannot read file (a directory?)");
  return bytes;
}

}  // namespace sbn
