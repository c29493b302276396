#include "app/common/resource_dir.h"

#include <filesystem>

namespace heed::app {

std::string resourcesDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "heed";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return HEED_RESOURCES_DIR;  // this build's source tree (app/CMakeLists.txt)
}

std::string resourcePath(const std::string& relative) { return resourcesDir() + "/" + relative; }

std::string interestFile() { return resourcePath("fuzzy/interest.fll"); }

}  // namespace heed::app
