#pragma once
// sbn-render's two outputs, PREFIX.exr and PREFIX.png: checked before a render that may
// take minutes, and written both or neither.
//
// The commit: both files are staged beside their targets (PREFIX.exr.staged.PID, ...), the
// old pair is kept as hard links (PREFIX.exr.previous.PID), and a marker
// PREFIX.pair-commit.PID is written before the first rename. A failure before the marker
// undoes everything; a failure between the two renames puts the old pair back. A kill
// after the marker is rolled forward, and a kill before it rolled back, by the next
// check_output_prefix or write_output_pair on the same prefix (for a PID no longer alive).
#include <string>

namespace sbn::render {

// Throws std::invalid_argument for a prefix that names no file ("", "dir/", "dir/.") and
// std::runtime_error "cannot write PREFIX.exr: reason" when its directory is missing, is
// not writable, or a target exists and is not a regular file (a directory, FIFO or
// symlink is refused, never replaced). First finishes or undoes what a killed run left.
void check_output_prefix(const std::string& prefix);

// Writes the pair as described above; throws std::runtime_error naming the file, and then
// the previous pair (or no pair) is in place and no staged file remains. Fault points
// (util/fault_point.h): "pair-stage", "pair-commit", "pair-rename-exr", "pair-rename-png".
void write_output_pair(const std::string& prefix, const std::string& exr_bytes, const std::string& png_bytes);

// Finishes (marker present) or removes (no marker) the staged files of runs that are no
// longer alive; returns how many runs it cleaned up.
int recover_output_pair(const std::string& prefix);

}  // namespace sbn::render
