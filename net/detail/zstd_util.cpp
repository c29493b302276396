#include "net/detail/zstd_util.h"

#include <zstd.h>

#include <algorithm>
#include <memory>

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
    return core::makeError(
        "zstd frame declares " +
        (declared == ZSTD_CONTENTSIZE_UNKNOWN ? std::string("no") : std::to_string(declared)) +
        " bytes; the limit is " + std::to_string(max_size));
  std::string out;
  auto st = zstdDecompressExact(data, static_cast<std::size_t>(declared), out);
  if (!st) return st.error();
  return out;
}

core::Status zstdDecompressExact(std::string_view data, std::size_t size, std::string& out) {
  const unsigned long long declared = ZSTD_getFrameContentSize(data.data(), data.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) return core::makeError("zstd: not a zstd frame");
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != size)
    return core::makeError("zstd frame holds " + std::to_string(declared) + " bytes, expected " +
                           std::to_string(size));
  // A frame header can claim any size: the output grows with what really decompresses
  // (doubling), so damaged input costs about what it holds, never what it claims.
  std::unique_ptr<ZSTD_DCtx, std::size_t (*)(ZSTD_DCtx*)> ctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
  if (!ctx) return core::makeError("zstd: out of memory");
  constexpr std::size_t kFirstStep = 64u << 10;
  out.resize(std::min(size, kFirstStep));
  ZSTD_inBuffer in{data.data(), data.size(), 0};
  std::size_t produced = 0, pending = 1;
  while (in.pos < in.size || pending != 0) {
    if (produced == out.size()) {
      if (out.size() == size) {  // all expected bytes are out: only the frame's end may follow
        char extra = 0;
        ZSTD_outBuffer ob{&extra, 1, 0};
        const std::size_t before = in.pos;
        pending = ZSTD_decompressStream(ctx.get(), &ob, &in);
        if (ZSTD_isError(pending))
          return core::makeError(std::string("zstd: ") + ZSTD_getErrorName(pending));
        if (ob.pos > 0)
          return core::makeError("zstd data hold more than the expected " + std::to_string(size) +
                                 " bytes");
        if (in.pos == before && pending != 0)
          return core::makeError("zstd: the data end inside a frame");
        continue;
      }
      out.resize(std::min(size, std::max(kFirstStep, out.size() * 2)));
    }
    ZSTD_outBuffer ob{out.data(), out.size(), produced};
    const std::size_t before = in.pos;
    pending = ZSTD_decompressStream(ctx.get(), &ob, &in);
    if (ZSTD_isError(pending))
      return core::makeError(std::string("zstd: ") + ZSTD_getErrorName(pending));
    const bool progress = ob.pos != produced || in.pos != before;
    produced = ob.pos;
    if (!progress && produced < out.size())
      return core::makeError("zstd: the data end inside a frame");
  }
  out.resize(produced);
  if (produced != size)
    return core::makeError("zstd gave " + std::to_string(produced) + " bytes, expected " +
                           std::to_string(size));
  return {};
}

}  // namespace heed::net::detail
