#include "robot/sim/texture.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace heed::robot::sim {

core::Result<Texture> Texture::load(const std::string& path) {
  cv::Mat im = cv::imread(path, cv::IMREAD_COLOR);
  if (im.empty())
    return core::makeError("cannot read image '" + path + "' (missing or not an image)");
  return fromImage(im);
}

Texture Texture::fromImage(const cv::Mat& bgr) {
  Texture t;
  cv::Mat f;
  bgr.convertTo(f, CV_32FC3, 1.0 / 255.0);
  t.levels_.push_back(f);
  while (t.levels_.back().cols > 2 && t.levels_.back().rows > 2) {
    cv::Mat d;
    cv::resize(
        t.levels_.back(), d,
        cv::Size(std::max(1, t.levels_.back().cols / 2), std::max(1, t.levels_.back().rows / 2)), 0,
        0, cv::INTER_AREA);
    t.levels_.push_back(d);
  }
  const bool p2w = (f.cols & (f.cols - 1)) == 0, p2h = (f.rows & (f.rows - 1)) == 0;
  t.pow2_ = p2w && p2h;
  const cv::Scalar m = cv::mean(f);
  t.mean_grey_ = static_cast<float>(std::max(0.05, (m[0] + m[1] + m[2]) / 3.0));
  return t;
}

void Texture::sample(float u, float v, float texels_per_pixel, float out[3], bool wrap) const {
  // floor(log2): the sharper of the two nearest levels (cheap; used for walls, floors, cloth).
  int li = 0;
  if (texels_per_pixel >= 2.f)
    li = std::min(std::ilogb(texels_per_pixel), static_cast<int>(levels_.size()) - 1);
  sampleLevel(li, u, v, out, wrap);
}

void Texture::sampleBox(float u, float v, float texels_per_pixel, float out[3], bool wrap) const {
  const float half = 0.5f * texels_per_pixel;
  int li = 0;
  if (half >= 2.f) li = std::min(std::ilogb(half), static_cast<int>(levels_.size()) - 1);
  const float q = 0.25f * texels_per_pixel;
  out[0] = out[1] = out[2] = 0;
  for (float du : {-q, q})
    for (float dv : {-q, q}) {
      float o[3];
      sampleLevel(li, u + du, v + dv, o, wrap);
      for (int c = 0; c < 3; ++c) out[c] += 0.25f * o[c];
    }
}

void Texture::sampleLevel(int li, float u, float v, float out[3], bool wrap) const {
  const cv::Mat& m = levels_[li];
  const float s = 1.0f / static_cast<float>(1 << li);
  const float x = u * s - 0.5f, y = v * s - 0.5f;
  const int w = m.cols, h = m.rows;
  const float fxf = std::floor(x), fyf = std::floor(y);
  int x0 = static_cast<int>(fxf), y0 = static_cast<int>(fyf);
  const float fx = x - fxf, fy = y - fyf;
  int x1, y1;
  if (wrap) {
    if (pow2_) {
      x0 &= w - 1;
      y0 &= h - 1;
    } else {
      x0 = ((x0 % w) + w) % w;
      y0 = ((y0 % h) + h) % h;
    }
    x1 = x0 + 1 == w ? 0 : x0 + 1;
    y1 = y0 + 1 == h ? 0 : y0 + 1;
  } else {
    x1 = std::clamp(x0 + 1, 0, w - 1);
    y1 = std::clamp(y0 + 1, 0, h - 1);
    x0 = std::clamp(x0, 0, w - 1);
    y0 = std::clamp(y0, 0, h - 1);
  }
  const float* r0 = m.ptr<float>(y0);
  const float* r1 = m.ptr<float>(y1);
  const float* a0 = r0 + x0 * 3;
  const float* a1 = r0 + x1 * 3;
  const float* b0 = r1 + x0 * 3;
  const float* b1 = r1 + x1 * 3;
  for (int c = 0; c < 3; ++c) {
    const float a = a0[c] + (a1[c] - a0[c]) * fx;
    const float b = b0[c] + (b1[c] - b0[c]) * fx;
    out[c] = a + (b - a) * fy;
  }
}

}  // namespace heed::robot::sim
