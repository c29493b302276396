// The Middlebury calib.txt reader (cam0, doffs, baseline, width, height, ndisp).
#include "core/geometry/camera_model.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (auto c = heed::core::parseMiddleburyCalib(heed::fuzz::text(data, size), "calib.txt"))
    (void)c->calib.depthFromDisparity(c->ndisp);
  return 0;
}
