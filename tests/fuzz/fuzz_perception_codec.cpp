// The perception codec: perception results, plan-view maps (quantised, zstd) and face crops
// (JPEG), as a console or a replay decodes them.
#include "fuzz_input.h"
#include "net/codec/perception_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::size_t which = heed::fuzz::pick(data, size, 3);
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (which == 0)
    (void)heed::net::decodePerception(bytes);
  else if (which == 1)
    (void)heed::net::decodePlanViewMaps(bytes);
  else if (which == 2)
    (void)heed::net::decodeFaceCrops(bytes);
  return 0;
}
