// The rule parser (a rule typed in the console's editor) against the interest rule base's
// variables.
#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_importer.h"
#include "core/fuzzy/rule/rule_parser.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fz = heed::core::fuzzy;
  static const fz::Engine engine =
      *fz::importFllFile(std::string(HEED_RESOURCES_DIR) + "/fuzzy/interest.fll");
  int column = 0;
  (void)fz::parseRule(heed::fuzz::text(data, size), engine.spec().inputs, engine.spec().outputs,
                      &column);
  return 0;
}
