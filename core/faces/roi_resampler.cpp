#include "core/faces/roi_resampler.h"

#include <algorithm>
#include <cmath>

namespace heed::core {

namespace {
void clearKeeping(std::vector<int>& a, std::vector<int>& b, std::vector<float>& c, int n) {
  // clear() keeps the capacity; reserving ahead avoids the doubling steps on the first call.
  a.clear();
  b.clear();
  c.clear();
  const std::size_t taps = static_cast<std::size_t>(n) * 6 + 8;
  if (a.capacity() < static_cast<std::size_t>(n) + 1)
    a.reserve(static_cast<std::size_t>(n) * 5 / 4 + 2);
  if (b.capacity() < taps) b.reserve(taps * 5 / 4);
  if (c.capacity() < taps) c.reserve(taps * 5 / 4);
}
}  // namespace

RoiResampler::RoiResampler(int reserve_side) {
  const int n = std::max(reserve_side, 1);
  for (Taps* t : {&x_, &y_}) clearKeeping(t->first, t->index, t->weight, n);
  row_.resize(static_cast<std::size_t>(n));
}

cv::Size RoiResampler::scaledSize(cv::Size src, double factor) {
  return {std::max(1, cv::saturate_cast<int>(src.width * factor)),
          std::max(1, cv::saturate_cast<int>(src.height * factor))};
}

// cv::resize INTER_LINEAR: source position (i + 0.5) / factor − 0.5, two taps, clamped at
// the borders.
void RoiResampler::linearTaps(int src, int dst, double factor, Taps& t) {
  clearKeeping(t.first, t.index, t.weight, dst);
  const double inv = 1.0 / factor;
  for (int i = 0; i < dst; ++i) {
    double f = (i + 0.5) * inv - 0.5;
    int s = static_cast<int>(std::floor(f));
    f -= s;
    if (s < 0) {
      s = 0;
      f = 0;
    }
    if (s >= src - 1) {
      s = src - 1;
      f = 0;
    }
    t.first.push_back(static_cast<int>(t.index.size()));
    t.index.push_back(s);
    t.weight.push_back(static_cast<float>(1.0 - f));
    if (f > 0) {
      t.index.push_back(s + 1);
      t.weight.push_back(static_cast<float>(f));
    }
  }
  t.first.push_back(static_cast<int>(t.index.size()));
}

// cv::resize INTER_AREA when shrinking: output pixel i averages the source interval
// [i / factor, (i + 1) / factor), each source pixel weighted by its overlap.
void RoiResampler::areaTaps(int src, int dst, double factor, Taps& t) {
  clearKeeping(t.first, t.index, t.weight, dst);
  const double scale = 1.0 / factor;  // source pixels per output pixel
  for (int i = 0; i < dst; ++i) {
    const double f1 = i * scale, f2 = f1 + scale;
    const double cell = std::min(scale, src - f1);
    int s1 = static_cast<int>(std::ceil(f1)), s2 = static_cast<int>(std::floor(f2));
    s2 = std::min(s2, src - 1);
    s1 = std::min(s1, s2);
    t.first.push_back(static_cast<int>(t.index.size()));
    if (s1 - f1 > 1e-3) {
      t.index.push_back(s1 - 1);
      t.weight.push_back(static_cast<float>((s1 - f1) / cell));
    }
    for (int s = s1; s < s2; ++s) {
      t.index.push_back(s);
      t.weight.push_back(static_cast<float>(1.0 / cell));
    }
    if (f2 - s2 > 1e-3) {
      t.index.push_back(s2);
      t.weight.push_back(static_cast<float>(std::min(std::min(f2 - s2, 1.0), cell) / cell));
    }
  }
  t.first.push_back(static_cast<int>(t.index.size()));
}

void RoiResampler::resize(const cv::Mat& src, cv::Mat& dst, double factor) {
  CV_Assert(src.type() == CV_8UC1 && dst.type() == CV_8UC1 && factor > 0 &&
            dst.size() == scaledSize(src.size(), factor));
  if (factor >= 1.0) {
    linearTaps(src.cols, dst.cols, factor, x_);
    linearTaps(src.rows, dst.rows, factor, y_);
  } else {
    areaTaps(src.cols, dst.cols, factor, x_);
    areaTaps(src.rows, dst.rows, factor, y_);
  }
  if (row_.size() < static_cast<std::size_t>(dst.cols)) row_.resize(dst.cols + dst.cols / 4);
  float* acc = row_.data();
  for (int y = 0; y < dst.rows; ++y) {
    std::fill(acc, acc + dst.cols, 0.0f);
    for (int ky = y_.first[y]; ky < y_.first[y + 1]; ++ky) {
      const uchar* s = src.ptr<uchar>(y_.index[ky]);
      const float wy = y_.weight[ky];
      for (int x = 0; x < dst.cols; ++x) {
        float h = 0;
        for (int kx = x_.first[x]; kx < x_.first[x + 1]; ++kx) h += x_.weight[kx] * s[x_.index[kx]];
        acc[x] += wy * h;
      }
    }
    uchar* d = dst.ptr<uchar>(y);
    for (int x = 0; x < dst.cols; ++x) d[x] = cv::saturate_cast<uchar>(acc[x]);
  }
}

}  // namespace heed::core
