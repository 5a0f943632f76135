// libFuzzer target over the scenario / sweep / override / baseline / trials.csv parsers
// (tests/fuzz/parse_one.h). Built and run by scripts/fuzz.sh with Debian's clang; not part of
// the normal build.
#include <cstddef>
#include <cstdint>
#include <string>

#include <unistd.h>

#include "agents/components.h"
#include "parse_one.h"

// Once, before the first input: the built-in components (agents/components.h).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hrisim::RegisterBuiltIns();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const std::string dir = [] {
    char tmpl[] = "/tmp/hrisim-fuzz-XXXXXX";
    return std::string(mkdtemp(tmpl));
  }();
  const auto target = static_cast<hrisim::fuzz::Target>(data[0] % static_cast<uint8_t>(hrisim::fuzz::Target::kCount));
  hrisim::fuzz::ParseOne(target, std::string(reinterpret_cast<const char*>(data + 1), size - 1), dir,
                         std::string(HRISIM_SOURCE_DIR) + "/models/worlds");
  return 0;
}
