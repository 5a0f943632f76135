// Where hrisim finds its data: models/, scenarios/, scripts/plots/ and baselines/.
#pragma once

#include <string>

namespace hrisim {

// The first of, each used only when it holds a models/ folder:
//   1. $HRISIM_DATA_DIR;
//   2. <prefix>/share/hrisim beside an installed binary <prefix>/bin/<program> (cmake --install,
//      the .deb), found from /proc/self/exe, so an installed hrisim runs from any directory;
//   3. the source tree of a build-tree binary, named by the file hrisim-source-dir that CMake
//      writes next to the binaries (build/), so nothing of the build machine is compiled in.
// Throws ConfigError listing the places it looked when none holds models/.
std::string DataDir();

}  // namespace hrisim
