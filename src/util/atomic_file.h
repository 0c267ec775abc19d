#pragma once
// Writes that never leave a half-written file: data goes to a temporary file beside the
// target, is flushed to disk, then renamed over it.
#include <string>
#include <string_view>

namespace sbn {

// Throws std::runtime_error (with errno text) if the directory is not writable, the write
// fails, or path exists and is not a regular file (a symlink, FIFO, device or directory is
// refused, never replaced); the target is then untouched and no temporary file is left.
void write_file_atomically(const std::string& path, std::string_view bytes);

// The temporary file write_file_atomically uses for path: ".NAME.sbn-tmp-PID" beside it,
// a pattern no other tool uses.
std::string temporary_name(const std::string& path);

}  // namespace sbn
