// The RGB-D camera file (YAML: intrinsics, depth scale, ground plane).
#include "core/io/rgbd_camera_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (auto f = heed::core::parseRgbdCameraFile(heed::fuzz::text(data, size), "fuzz.yaml"))
    (void)f->intrinsics.validate();
  return 0;
}
