#pragma once
// RoiResampler: scales an 8-bit single-channel image by a factor, as cv::resize does with
// INTER_LINEAR (factor > 1) or INTER_AREA (factor < 1) — the same sample positions and area
// weights, computed in float, so pixels may differ from OpenCV's fixed-point result by one
// grey level — but into caller-owned memory: its tap tables and row buffer grow to the
// largest image seen and are reused, so after warm-up a call allocates nothing (cv::resize
// allocates its coefficient tables on every call). Used to upscale / shrink head ROIs
// before the face cascade (core/README.md §5).
// Threading: not thread-safe (one per FaceVerifier scratch).
#include <vector>

#include <opencv2/core.hpp>

namespace heed::core {

class RoiResampler {
 public:
  // Prepares the tables for outputs up to reserve_side px wide and high (allocates once).
  explicit RoiResampler(int reserve_side = 640);
  // Output size for a factor, as cv::resize derives it (rounded, at least 1 px).
  static cv::Size scaledSize(cv::Size src, double factor);
  // dst must already be scaledSize(src.size(), factor) and CV_8UC1 (a view is fine); src is
  // CV_8UC1. factor > 0.
  void resize(const cv::Mat& src, cv::Mat& dst, double factor);

 private:
  struct Taps {  // per output index i: weights weight[first[i] .. first[i+1]) of src index[]
    std::vector<int> first, index;
    std::vector<float> weight;
  };
  static void linearTaps(int src, int dst, double factor, Taps& t);
  static void areaTaps(int src, int dst, double factor, Taps& t);
  Taps x_, y_;
  std::vector<float> row_;
};

}  // namespace heed::core
