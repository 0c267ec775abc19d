#pragma once
// Replacing a set of files in a directory as one transaction.
//
// The new files go into a fresh sibling directory, ".DIR.sbn-stage", beside hard links to
// every other file DIR holds (and to the files whose bytes do not change); each file and the
// directory are fsync'ed; then one renameat2(RENAME_EXCHANGE) makes the two directories
// trade places, and the parent is fsync'ed. A reader that opens DIR sees the whole old set
// or the whole new set, never a mix, and a kill at any moment leaves one of the two whole.
// The retired set (now under the staging name) is then removed.
#include <map>
#include <string>

namespace sbn {

// The staging name beside DIR. Nothing but replace_directory_files makes it.
std::string staging_directory(const std::string& dir);

// Checks, before any work is done, that DIR can be replaced this way: DIR exists (it is
// created), its parent is writable, DIR is not a mount point, DIR holds only regular files
// and symlinks, and the file system supports RENAME_EXCHANGE. Throws std::runtime_error
// naming the problem.
void check_directory_replaceable(const std::string& dir);

// Replaces (or adds) the named files in DIR (created if missing) in one atomic step; other
// entries are carried over untouched. The caller holds DIR's DirectoryLock. A staging
// directory a killed run left behind is removed first. Throws std::runtime_error naming the
// file and the errno text if anything fails before the switch, and then DIR is exactly
// as it was. Refuses (throws) if DIR holds a directory or a special file, or if a name to
// replace is not a regular file. If only the final fsync of the parent fails, the new set
// is in place and the error says so.
void replace_directory_files(const std::string& dir, const std::map<std::string, std::string>& files);

}  // namespace sbn
