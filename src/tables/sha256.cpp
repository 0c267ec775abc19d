#include "tables/sha256.h"

#include <openssl/evp.h>

#include <fstream>
#include <stdexcept>

namespace sbn {

std::string sha256_hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &len, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (unsigned i = 0; i < len; ++i) {
    out.push_back(kHex[digest[i] >> 4]);
    out.push_back(kHex[digest[i] & 15]);
  }
  return out;
}

std::string read_file_bytes(const std::string& path) {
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
