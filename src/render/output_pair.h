#pragma once
// sbn-render's two outputs, PREFIX.exr and PREFIX.png: checked before a render that may
// take minutes, and written both or neither.
#include <string>

namespace sbn::render {

// Throws std::invalid_argument for a prefix that names no file ("", "dir/", "dir/.") and
// std::runtime_error "cannot write PREFIX.exr: reason" when its directory is missing, is
// not writable, or a target is a directory.
void check_output_prefix(const std::string& prefix);

// Stages both files beside their targets, then renames them into place. If anything fails,
// neither target is left new (a PREFIX.exr already renamed is removed again) and no staged
// file remains; throws std::runtime_error naming the file.
void write_output_pair(const std::string& prefix, const std::string& exr_bytes, const std::string& png_bytes);

}  // namespace sbn::render
