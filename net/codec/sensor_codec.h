#pragma once
// Codecs for raw sensor data: core::SensorFrame <-> heed.v1.SensorFrame bytes, and the
// display image (heed.v1.CameraImage). Pure functions, thread-safe. Decoders never throw:
// bad bytes give an Error saying what is wrong.
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"

namespace heed::net {

enum class ImageCodec {
  Png,      // lossless (8-bit grey/BGR, 16-bit grey); float images fall back to Raw
  Jpeg,     // lossy, 8-bit only (16-bit / float images fall back to Png / Raw)
  RawZstd,  // exact pixels, zstd-compressed
};

struct SensorFrameCodecOptions {
  ImageCodec images = ImageCodec::Png;  // lossless by default: a replay must reproduce perception
  int jpeg_quality = 90;                // 1..100
  int png_compression = 1;              // 0..9 (1: fast, still lossless)
  int zstd_level = 1;                   // 1..19
  core::Status validate() const;
};

core::Result<std::string> encodeSensorFrame(const core::SensorFrame& frame,
                                            const SensorFrameCodecOptions& options = {});
core::Result<core::SensorFrame> decodeSensorFrame(std::string_view bytes);

struct CameraImage {
  double stamp = 0;  // s
  long frame = -1;
  cv::Mat bgr;       // decoded pixels (CV_8UC3 or CV_8UC1)
  std::string jpeg;  // the JPEG as sent
};

// `image`: CV_8UC3 BGR or CV_8UC1. quality 1..100.
core::Result<std::string> encodeCameraImage(const cv::Mat& image, double stamp, long frame,
                                            int quality = 80);
core::Result<CameraImage> decodeCameraImage(std::string_view bytes);

}  // namespace heed::net
