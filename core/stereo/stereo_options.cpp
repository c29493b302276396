#include "core/stereo/stereo_options.h"

#include <string>

namespace heed::core {

Status StereoOptions::validate() const {
  if (num_disparities <= 0 || num_disparities % 16 != 0)
    return makeError("stereo: num_disparities must be a positive multiple of 16 (got " +
                     std::to_string(num_disparities) + ")");
  if (min_disparity < -1024 || min_disparity > 1024)
    return makeError("stereo: min_disparity must be in [-1024, 1024] (got " +
                     std::to_string(min_disparity) + ")");
  if (block_size < 1 || block_size > 31 || block_size % 2 == 0)
    return makeError("stereo: block_size must be odd and in [1, 31] (got " +
                     std::to_string(block_size) + ")");
  if (p1 < 0 || p2 < 0) return makeError("stereo: p1 and p2 must be >= 0 (0 = automatic)");
  if (p1 > 0 && p2 > 0 && p2 <= p1)
    return makeError("stereo: p2 must be greater than p1 (got p1=" + std::to_string(p1) +
                     ", p2=" + std::to_string(p2) + ")");
  if (pre_filter_cap < 1 || pre_filter_cap > 63)
    return makeError("stereo: pre_filter_cap must be in [1, 63] (got " +
                     std::to_string(pre_filter_cap) + ")");
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100)
    return makeError("stereo: uniqueness_ratio must be a percentage in [0, 100] (got " +
                     std::to_string(uniqueness_ratio) + ")");
  if (speckle_window_size < 0 || speckle_range < 0)
    return makeError("stereo: speckle_window_size and speckle_range must be >= 0");
  if (pad_left < -1 || pad_left > 1024)
    return makeError("stereo: pad_left must be -1 (automatic) or in [0, 1024] columns (got " +
                     std::to_string(pad_left) + ")");
  return {};
}

}  // namespace heed::core
