#pragma once
// Where the tools find heed's shipped resources (rule bases, scenarios, faces, textures):
// beside an installed binary (PREFIX/bin/tool → PREFIX/share/heed), else the source tree's
// resources/ this build was made from. The core never looks for them: the tools pass paths.
#include <string>

namespace heed::app {

// The resources folder, without a trailing slash.
std::string resourcesDir();
// resourcesDir() + "/" + relative, e.g. resourcePath("fuzzy/interest.fll").
std::string resourcePath(const std::string& relative);
// The interest rule base every tool's perception pipeline uses.
std::string interestFile();

}  // namespace heed::app
