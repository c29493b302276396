#include "core/candidates/candidate_describer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/maps/mat_fill.h"

namespace heed::core {

cv::Rect CandidateDescriber::headRoi(const Eigen::Vector2d& base, double top,
                                     const PinholeIntrinsics& k,
                                     const Eigen::Isometry3d& camera_to_base) const {
  const Eigen::Vector3d cam = camera_to_base.translation();
  Eigen::Vector2d dir = base - cam.head<2>();
  if (dir.norm() < 1e-6) return {};
  dir.normalize();
  const Eigen::Vector2d perp(-dir.y(), dir.x());
  const Eigen::Isometry3d to_cam = camera_to_base.inverse();
  const double hw = 0.5 * options_.head_box_width;
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (double side : {-hw, hw})
    for (double z : {top, top - options_.head_box_height}) {
      const Eigen::Vector2d xy = base + side * perp;
      const Eigen::Vector3d p = to_cam * Eigen::Vector3d(xy.x(), xy.y(), z);
      if (p.z() < 0.05) return {};  // behind or at the camera
      const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  const double cu = 0.5 * (u0 + u1), cv_ = 0.5 * (v0 + v1);
  const double w = (u1 - u0) * options_.head_roi_scale, h = (v1 - v0) * options_.head_roi_scale;
  const double x0 = std::max(0.0, cu - 0.5 * w), y0 = std::max(0.0, cv_ - 0.5 * h);
  const double x1 = std::min<double>(k.width, cu + 0.5 * w);
  const double y1 = std::min<double>(k.height, cv_ + 0.5 * h);
  if (x1 - x0 < 1 || y1 - y0 < 1) return {};
  const int ix0 = static_cast<int>(std::floor(x0)), iy0 = static_cast<int>(std::floor(y0));
  return {ix0, iy0, static_cast<int>(std::ceil(x1)) - ix0, static_cast<int>(std::ceil(y1)) - iy0};
}

bool CandidateDescriber::headColumns(int i, int width, double fraction, PixelStats& s) const {
  // The head is the dense run of columns at the top: starting from the column holding the
  // most head points, extend left and right while columns hold at least `fraction` of that
  // count, and at least one point (gaps of up to kGap columns bridged). Stray points
  // (stereo mismatches on a textureless wall, flying pixels at depth edges) sit in sparse
  // columns and do not widen it. Fills hu0, hu1, hz (summed depth) and hn of `s`.
  constexpr int kGap = 2;
  const int* cnt = col_count_.data() + static_cast<size_t>(i) * width;
  const float* dep = col_depth_.data() + static_cast<size_t>(i) * width;
  const int peak = static_cast<int>(std::max_element(cnt, cnt + width) - cnt);
  if (cnt[peak] <= 0) return false;
  const int need = std::max(1, static_cast<int>(std::ceil(fraction * cnt[peak])));
  auto extend = [&](int step) {
    int last = peak;
    for (int u = peak + step, gap = 0; u >= 0 && u < width; u += step) {
      if (cnt[u] >= need)
        last = u, gap = 0;
      else if (++gap > kGap)
        break;
    }
    return last;
  };
  s.hu0 = extend(-1);
  s.hu1 = extend(+1);
  s.hz = 0;
  s.hn = 0;
  for (int u = s.hu0; u <= s.hu1; ++u) s.hz += dep[u], s.hn += cnt[u];
  return s.hn > 0;
}

// The head's width from its run of columns (headColumns), and whether it is head-sized. A
// sparse head — black hair, on which stereo matches little, so that one column at the
// silhouette holds most of the head band's points — gives a dense run a few columns wide
// (0.01–0.09 m at 3 m): a run under head_width_min is measured again over the columns holding
// any head point (gaps bridged as before). Stray points beside a head still sit beyond the
// bridged gaps, and a run wider than head_width_max still fails.
void CandidateDescriber::measureHead(int i, int width, const PinholeIntrinsics& k, PixelStats& s,
                                     PersonCandidate& cand) const {
  auto measure = [&](double fraction) {
    if (!headColumns(i, width, fraction, s)) return false;
    cand.head_width = (s.hu1 - s.hu0 + 1) * (s.hz / s.hn) / k.fx;
    cand.head_rect = cv::Rect(s.hu0, s.hv0, s.hu1 - s.hu0 + 1, s.hv1 - s.hv0 + 1);
    return true;
  };
  if (!measure(options_.head_column_fraction)) return;
  if (cand.head_width < options_.head_width_min && options_.sparse_head_fallback) measure(0);
  cand.head_sized =
      cand.head_width >= options_.head_width_min && cand.head_width <= options_.head_width_max;
}

// Labels each pixel with its candidate and gathers per candidate its box and head points.
// Head points: in the top head_band of the candidate and, on the floor, within head_reach
// of the cell of its height maximum (a head is at most head_width_max wide around it). Per
// candidate, how many head points each image column holds and their summed depth.
void CandidateDescriber::gatherPixels(const CandidateRegions& regions, const cv::Mat& depth,
                                      double depth_scale, const cv::Mat& pixel_cells,
                                      const cv::Mat& pixel_heights,
                                      const std::vector<PersonCandidate>& cands) {
  const int n = static_cast<int>(cands.size());
  const int big = std::numeric_limits<int>::max();
  stats_.assign(static_cast<size_t>(n), PixelStats{big, big, -1, -1, big, -1, big, -1, 0, 0.0});
  pixel_label_.create(pixel_cells.size(), CV_8UC1);
  fillMat(pixel_label_, static_cast<unsigned char>(255));
  const short* lab = regions.cell_label.ptr<short>();
  const bool is16 = depth.type() == CV_16UC1;
  const int width = pixel_cells.cols, map_cols = regions.cell_label.cols;
  const int reach = static_cast<int>(std::ceil(options_.head_reach / regions.cell));
  // Sized once for max_candidates, so that a frame with more candidates than any before
  // does not allocate.
  const size_t bins = static_cast<size_t>(options_.max_candidates) * width;
  if (col_count_.capacity() < bins) col_count_.reserve(bins), col_depth_.reserve(bins);
  col_count_.assign(static_cast<size_t>(n) * width, 0);
  col_depth_.assign(static_cast<size_t>(n) * width, 0.0f);
  for (int v = 0; v < pixel_cells.rows; ++v) {
    const int* cells = pixel_cells.ptr<int>(v);
    const float* hts = pixel_heights.ptr<float>(v);
    unsigned char* pl = pixel_label_.ptr<unsigned char>(v);
    for (int u = 0; u < width; ++u) {
      if (cells[u] < 0) continue;
      const int c = lab[cells[u]];
      if (c < 0 || c >= n) continue;
      pl[u] = static_cast<unsigned char>(c);
      PixelStats& s = stats_[static_cast<size_t>(c)];
      s.u0 = std::min(s.u0, u), s.u1 = std::max(s.u1, u);
      s.v0 = std::min(s.v0, v), s.v1 = std::max(s.v1, v);
      // Above HR lie only points of cells cut off by the band (LikelihoodOptions::max_height):
      // a wall's smear over the head, not the head.
      const double hr = cands[static_cast<size_t>(c)].height_region;
      if (hts[u] < hr - options_.head_band || hts[u] > hr + 1e-3) continue;
      const cv::Point t = regions.top_cell[static_cast<size_t>(c)];
      const int row = cells[u] / map_cols, col = cells[u] - row * map_cols;
      if (std::abs(row - t.y) > reach || std::abs(col - t.x) > reach) continue;
      const size_t b = static_cast<size_t>(c) * width + u;
      ++col_count_[b];
      col_depth_[b] += static_cast<float>(is16 ? depth.at<unsigned short>(v, u) * depth_scale
                                               : depth.at<float>(v, u));
      s.hv0 = std::min(s.hv0, v), s.hv1 = std::max(s.hv1, v);
      ++s.hn;
    }
  }
}

void CandidateDescriber::describe(const CandidateRegions& regions, const cv::Mat& bgr,
                                  const cv::Mat& depth, double depth_scale,
                                  const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                                  const PinholeIntrinsics& k,
                                  const Eigen::Isometry3d& camera_to_base,
                                  std::vector<PersonCandidate>& cands) {
  const int n = static_cast<int>(cands.size());
  if (n == 0 || pixel_cells.empty() || regions.cell_label.empty()) return;
  gatherPixels(regions, depth, depth_scale, pixel_cells, pixel_heights, cands);
  const int width = pixel_cells.cols;
  const bool colour = !bgr.empty() && bgr.type() == CV_8UC3 && bgr.size() == pixel_cells.size();
  if (colour) mask_.create(pixel_cells.size(), CV_8UC1);
  for (int i = 0; i < n; ++i) {
    PersonCandidate& cand = cands[static_cast<size_t>(i)];
    PixelStats& s = stats_[static_cast<size_t>(i)];
    cand.head_roi = headRoi(cand.base, cand.height_region, k, camera_to_base);
    if (s.u1 < 0) continue;  // no pixel (built from points)
    cand.bbox = cv::Rect(s.u0, s.v0, s.u1 - s.u0 + 1, s.v1 - s.v0 + 1);
    if (s.hn > 0) measureHead(i, width, k, s, cand);
    if (colour) {
      cv::Mat m = mask_(cand.bbox);
      cv::compare(pixel_label_(cand.bbox), cv::Scalar(i), m, cv::CMP_EQ);
      computeColorModel(bgr(cand.bbox), m, options_.color, cand.color);
    }
  }
}

}  // namespace heed::core
