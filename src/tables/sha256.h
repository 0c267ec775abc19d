#pragma once
// SHA-256 (OpenSSL) as lower-case hex, for manifests.
#include <string>
#include <string_view>

namespace sbn {

std::string sha256_hex(std::string_view bytes);

}  // namespace sbn
