#include "net/detail/zstd_util.h"

#include <zstd.h>

namespace heed::net::detail {

void zstdCompressInto(std::string_view data, int level, std::string& out) {
  out.resize(ZSTD_compressBound(data.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
  out.resize(ZSTD_isError(n) ? 0 : n);
}

std::string zstdCompress(std::string_view data, int level) {
  std::string out;
  zstdCompressInto(data, level, out);
  return out;
}

core::Result<std::string> zstdDecompress(std::string_view data, std::size_t max_size) {
  const unsigned long long declared = ZSTD_getFrameContentSize(data.data(), data.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) return core::makeError("not a zstd frame");
  if (declared == ZSTD_CONTENTSIZE_UNKNOWN || declared > max_size)
    return core::makeError("zstd frame declares " +
                           (declared == ZSTD_CONTENTSIZE_UNKNOWN ? std::string("no")
                                                                 : std::to_string(declared)) +
                           " bytes; the limit is " + std::to_string(max_size));
  std::string out;
  auto st = zstdDecompressExact(data, static_cast<std::size_t>(declared), out);
  if (!st) return st.error();
  return out;
}

core::Status zstdDecompressExact(std::string_view data, std::size_t size, std::string& out) {
  // Check the frame's own size before allocating: damaged input must not cost gigabytes.
  const unsigned long long declared = ZSTD_getFrameContentSize(data.data(), data.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) return core::makeError("zstd: not a zstd frame");
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != size)
    return core::makeError("zstd frame holds " + std::to_string(declared) + " bytes, expected " +
                           std::to_string(size));
  out.resize(size);
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), data.data(), data.size());
  if (ZSTD_isError(n)) return core::makeError(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != size)
    return core::makeError("zstd gave " + std::to_string(n) + " bytes, expected " +
                           std::to_string(size));
  return {};
}

}  // namespace heed::net::detail
