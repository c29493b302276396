#include "app/common/resource_dir.h"

#include <cstdlib>
#include <filesystem>

namespace heed::app {

namespace {
std::string findResourcesDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("HEED_RESOURCES"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // PREFIX/bin/tool → PREFIX/share/heed: an install, or the build tree, whose share/heed is a
  // link to the source tree's resources (app/CMakeLists.txt). No path is compiled in.
  return (ec ? fs::path("..") : exe.parent_path().parent_path()) / "share" / "heed";
}
}  // namespace

// Looked up once: the executable does not move while it runs.
std::string resourcesDir() {
  static const std::string dir = findResourcesDir();
  return dir;
}

std::string resourcePath(const std::string& relative) { return resourcesDir() + "/" + relative; }

const std::vector<std::string>& interestRuleBases() {
  static const std::vector<std::string> names{"approach", "paper"};
  return names;
}

std::string interestFile() { return interestFile(""); }

std::string interestFile(const std::string& name_or_path, const std::string& res) {
  if (name_or_path.empty() || name_or_path == "approach")
    return res + "/fuzzy/interest_approach.fll";
  if (name_or_path == "paper") return res + "/fuzzy/interest.fll";
  return name_or_path;
}

}  // namespace heed::app
