#pragma once
// Replacing a set of files in a directory as one transaction, inside the directory itself.
//
// Only the named files are touched: nothing else in DIR (a user's file, one written into
// DIR during the commit, a subdirectory) is read, moved, deleted or put back, and nothing
// outside DIR is created, so it works wherever files in DIR can be created and renamed: an
// overlayfs lower layer, a bind mount, a mount point, a sticky parent, protected_hardlinks.
//
// The commit, a write-ahead journal as databases keep one (DIR/.sbn-commit):
//  1. the journal says "staging" and lists the staged names (.NAME.sbn-new) it may create;
//  2. each changed file is written to its staged name and fsync'ed;
//  3. the journal is replaced, in one rename, by one saying "commit": the commit point;
//  4. each staged file is renamed over its final name, the manifest last, DIR is fsync'ed;
//  5. the journal is removed.
// A kill or an error before 3 leaves the old files untouched (the next write removes the
// staged ones); after 3 the new set is committed: the next write renames what is left
// (roll forward), and readers that open files through open_committed() see the new set at
// once. A file whose bytes do not change is not rewritten (it keeps its mtime).
#include <map>
#include <string>

namespace sbn {

inline constexpr const char* kCommitJournalName = ".sbn-commit";

// Checks, before any work is done, that DIR can take a commit: DIR exists (it is created)
// and is a directory, and a file can be created, renamed and removed in it (a probe that
// leaves nothing behind, also when it fails). Throws std::runtime_error naming the problem.
void check_directory_replaceable(const std::string& dir);

// Replaces (or adds) the named files in DIR (created if missing) as described above. The
// caller holds DIR's DirectoryLock. DIR is resolved once (realpath), so a path through a
// symlink ("sl/../tables") is locked, read and written as the same directory. Throws
// std::runtime_error naming the file and the errno text; before the commit point DIR is
// then as it was. Refuses (throws) if a name to replace exists and is not a regular file.
// Fault points (util/fault_point.h): journal, create, write, fsync, fsync-dir, commit,
// rename, fsync-renamed, remove-journal. `last`, if it is among the files, is renamed last
// (the manifest: a reader that sees the new one finds every file it lists new).
void replace_directory_files(const std::string& dir, const std::map<std::string, std::string>& files,
                             const std::string& last = "");

// Opens NAME in the directory dirfd as the committed set has it: while a commit is being
// applied (or after a kill during that), its staged file, else the file itself. Returns
// the fd or -1 (errno set), like openat.
int open_committed(int dirfd, const std::string& name, int flags);

// Changes whenever a commit starts, passes its commit point, renames `last` or ends:
// readers that check several files compare it before and after, and read again when it
// moved.
std::string commit_generation(int dirfd, const std::string& last);

}  // namespace sbn
