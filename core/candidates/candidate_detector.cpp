#include "core/candidates/candidate_detector.h"

namespace heed::core {

Result<CandidateDetector> CandidateDetector::create(const CandidateOptions& options) {
  auto m = MapCandidateDetector::create(options);
  if (!m) return m.error();
  return CandidateDetector(std::move(*m));
}

}  // namespace heed::core
