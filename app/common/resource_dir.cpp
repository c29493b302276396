#include "app/common/resource_dir.h"

#include <filesystem>

namespace heed::app {

namespace {
std::string findResourcesDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "heed";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return HEED_RESOURCES_DIR;  // this build's source tree (app/CMakeLists.txt)
}
}  // namespace

// Looked up once: the executable does not move while it runs.
std::string resourcesDir() {
  static const std::string dir = findResourcesDir();
  return dir;
}

std::string resourcePath(const std::string& relative) { return resourcesDir() + "/" + relative; }

std::string interestFile() { return resourcePath("fuzzy/interest.fll"); }

}  // namespace heed::app
