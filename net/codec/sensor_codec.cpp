#include "net/codec/sensor_codec.h"

#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "heed/v1/sensor.pb.h"
#include "net/detail/pb_common.h"

namespace heed::net {

using detail::fromPb;
using detail::toPb;

core::Status SensorFrameCodecOptions::validate() const {
  if (jpeg_quality < 1 || jpeg_quality > 100)
    return core::makeError("jpeg_quality must be in 1..100, got " + std::to_string(jpeg_quality));
  if (png_compression < 0 || png_compression > 9)
    return core::makeError("png_compression must be in 0..9, got " +
                           std::to_string(png_compression));
  if (zstd_level < 1 || zstd_level > 19)
    return core::makeError("zstd_level must be in 1..19, got " + std::to_string(zstd_level));
  return {};
}

core::Result<std::string> encodeSensorFrame(const core::SensorFrame& f,
                                            const SensorFrameCodecOptions& o) {
  if (auto st = o.validate(); !st) return st.error();
  heed::v1::SensorFrame m;
  detail::fillHeader(m.mutable_header(), f.stamp, -1, "camera");
  const auto codec = o.images == ImageCodec::Png    ? detail::ImageCodecKind::Png
                     : o.images == ImageCodec::Jpeg ? detail::ImageCodecKind::Jpeg
                                                    : detail::ImageCodecKind::RawZstd;
  const int level = codec == detail::ImageCodecKind::Png ? o.png_compression : o.zstd_level;
  auto img = [&](const cv::Mat& mat, heed::v1::Image* out, const char* what,
                 detail::ImageCodecKind c) -> core::Status {
    auto st = detail::encodeImage(mat, c, o.jpeg_quality,
                                  c == detail::ImageCodecKind::RawZstd ? o.zstd_level : level, out);
    if (!st) return core::makeError(std::string(what) + ": " + st.message());
    return {};
  };
  if (f.kind == core::FrameKind::Stereo) {
    m.set_kind(heed::v1::SensorFrame::STEREO);
    if (auto st = img(f.left, m.mutable_left(), "left image", codec); !st) return st.error();
    if (auto st = img(f.right, m.mutable_right(), "right image", codec); !st) return st.error();
    toPb(f.stereo.left, m.mutable_stereo()->mutable_left());
    m.mutable_stereo()->set_baseline(f.stereo.baseline);
    m.mutable_stereo()->set_doffs(f.stereo.doffs);
  } else {
    m.set_kind(heed::v1::SensorFrame::RGBD);
    if (auto st = img(f.color, m.mutable_color(), "colour image", codec); !st) return st.error();
    // Depth is never stored lossy: JPEG would corrupt distances.
    const auto dc = codec == detail::ImageCodecKind::Jpeg ? detail::ImageCodecKind::Png : codec;
    if (auto st = img(f.depth, m.mutable_depth(), "depth image", dc); !st) return st.error();
    toPb(f.rgbd.intrinsics, m.mutable_rgbd()->mutable_intrinsics());
    m.mutable_rgbd()->set_depth_scale(f.rgbd.depth_scale);
  }
  toPb(f.ptu, m.mutable_ptu());
  toPb(f.odom_pose, m.mutable_odom_pose());
  return m.SerializeAsString();
}

core::Result<core::SensorFrame> decodeSensorFrame(std::string_view bytes) {
  heed::v1::SensorFrame m;
  if (auto st = detail::parse(m, bytes, "SensorFrame"); !st) return st.error();
  core::SensorFrame f;
  f.stamp = m.header().stamp();
  if (m.kind() == heed::v1::SensorFrame::STEREO) {
    f.kind = core::FrameKind::Stereo;
    auto l = detail::decodeImage(m.left(), "SensorFrame left image");
    if (!l) return l.error();
    auto r = detail::decodeImage(m.right(), "SensorFrame right image");
    if (!r) return r.error();
    f.left = *l;
    f.right = *r;
    f.stereo.left = fromPb(m.stereo().left());
    f.stereo.baseline = m.stereo().baseline();
    f.stereo.doffs = m.stereo().doffs();
  } else if (m.kind() == heed::v1::SensorFrame::RGBD) {
    f.kind = core::FrameKind::Rgbd;
    auto c = detail::decodeImage(m.color(), "SensorFrame colour image");
    if (!c) return c.error();
    auto d = detail::decodeImage(m.depth(), "SensorFrame depth image");
    if (!d) return d.error();
    f.color = *c;
    f.depth = *d;
    f.rgbd.intrinsics = fromPb(m.rgbd().intrinsics());
    f.rgbd.depth_scale = m.rgbd().depth_scale();
  } else {
    return core::makeError("SensorFrame: kind is neither stereo nor RGB-D");
  }
  f.ptu = fromPb(m.ptu());
  f.odom_pose = fromPb(m.odom_pose());
  return f;
}

core::Result<std::string> encodeCameraImage(const cv::Mat& image, double stamp, long frame,
                                            int quality) {
  if (image.empty()) return core::makeError("camera image is empty");
  if (image.type() != CV_8UC3 && image.type() != CV_8UC1)
    return core::makeError("camera image must be 8-bit BGR or grey");
  if (quality < 1 || quality > 100)
    return core::makeError("JPEG quality must be in 1..100, got " + std::to_string(quality));
  std::vector<uchar> buf;
  if (!cv::imencode(".jpg", image, buf, {cv::IMWRITE_JPEG_QUALITY, quality}))
    return core::makeError("JPEG encoding failed");
  heed::v1::CameraImage m;
  detail::fillHeader(m.mutable_header(), stamp, frame, "camera");
  m.set_jpeg(reinterpret_cast<const char*>(buf.data()), buf.size());
  m.set_width(image.cols);
  m.set_height(image.rows);
  m.set_quality(quality);
  return m.SerializeAsString();
}

core::Result<CameraImage> decodeCameraImage(std::string_view bytes) {
  heed::v1::CameraImage m;
  if (auto st = detail::parse(m, bytes, "CameraImage"); !st) return st.error();
  CameraImage out;
  out.stamp = m.header().stamp();
  out.frame = static_cast<long>(m.header().frame());
  if (m.jpeg().empty()) return core::makeError("CameraImage: no JPEG data");
  out.bgr = detail::safeImdecode(m.jpeg(), cv::IMREAD_UNCHANGED, m.width(), m.height());
  if (out.bgr.empty())
    return core::makeError("CameraImage: the JPEG does not decode to the declared size");
  if (out.bgr.cols != m.width() || out.bgr.rows != m.height())
    return core::makeError("CameraImage: JPEG size differs from the declared size");
  out.jpeg = m.jpeg();
  return out;
}

}  // namespace heed::net
