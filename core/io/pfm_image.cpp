#include "core/io/pfm_image.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "core/geometry/camera_model.h"
#include "core/io/bounded_file.h"

namespace heed::core {

namespace {

// One whitespace-separated header token; false at the end of the bytes.
bool token(std::string_view d, std::size_t& pos, std::string& out) {
  while (pos < d.size() && std::isspace(static_cast<unsigned char>(d[pos]))) ++pos;
  const std::size_t start = pos;
  while (pos < d.size() && !std::isspace(static_cast<unsigned char>(d[pos])) && pos - start < 32)
    ++pos;
  out.assign(d.substr(start, pos - start));
  return !out.empty();
}

bool side(const std::string& s, int& out) {
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  out = std::stoi(s);
  return out > 0 && out <= kMaxImageSide;
}

}  // namespace

Result<cv::Mat> decodePfm(std::string_view d, const std::string& name) {
  std::size_t pos = 0;
  std::string kind, w, h, scale_text;
  if (!token(d, pos, kind) || (kind != "Pf" && kind != "PF"))
    return makeError("'" + name + "' is not a PFM image (no 'Pf' or 'PF' line)");
  if (!token(d, pos, w) || !token(d, pos, h) || !token(d, pos, scale_text))
    return makeError("'" + name + "': PFM header is truncated");
  int width = 0, height = 0;
  if (!side(w, width) || !side(h, height))
    return makeError("'" + name + "': PFM size '" + w + " " + h + "' is out of range (1.." +
                     std::to_string(kMaxImageSide) + " a side)");
  char* end = nullptr;
  const double scale = std::strtod(scale_text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(scale) || scale == 0)
    return makeError("'" + name + "': PFM scale '" + scale_text + "' is not a non-zero number");
  if (pos >= d.size() || !std::isspace(static_cast<unsigned char>(d[pos])))
    return makeError("'" + name + "': PFM header is truncated");
  ++pos;  // the single whitespace that ends the header
  const int channels = kind == "PF" ? 3 : 1;
  const std::uint64_t need = std::uint64_t(width) * std::uint64_t(height) * channels * 4;
  if (d.size() - pos < need)
    return makeError("'" + name + "': PFM claims " + std::to_string(width) + "x" +
                     std::to_string(height) + " (" + std::to_string(need) + " bytes of pixels), " +
                     std::to_string(d.size() - pos) + " bytes follow the header");
  cv::Mat m(height, width, CV_32FC(channels));
  const bool swap = (scale < 0) != (std::endian::native == std::endian::little);
  const std::size_t row_bytes = std::size_t(width) * channels * 4;
  for (int r = 0; r < height; ++r) {
    auto* dst = m.ptr<std::uint8_t>(height - 1 - r);
    std::memcpy(dst, d.data() + pos + row_bytes * r, row_bytes);
    if (swap)
      for (std::size_t i = 0; i < row_bytes; i += 4) {
        std::swap(dst[i], dst[i + 3]);
        std::swap(dst[i + 1], dst[i + 2]);
      }
  }
  if (channels == 3) cv::cvtColor(m, m, cv::COLOR_RGB2BGR);
  return m;
}

Result<cv::Mat> readPfm(const std::string& path) {
  // The largest PFM heed accepts: kMaxImageSide² colour pixels and a header.
  constexpr std::uint64_t kMaxBytes = std::uint64_t(kMaxImageSide) * kMaxImageSide * 12 + 64;
  auto data = readBoundedFile(path, kMaxBytes, "PFM image");
  if (!data) return data.error();
  return decodePfm(*data, path);
}

}  // namespace heed::core
