#pragma once
// The source tree's shipped resources, as the tests pass them to the core (which never looks
// for them itself).
#include <string>

namespace heed::test {

inline std::string resourcePath(const std::string& relative) {
  return std::string(HEED_RESOURCES_DIR) + "/" + relative;
}
inline std::string interestFll() { return resourcePath("fuzzy/interest.fll"); }
inline std::string interestApproachFll() { return resourcePath("fuzzy/interest_approach.fll"); }

}  // namespace heed::test
