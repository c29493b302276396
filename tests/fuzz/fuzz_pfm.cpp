// The PFM reader (Middlebury's ground-truth disparities).
#include "core/io/pfm_image.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)heed::core::decodePfm(std::string_view(reinterpret_cast<const char*>(data), size),
                              "fuzz.pfm");
  return 0;
}
