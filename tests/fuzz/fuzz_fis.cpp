// The MATLAB .fis importer (rule bases a user brings from MATLAB or fuzzylite): parse, build,
// and evaluate what builds at the corners and the middle of its input ranges.
#include <vector>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fis/fis_importer.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fz = heed::core::fuzzy;
  const std::string text = heed::fuzz::text(data, size);
  auto engine = fz::importFis(text);
  if (!engine) return 0;
  fz::Workspace ws(*engine);
  std::vector<double> in(engine->inputCount()), out(engine->outputCount());
  for (double t : {0.0, 0.5, 1.0}) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto& v = engine->spec().inputs[i];
      in[i] = v.minimum + t * (v.maximum - v.minimum);
    }
    engine->evaluate(in, out, ws);
  }
  return 0;
}
