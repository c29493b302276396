#pragma once
// fillMat: sets every element of a continuous single-channel cv::Mat without allocating
// (cv::Mat::setTo builds a temporary for its scalar on every call).
#include <algorithm>

#include <opencv2/core.hpp>

namespace heed::core {

template <typename T>
inline void fillMat(cv::Mat& m, T value) {
  CV_Assert(m.isContinuous() && m.elemSize() == sizeof(T));
  std::fill(m.ptr<T>(), m.ptr<T>() + m.total(), value);
}

}  // namespace heed::core
