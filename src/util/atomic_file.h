#pragma once
// Writes that never leave a half-written file: data goes to a temporary file beside the
// target, is flushed to disk, then renamed over it.
#include <string>
#include <string_view>

namespace sbn {

// Throws std::runtime_error (with errno text) if the directory is not writable or the
// write fails; the target is then untouched and no temporary file is left.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace sbn
