#pragma once
// SHA-256 (OpenSSL) as lower-case hex, for manifests.
#include <string>
#include <string_view>

namespace sbn {

std::string sha256_hex(std::string_view bytes);
// Throws std::runtime_error("cannot open file" / "cannot read file ...", without the path).
std::string read_file_bytes(const std::string& path);

}  // namespace sbn
