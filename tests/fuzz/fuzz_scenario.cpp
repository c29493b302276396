// The scenario parser (files of the simulator and the evaluator), includes resolved against
// the repository's scenario folder; what parses has its sweeps expanded.
#include "fuzz_input.h"
#include "robot/sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace sim = heed::robot::sim;
  auto sc = sim::parseScenario(heed::fuzz::text(data, size), "fuzz.scn",
                               std::string(HEED_RESOURCES_DIR) + "/scenarios");
  if (sc) (void)sim::expandSweeps(*sc);
  return 0;
}
