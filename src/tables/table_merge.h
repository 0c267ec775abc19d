#pragma once
// Joining table sets baked apart (one size per machine of a farm) into one set
// (sbn-table merge, docs/table-format.md "Merging shards").
#include <stdexcept>
#include <string>
#include <vector>

#include "tables/manifest.h"

namespace sbn {

// Why a merge was refused; nothing was written.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeOptions {
  // Accept shards whose tool versions, kinds or bake settings (tuning.settings) differ;
  // the merged set then records the first shard's tool version and kind.
  bool allow_mismatch = false;
  std::string command;  // the set's regenerating command, e.g. "sbn-table merge a b --out t"
};

// The merged set of the shard directories, in order. First every shard must verify
// (verify_manifest: every listed file against its SHA-256 and the .bin), then: the same
// tool version, kind and settings everywhere (unless allow_mismatch), and a table name in
// two shards only with the same .bin bytes and manifest record (else always refused).
// Throws MergeRefused naming the shard and the cause.
ManifestTableSet plan_merge(const std::vector<std::string>& shards, const MergeOptions& options);

// plan_merge, then write_table_set(out, ...): one transaction, so `out` holds its old set or
// the whole merged one at every moment. Returns the number of tables written.
size_t merge_table_sets(const std::vector<std::string>& shards, const std::string& out, const MergeOptions& options);

}  // namespace sbn
