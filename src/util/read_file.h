#pragma once
// Reading a whole file into memory.
#include <string>

namespace sbn {

// Throws std::runtime_error("cannot open file" / "cannot read file ...", without the path:
// callers name it).
std::string read_file_bytes(const std::string& path);

}  // namespace sbn
