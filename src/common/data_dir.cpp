#include "common/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/io.h"

namespace hrisim {
namespace fs = std::filesystem;

namespace {

bool HoldsModels(const fs::path& dir) {
  std::error_code ec;
  return !dir.empty() && fs::is_directory(dir / "models", ec);
}

}  // namespace

std::string DataDir() {
  std::vector<std::string> looked;
  if (const char* env = std::getenv("HRISIM_DATA_DIR"); env && *env) {
    if (HoldsModels(env)) return fs::path(env).lexically_normal().string();
    looked.push_back(fmt::format("$HRISIM_DATA_DIR={}", env));
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    const fs::path installed = bin.parent_path() / "share" / "hrisim";
    if (HoldsModels(installed)) return installed.string();
    looked.push_back(installed.string());
    const fs::path marker = bin / "hrisim-source-dir";
    if (fs::is_regular_file(marker, ec)) {
      std::string source = ReadFile(marker.string(), "source-dir marker");
      while (!source.empty() && (source.back() == '\n' || source.back() == '\r')) source.pop_back();
      if (HoldsModels(source)) return source;
      looked.push_back(fmt::format("{} (from {})", source, marker.string()));
    }
  }
  std::string list;
  for (const std::string& l : looked) list += "\n  " + l;
  throw ConfigError(
      fmt::format("cannot find hrisim's data (models/, scenarios/, scripts/): set HRISIM_DATA_DIR to the folder "
                  "holding them; looked in:{}",
                  list));
}

}  // namespace hrisim
