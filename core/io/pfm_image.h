#pragma once
// Portable Float Map images, the format of Middlebury's ground-truth disparities: a "Pf"
// (grey) or "PF" (colour) line, "width height", a scale whose sign gives the byte order
// (< 0: little-endian), then the float rows bottom to top. Sizes are checked against the
// bytes present before anything is allocated. Plain functions, thread-safe.
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "core/common/result.h"

namespace heed::core {

// CV_32FC1, or CV_32FC3 in OpenCV's BGR order; rows top to bottom (as cv::imread gives them).
Result<cv::Mat> readPfm(const std::string& path);
// The same from the file's bytes; `name` is used in messages.
Result<cv::Mat> decodePfm(std::string_view bytes, const std::string& name);

}  // namespace heed::core
