// A scenario file and the files it extends (`extends: other.yaml`, docs/scenario-format.md#extends),
// merged into one YAML tree before anything is parsed: the extending file's keys over the
// extended one's, maps key by key, lists of named maps (agents, items) element by name,
// variants by name. Every node keeps the file that wrote it (ConfigNode::origins), so errors name
// that file's line:col and relative paths in components resolve against it.
#pragma once

#include <string>

#include "common/config.h"

namespace hrisim {

// At most this many files in one chain of `extends:` (a longer one is almost surely a mistake).
inline constexpr int kMaxExtendsDepth = 16;

// `text` (the file at `path`) with every file it extends merged in; without `extends:`, the file's
// own tree. Throws ConfigError at the `extends:` value's file:line:col for a missing file, a
// cycle or a chain longer than kMaxExtendsDepth.
ConfigNode ParseScenarioTree(const std::string& text, const std::string& path);
ConfigNode LoadScenarioTree(const std::string& path);

// True when the top level of `text` (a YAML map) has the key `extends`.
bool HasExtends(const ConfigNode& doc);

}  // namespace hrisim
