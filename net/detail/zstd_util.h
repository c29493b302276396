#pragma once
// zstd one-shot helpers (private to net/). Thread-safe.
#include <cstddef>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace heed::net::detail {

std::string zstdCompress(std::string_view data, int level);
void zstdCompressInto(std::string_view data, int level, std::string& out);
// Refuses frames that declare more than max_size bytes or an unknown size above it.
core::Result<std::string> zstdDecompress(std::string_view data, std::size_t max_size);
// Exactly `size` bytes expected (MCAP chunks know their uncompressed size).
core::Status zstdDecompressExact(std::string_view data, std::size_t size, std::string& out);

}  // namespace heed::net::detail
