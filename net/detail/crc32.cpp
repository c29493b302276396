#include "net/detail/crc32.h"

#include <zlib.h>

namespace heed::net::detail {

std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t size) {
  return static_cast<std::uint32_t>(
      ::crc32_z(crc, static_cast<const Bytef*>(data), static_cast<z_size_t>(size)));
}

}  // namespace heed::net::detail
