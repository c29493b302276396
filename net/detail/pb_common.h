#pragma once
// Conversions between core values and the shared heed.v1 messages (private to net/: it
// includes generated protobuf headers).
#include <climits>
#include <cstdint>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"
#include "heed/v1/common.pb.h"
#include "net/protocol.h"
#include "net/telemetry_messages.h"

namespace heed::net::detail {

double wallClock();  // s since the Unix epoch

void fillHeader(heed::v1::Header* h, double stamp, long frame, const char* frame_id);
MessageInfo toInfo(const heed::v1::Header& h);

template <typename Message>
core::Status parseBytes(Message& m, std::string_view bytes, const char* what) {
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
    return core::makeError(std::string(what) + ": message larger than 2 GB");
  if (!m.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())))
    return core::makeError(std::string(what) + ": not a valid heed.v1 message (" +
                           std::to_string(bytes.size()) + " bytes)");
  return {};
}

// parseBytes, then refuses a header of another protocol version.
template <typename Message>
core::Status parse(Message& m, std::string_view bytes, const char* what) {
  if (auto st = parseBytes(m, bytes, what); !st) return st;
  if (m.has_header() && m.header().protocol_version() != 0 &&
      m.header().protocol_version() != kProtocolVersion)
    return core::makeError(
        std::string(what) + ": protocol version " + std::to_string(m.header().protocol_version()) +
        " is not supported (this build speaks " + std::to_string(kProtocolVersion) + ")");
  return {};
}

inline void set(heed::v1::Vec2* v, double x, double y) {
  v->set_x(x);
  v->set_y(y);
}
void toPb(const cv::Rect& r, heed::v1::Rect* out);
cv::Rect fromPb(const heed::v1::Rect& r);
void toPb(const core::PinholeIntrinsics& k, heed::v1::PinholeIntrinsics* out);
core::PinholeIntrinsics fromPb(const heed::v1::PinholeIntrinsics& k);
void toPb(const core::Pose2D& p, heed::v1::Pose2D* out);
core::Pose2D fromPb(const heed::v1::Pose2D& p);
void toPb(const core::PtuAngles& a, heed::v1::PtuAngles* out);
core::PtuAngles fromPb(const heed::v1::PtuAngles& a);

enum class ImageCodecKind { Png, Jpeg, RawZstd };
// Empty Mat → empty Image. Falls back to lossless when the codec cannot hold the depth.
core::Status encodeImage(const cv::Mat& m, ImageCodecKind codec, int quality, int level,
                         heed::v1::Image* out);
// Width and height from a PNG or JPEG header without decoding it; false if not found.
bool compressedImageSize(std::string_view data, int& width, int& height);
// cv::imdecode after checking the header's size (≤ max_side, and equal to the expected size
// when expected_w > 0): damaged input must not make the decoder allocate gigabytes.
cv::Mat safeImdecode(std::string_view data, int flags, int expected_w, int expected_h,
                     int max_side = 8192);

// Empty Image → empty Mat. Checks the decoded size and type against the declared ones.
core::Result<cv::Mat> decodeImage(const heed::v1::Image& img, const char* what);

}  // namespace heed::net::detail
