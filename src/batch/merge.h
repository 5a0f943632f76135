// hrisim merge: the run directories of a sweep's shards → one directory whose trials.csv and
// summary.csv are byte-identical to those of a single run of the whole sweep.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hrisim {

struct MergeReport {
  std::size_t trials = 0;
  std::size_t errors = 0;             // rows with outcome "error"
  std::vector<std::string> warnings;  // e.g. shards built from different git revisions
};

// Checks before writing anything, throwing ConfigError naming the directory: every manifest has
// the same configuration hash and is complete, no trial appears twice, none is missing.
MergeReport MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace hrisim
