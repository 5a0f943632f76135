// What this binary was built from: the project version and the git revision of the source tree
// at build time (scripts/cmake/build-info.cmake writes them into the build tree on every build,
// so a new commit shows without reconfiguring).
#pragma once

namespace hrisim {

const char* HrisimVersion();
// 40 hex digits, with "-dirty" appended when the tree had uncommitted changes; "unknown" when
// the sources were not a git checkout.
const char* HrisimGitRevision();

}  // namespace hrisim
