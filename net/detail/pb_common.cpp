#include "net/detail/pb_common.h"

#include <chrono>
#include <cstring>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "net/detail/zstd_util.h"
#include "net/protocol.h"

namespace heed::net::detail {

using core::kMaxImageSide;

double wallClock() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

void fillHeader(heed::v1::Header* h, double stamp, long frame, const char* frame_id) {
  h->set_protocol_version(kProtocolVersion);
  h->set_stamp(stamp);
  h->set_frame(frame);
  if (frame_id) h->set_frame_id(frame_id);
}

MessageInfo toInfo(const heed::v1::Header& h) {
  MessageInfo i;
  i.protocol_version = h.protocol_version();
  i.sequence = h.sequence();
  i.stamp = h.stamp();
  i.publish_time = h.publish_time();
  i.frame = static_cast<long>(h.frame());
  i.frame_id = h.frame_id();
  return i;
}

void toPb(const cv::Rect& r, heed::v1::Rect* out) {
  out->set_x(r.x);
  out->set_y(r.y);
  out->set_width(r.width);
  out->set_height(r.height);
}
cv::Rect fromPb(const heed::v1::Rect& r) { return {r.x(), r.y(), r.width(), r.height()}; }

void toPb(const core::PinholeIntrinsics& k, heed::v1::PinholeIntrinsics* out) {
  out->set_fx(k.fx);
  out->set_fy(k.fy);
  out->set_cx(k.cx);
  out->set_cy(k.cy);
  out->set_width(k.width);
  out->set_height(k.height);
}
core::PinholeIntrinsics fromPb(const heed::v1::PinholeIntrinsics& k) {
  core::PinholeIntrinsics o;
  o.fx = k.fx();
  o.fy = k.fy();
  o.cx = k.cx();
  o.cy = k.cy();
  o.width = k.width();
  o.height = k.height();
  return o;
}
void toPb(const core::Pose2D& p, heed::v1::Pose2D* out) {
  out->set_x(p.x);
  out->set_y(p.y);
  out->set_theta(p.theta);
}
core::Pose2D fromPb(const heed::v1::Pose2D& p) { return {p.x(), p.y(), p.theta()}; }
void toPb(const core::PtuAngles& a, heed::v1::PtuAngles* out) {
  out->set_pan(a.pan);
  out->set_tilt(a.tilt);
}
core::PtuAngles fromPb(const heed::v1::PtuAngles& a) { return {a.pan(), a.tilt()}; }

core::Status encodeImage(const cv::Mat& m, ImageCodecKind codec, int quality, int level,
                         heed::v1::Image* out) {
  if (m.empty()) return {};
  const int depth = m.depth();
  const int ch = m.channels();
  if (!(depth == CV_8U || depth == CV_16U || depth == CV_32F) || !(ch == 1 || ch == 3))
    return core::makeError("image type " + std::to_string(m.type()) +
                           " not supported (8-bit 1/3 channels, 16-bit or float grey)");
  out->set_width(m.cols);
  out->set_height(m.rows);
  out->set_channels(ch);
  out->set_element_type(depth == CV_8U    ? heed::v1::Image::U8
                        : depth == CV_16U ? heed::v1::Image::U16
                                          : heed::v1::Image::F32);
  if (codec == ImageCodecKind::Jpeg && depth != CV_8U) codec = ImageCodecKind::Png;
  if (codec == ImageCodecKind::Png && (depth == CV_32F || (depth == CV_16U && ch != 1)))
    codec = ImageCodecKind::RawZstd;
  std::vector<uchar> buf;
  if (codec == ImageCodecKind::RawZstd) {
    cv::Mat c = m.isContinuous() ? m : m.clone();
    out->set_encoding(heed::v1::Image::RAW_ZSTD);
    out->set_data(zstdCompress(
        std::string_view(reinterpret_cast<const char*>(c.data), c.total() * c.elemSize()), level));
    return {};
  }
  const bool jpeg = codec == ImageCodecKind::Jpeg;
  std::vector<int> params = jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, quality}
                                 : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, level};
  if (!cv::imencode(jpeg ? ".jpg" : ".png", m, buf, params))
    return core::makeError("image encoding failed");
  out->set_encoding(jpeg ? heed::v1::Image::JPEG : heed::v1::Image::PNG);
  out->set_data(reinterpret_cast<const char*>(buf.data()), buf.size());
  return {};
}

bool compressedImageSize(std::string_view d, int& w, int& h) {
  const auto* p = reinterpret_cast<const unsigned char*>(d.data());
  const std::size_t n = d.size();
  if (n >= 24 && std::memcmp(p, "\x89PNG\r\n\x1a\n", 8) == 0 &&
      std::memcmp(p + 12, "IHDR", 4) == 0) {
    w = static_cast<int>((p[16] << 24) | (p[17] << 16) | (p[18] << 8) | p[19]);
    h = static_cast<int>((p[20] << 24) | (p[21] << 16) | (p[22] << 8) | p[23]);
    return true;
  }
  if (n < 4 || p[0] != 0xFF || p[1] != 0xD8) return false;
  std::size_t i = 2;
  while (i + 9 < n) {
    if (p[i] != 0xFF) return false;
    const unsigned marker = p[i + 1];
    if (marker == 0xFF) {
      ++i;
      continue;
    }
    const std::size_t len = (p[i + 2] << 8) | p[i + 3];
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      h = (p[i + 5] << 8) | p[i + 6];
      w = (p[i + 7] << 8) | p[i + 8];
      return true;
    }
    if (len < 2) return false;
    i += 2 + len;
  }
  return false;
}

cv::Mat safeImdecode(std::string_view data, int flags, int expected_w, int expected_h,
                     int max_side) {
  int w = 0, h = 0;
  if (!compressedImageSize(data, w, h)) return {};
  if (w <= 0 || h <= 0 || w > max_side || h > max_side) return {};
  if (expected_w > 0 && (w != expected_w || h != expected_h)) return {};
  try {
    cv::Mat buf(1, static_cast<int>(data.size()), CV_8UC1, const_cast<char*>(data.data()));
    return cv::imdecode(buf, flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

core::Result<cv::Mat> decodeImage(const heed::v1::Image& img, const char* what) {
  const std::string w(what);
  if (img.encoding() == heed::v1::Image::ENCODING_UNSPECIFIED && img.data().empty())
    return cv::Mat();
  if (img.width() <= 0 || img.height() <= 0 || img.width() > kMaxImageSide ||
      img.height() > kMaxImageSide)
    return core::makeError(w + ": image size " + std::to_string(img.width()) + "x" +
                           std::to_string(img.height()) + " is out of range");
  if (img.channels() != 1 && img.channels() != 3)
    return core::makeError(w + ": " + std::to_string(img.channels()) + " channels (1 or 3)");
  int depth = 0;
  switch (img.element_type()) {
    case heed::v1::Image::U8:
      depth = CV_8U;
      break;
    case heed::v1::Image::U16:
      depth = CV_16U;
      break;
    case heed::v1::Image::F32:
      depth = CV_32F;
      break;
    default:
      return core::makeError(w + ": unknown pixel type");
  }
  const int type = CV_MAKETYPE(depth, img.channels());
  if (img.encoding() == heed::v1::Image::RAW_ZSTD) {
    const std::size_t bytes =
        static_cast<std::size_t>(img.width()) * img.height() * CV_ELEM_SIZE(type);
    if (bytes > (512u << 20)) return core::makeError(w + ": raw image larger than 512 MB");
    std::string raw;
    auto st = zstdDecompressExact(img.data(), bytes, raw);
    if (!st) return core::makeError(w + ": " + st.message());
    cv::Mat m(img.height(), img.width(), type);
    std::memcpy(m.data, raw.data(), raw.size());
    return m;
  }
  if (img.encoding() != heed::v1::Image::PNG && img.encoding() != heed::v1::Image::JPEG)
    return core::makeError(w + ": unknown image encoding");
  const std::string& d = img.data();
  if (d.empty()) return core::makeError(w + ": image has no data");
  cv::Mat m = safeImdecode(d, cv::IMREAD_UNCHANGED, img.width(), img.height(), kMaxImageSide);
  if (m.empty()) return core::makeError(w + ": image does not decode to the declared size");
  if (m.rows != img.height() || m.cols != img.width() || m.type() != type)
    return core::makeError(w + ": decoded image " + std::to_string(m.cols) + "x" +
                           std::to_string(m.rows) + " differs from the declared " +
                           std::to_string(img.width()) + "x" + std::to_string(img.height()));
  return m;
}

}  // namespace heed::net::detail
