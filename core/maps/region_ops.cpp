#include "core/maps/region_ops.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace heed::core {

int RegionOps::windowCells(double zeta_r, double cell) {
  const int half = static_cast<int>(std::lround(zeta_r / (2.0 * cell) - 0.5 + 1e-9));
  return 2 * std::max(0, half) + 1;
}

void RegionOps::regionSum(const cv::Mat& src, int k, cv::Mat& dst) {
  CV_Assert(src.type() == CV_32FC1 && k >= 1 && k % 2 == 1);
  cv::integral(src, integral_, CV_64F);  // (rows+1) × (cols+1), no allocation once sized
  dst.create(src.size(), CV_32FC1);
  const int r = k / 2, rows = src.rows, cols = src.cols;
  for (int y = 0; y < rows; ++y) {
    const int y0 = std::max(0, y - r), y1 = std::min(rows, y + r + 1);
    const double* top = integral_.ptr<double>(y0);
    const double* bot = integral_.ptr<double>(y1);
    float* out = dst.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      const int x0 = std::max(0, x - r), x1 = std::min(cols, x + r + 1);
      out[x] = static_cast<float>(bot[x1] - bot[x0] - top[x1] + top[x0]);
    }
  }
}

namespace {
// van Herk / Gil-Werman: running max of width k centred on each element of `in` (n values,
// stride `stride`), written to `out` with the same stride. g = prefix max within blocks of
// k, h = suffix max within blocks; max over [i−r, i+r] = max(h[i−r], g[i+r]). The line is
// padded with −inf so that windows clip at the border. Three comparisons per element.
void runningMax(const float* in, int n, int stride, int k, float* out, std::vector<float>& line,
                std::vector<float>& g, std::vector<float>& h) {
  const int r = k / 2;
  const int padded = ((n + 2 * r + k - 1) / k) * k;
  const float ninf = -std::numeric_limits<float>::infinity();
  line.assign(static_cast<size_t>(padded), ninf);
  g.resize(static_cast<size_t>(padded));
  h.resize(static_cast<size_t>(padded));
  for (int i = 0; i < n; ++i) line[static_cast<size_t>(i + r)] = in[i * stride];
  for (int b = 0; b < padded; b += k) {
    g[b] = line[b];
    for (int i = b + 1; i < b + k; ++i) g[i] = std::max(g[i - 1], line[i]);
    h[b + k - 1] = line[b + k - 1];
    for (int i = b + k - 2; i >= b; --i) h[i] = std::max(h[i + 1], line[i]);
  }
  // Window of padded element j = i + r spans [i, i + 2r] in padded coordinates.
  for (int i = 0; i < n; ++i) out[i * stride] = std::max(h[i], g[i + 2 * r]);
}
}  // namespace

void RegionOps::regionMax(const cv::Mat& src, int k, cv::Mat& dst) {
  CV_Assert(src.type() == CV_32FC1 && k >= 1 && k % 2 == 1);
  tmp_.create(src.size(), CV_32FC1);
  dst.create(src.size(), CV_32FC1);
  if (k == 1) {
    src.copyTo(dst);
    return;
  }
  const int rows = src.rows, cols = src.cols, r = k / 2;
  for (int y = 0; y < rows; ++y)
    runningMax(src.ptr<float>(y), cols, 1, k, tmp_.ptr<float>(y), line_, g_, h_);
  // Vertical pass: the same recurrence with whole rows as the elements, so that memory is
  // read row by row (cache-friendly, vectorisable) rather than down strided columns.
  const int padded = ((rows + 2 * r + k - 1) / k) * k;
  gv_.create(padded, cols, CV_32FC1);
  hv_.create(padded, cols, CV_32FC1);
  ninf_.resize(static_cast<size_t>(cols));
  std::fill(ninf_.begin(), ninf_.end(), -std::numeric_limits<float>::infinity());
  auto srow = [&](int j) -> const float* {
    const int y = j - r;
    return (y >= 0 && y < rows) ? tmp_.ptr<float>(y) : ninf_.data();
  };
  for (int j = 0; j < padded; ++j) {
    const float* s = srow(j);
    float* g = gv_.ptr<float>(j);
    if (j % k == 0) {
      std::copy(s, s + cols, g);
    } else {
      const float* gp = gv_.ptr<float>(j - 1);
      for (int x = 0; x < cols; ++x) g[x] = std::max(gp[x], s[x]);
    }
  }
  for (int j = padded - 1; j >= 0; --j) {
    const float* s = srow(j);
    float* h = hv_.ptr<float>(j);
    if (j % k == k - 1) {
      std::copy(s, s + cols, h);
    } else {
      const float* hn = hv_.ptr<float>(j + 1);
      for (int x = 0; x < cols; ++x) h[x] = std::max(hn[x], s[x]);
    }
  }
  for (int y = 0; y < rows; ++y) {
    const float* h = hv_.ptr<float>(y);
    const float* g = gv_.ptr<float>(y + 2 * r);
    float* out = dst.ptr<float>(y);
    for (int x = 0; x < cols; ++x) out[x] = std::max(h[x], g[x]);
  }
}

}  // namespace heed::core
