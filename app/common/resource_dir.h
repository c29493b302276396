#pragma once
// Where the tools find heed's shipped resources (rule bases, scenarios, faces, textures):
// PREFIX/share/heed beside the binary's PREFIX/bin (an install to any prefix, or the build tree,
// where share/heed links to the source tree's resources/), or the folder named by the
// environment variable HEED_RESOURCES. The core never looks for them: the tools pass paths.
#include <string>
#include <vector>

namespace heed::app {

// The resources folder, without a trailing slash.
std::string resourcesDir();
// resourcesDir() + "/" + relative, e.g. resourcePath("fuzzy/interest.fll").
std::string resourcePath(const std::string& relative);
// The shipped interest rule bases by name, the default first: "approach", "paper".
const std::vector<std::string>& interestRuleBases();
// The interest rule base every tool's perception pipeline uses by default:
// fuzzy/interest_approach.fll, the fuzzy paper's rules and the person's approach speed.
std::string interestFile();
// An interest rule base by name, in the resources folder `res`: "approach" or empty (the
// default above), "paper" (fuzzy/interest.fll: the fuzzy paper's 27 rules alone), or the path
// of an FLL file, returned as it is.
std::string interestFile(const std::string& name_or_path, const std::string& res = resourcesDir());

}  // namespace heed::app
