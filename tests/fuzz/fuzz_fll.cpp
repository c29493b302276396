// The FLL importer (rule bases a user loads or a console sends): parse, check, build, and
// evaluate what builds at the corners and the middle of its input ranges.
#include "core/fuzzy/fll/fll_importer.h"
#include "fuzz_engine.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fz = heed::core::fuzzy;
  const std::string text = heed::fuzz::text(data, size);
  (void)fz::checkFll(text);
  auto engine = fz::importFll(text);
  if (engine) heed::fuzz::evaluateCorners(*engine);
  return 0;
}
