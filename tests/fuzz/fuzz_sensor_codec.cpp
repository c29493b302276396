// The sensor codec: sensor frames (PNG, JPEG or raw zstd images, as recorded and replayed) and
// the display image.
#include "fuzz_input.h"
#include "net/codec/sensor_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::size_t which = heed::fuzz::pick(data, size, 2);
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (which == 0)
    (void)heed::net::decodeSensorFrame(bytes);
  else if (which == 1)
    (void)heed::net::decodeCameraImage(bytes);
  return 0;
}
