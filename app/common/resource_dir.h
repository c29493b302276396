#pragma once
// Where the tools find heed's shipped resources (rule bases, scenarios, faces, textures):
// beside an installed binary (PREFIX/bin/tool → PREFIX/share/heed), else the source tree's
// resources/ this build was made from.
#include <filesystem>
#include <string>

namespace heed::app {

inline std::string resourcesDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "heed";
    if (fs::is_directory(installed / "fuzzy", ec)) return installed.string();
  }
  return HEED_RESOURCES_DIR;
}

}  // namespace heed::app
