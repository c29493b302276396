#pragma once
// Where the tools find heed's shipped resources (rule bases, scenarios, faces, textures):
// PREFIX/share/heed beside the binary's PREFIX/bin (an install to any prefix, or the build tree,
// where share/heed links to the source tree's resources/), or the folder named by the
// environment variable HEED_RESOURCES. The core never looks for them: the tools pass paths.
#include <string>

namespace heed::app {

// The resources folder, without a trailing slash.
std::string resourcesDir();
// resourcesDir() + "/" + relative, e.g. resourcePath("fuzzy/interest.fll").
std::string resourcePath(const std::string& relative);
// The interest rule base every tool's perception pipeline uses.
std::string interestFile();

}  // namespace heed::app
