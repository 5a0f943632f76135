// Where the checkout, the hrisim binary and the test plugins are, for the tests and benchmarks
// that read the repository's files or run the binary. Defined in one file the build generates
// (CMakeLists.txt: BUILD/test_paths.cpp), so no other object depends on where the checkout or
// the build lies, and ccache (with CCACHE_BASEDIR) shares them between checkouts.
#pragma once

namespace hrisim::test::paths {
extern const char* const kSourceDir;
extern const char* const kBinary;
extern const char* const kExamplePlugin;  // examples/planners/straight_to_goal.c
extern const char* const kAbi1Plugin;     // tests/planners/abi_version_plugin.c, ABI 1 and 3
extern const char* const kAbi3Plugin;
extern const char* const kHostilePlugin;  // tests/planners/hostile_plugin.c
}  // namespace hrisim::test::paths

#define HRISIM_SOURCE_DIR (::hrisim::test::paths::kSourceDir)
#define HRISIM_BINARY (::hrisim::test::paths::kBinary)
#define HRISIM_EXAMPLE_PLUGIN (::hrisim::test::paths::kExamplePlugin)
#define HRISIM_ABI1_PLUGIN (::hrisim::test::paths::kAbi1Plugin)
#define HRISIM_ABI3_PLUGIN (::hrisim::test::paths::kAbi3Plugin)
#define HRISIM_HOSTILE_PLUGIN (::hrisim::test::paths::kHostilePlugin)
