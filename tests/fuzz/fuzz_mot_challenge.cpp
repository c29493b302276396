// The MOTChallenge reader (ground truth and tracker output), and what parses evaluated
// against itself.
#include "core/metrics/mot_challenge.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto rows = heed::core::parseMotChallenge(heed::fuzz::text(data, size), "gt.txt");
  if (rows && rows->size() <= 2000) (void)heed::core::evaluateMotChallenge(*rows, *rows);
  return 0;
}
