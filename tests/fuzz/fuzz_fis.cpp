// The MATLAB .fis importer (rule bases a user brings from MATLAB or fuzzylite): parse, build,
// and evaluate what builds.
#include "core/fuzzy/fis/fis_importer.h"
#include "fuzz_engine.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto engine = heed::core::fuzzy::importFis(heed::fuzz::text(data, size));
  if (engine) heed::fuzz::evaluateCorners(*engine);
  return 0;
}
