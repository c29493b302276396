#pragma once
// CRC-32 (IEEE 802.3, the one MCAP uses), by zlib's crc32_z (about twice as fast as a plain
// slicing-by-8 table here). Pure function, thread-safe.
#include <cstddef>
#include <cstdint>

namespace heed::net::detail {

// Continues `crc` (0 to start) over data; returns the finished CRC.
std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t size);

}  // namespace heed::net::detail
