#include "core/candidates/background_candidate_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/reuse.h"
#include "core/maps/mat_fill.h"

namespace heed::core {

Result<BackgroundCandidateDetector> BackgroundCandidateDetector::create(
    const BackgroundOptions& background, const CandidateOptions& candidates) {
  if (auto s = candidates.validate(); !s) return s.error();
  auto b = BackgroundHeightMap::create(background);
  if (!b) return b.error();
  return BackgroundCandidateDetector(std::move(*b), candidates);
}

// O and H of the foreground pixels on the plan-view grid (as PlanViewBuilder weighs them).
void BackgroundCandidateDetector::accumulate(const BackgroundFrame& f,
                                             const PlanViewGeometry& grid) {
  const int rows = grid.rows(), cols = grid.cols();
  occ_.create(rows, cols, CV_32FC1);
  fillMat(occ_, 0.0f);
  hgt_.create(rows, cols, CV_32FC1);
  fillMat(hgt_, static_cast<float>(options().h_min));
  const double inv_f2 = 1.0 / (f.intrinsics.fx * f.intrinsics.fy);
  float* o = occ_.ptr<float>();
  float* h = hgt_.ptr<float>();
  for (int v = 0; v < fg_cells_.rows; ++v) {
    const int* c = fg_cells_.ptr<int>(v);
    const float* ph = f.pixel_heights.ptr<float>(v);
    for (int u = 0; u < fg_cells_.cols; ++u) {
      if (c[u] < 0) continue;
      const double z = f.depth.metresAt(v, u);
      o[c[u]] += static_cast<float>(z * z * inv_f2);
      h[c[u]] = std::max(h[c[u]], ph[u]);
    }
  }
}

// Area, top and O-weighted centre of each connected object (label 1 … count − 1).
void BackgroundCandidateDetector::measureObjects(int count) {
  objects_.assign(static_cast<std::size_t>(std::max(count, 1)), Object{});
  for (int r = 0; r < labels_.rows; ++r) {
    const int* l = labels_.ptr<int>(r);
    const float* o = occ_.ptr<float>(r);
    const float* h = hgt_.ptr<float>(r);
    for (int c = 0; c < labels_.cols; ++c) {
      if (l[c] <= 0 || o[c] <= 0) continue;
      Object& ob = objects_[static_cast<std::size_t>(l[c])];
      ob.area += o[c];
      ob.row += o[c] * r;
      ob.col += o[c] * c;
      if (h[c] > ob.height) {
        ob.height = h[c];
        ob.top = cv::Point(c, r);
      }
    }
  }
  for (Object& ob : objects_)
    if (ob.area > 0) {
      ob.row /= ob.area;
      ob.col /= ob.area;
    }
}

// The head is measured around the object's highest solid head peak (head_peaks.h), as the
// likelihood source does, where it has one; else around its highest cell.
void BackgroundCandidateDetector::placeHeads() {
  if (!candidates_.separate_heads) return;
  heads_.find(hgt_, occ_, regions_.cell, candidates_);
  for (const cv::Point& h : heads_.heads()) {  // highest first
    const int l = labels_.at<int>(h.y, h.x);
    if (l <= 0) continue;
    Object& ob = objects_[static_cast<std::size_t>(l)];
    if (ob.head) continue;
    ob.head = true;
    ob.top = h;
  }
}

void BackgroundCandidateDetector::detect(const BackgroundFrame& f, PlanViewMaps& maps,
                                         const Eigen::Vector2d& camera_xy,
                                         std::vector<PersonCandidate>& out) {
  const PlanViewGeometry& grid = maps.grid;
  regions_.cell = grid.cell;
  regions_.cell_label.create(grid.rows(), grid.cols(), CV_16SC1);
  fillMat(regions_.cell_label, static_cast<short>(-1));
  regions_.top_cell.clear();
  maps.likelihood.create(grid.rows(), grid.cols(), CV_32FC1);
  fillMat(maps.likelihood, 0.0f);
  kept_.clear();
  if (!background_.ready()) {
    background_.add(f.depth, f.intrinsics, f.camera_to_base, f.pose);
    if (background_.frames() >= options().registration_frames) background_.finish();
    fg_cells_.create(f.pixel_cells.size(), CV_32SC1);
    fillMat(fg_cells_, -1);
    resizeReusing(out, 0, spare_);
    return;
  }
  background_.foreground(f.depth, f.intrinsics, f.camera_to_base, f.pose, f.pixel_cells, fg_cells_);
  accumulate(f, grid);
  cv::compare(occ_, 0.0, mask_, cv::CMP_GT);
  const int r = static_cast<int>(std::lround(options().closing / grid.cell));
  if (r > 0) {
    if (kernel_.rows != 2 * r + 1)
      kernel_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1});
    cv::morphologyEx(mask_, closed_, cv::MORPH_CLOSE, kernel_);
  } else {
    mask_.copyTo(closed_);
  }
  measureObjects(cv::connectedComponents(closed_, labels_, 8, CV_32S));
  placeHeads();
  keepObjects(maps, camera_xy, out);
}

// The objects large and tall enough, largest first, become candidates.
void BackgroundCandidateDetector::keepObjects(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
                                              std::vector<PersonCandidate>& out) {
  for (int i = 1; i < static_cast<int>(objects_.size()); ++i) {
    const Object& ob = objects_[static_cast<std::size_t>(i)];
    if (ob.area >= options().min_area && ob.height >= options().min_height) kept_.push_back(i);
  }
  std::sort(kept_.begin(), kept_.end(),
            [&](int a, int b) { return objects_[a].area > objects_[b].area; });
  if (static_cast<int>(kept_.size()) > candidates_.max_candidates)
    kept_.resize(static_cast<std::size_t>(candidates_.max_candidates));
  resizeReusing(out, kept_.size(), spare_);
  // Object label → candidate index, to paint the regions the describer reads.
  std::vector<short>& index = label_index_;
  if (regions_.top_cell.capacity() < kept_.size()) regions_.top_cell.reserve(2 * kept_.size() + 8);
  index.assign(objects_.size(), -1);
  for (std::size_t n = 0; n < kept_.size(); ++n) {
    const Object& ob = objects_[static_cast<std::size_t>(kept_[n])];
    index[static_cast<std::size_t>(kept_[n])] = static_cast<short>(n);
    regions_.top_cell.push_back(ob.top);
    PersonCandidate& c = out[n];
    std::vector<float> bins = std::move(c.color.bins);  // its buffer is kept
    c = PersonCandidate{};
    c.color.bins = std::move(bins);
    c.color.bins.assign(c.color.bins.size(), 0.0f);
    c.base = maps.grid.cellCentre(ob.row, ob.col);
    const Eigen::Vector2d ray = c.base - camera_xy;
    if (candidates_.surface_offset > 0 && ray.norm() > 1e-6)
      c.base += candidates_.surface_offset * ray.normalized();
    c.odom = c.base;
    c.occupancy_region = ob.area;
    c.height_region = ob.height;
    c.likelihood = 1.0;
    c.distance = (c.base - camera_xy).norm();
  }
  for (int r = 0; r < labels_.rows; ++r) {
    const int* l = labels_.ptr<int>(r);
    short* out_label = regions_.cell_label.ptr<short>(r);
    float* lik = maps.likelihood.ptr<float>(r);
    for (int c = 0; c < labels_.cols; ++c) {
      if (l[c] <= 0 || index[static_cast<std::size_t>(l[c])] < 0) continue;
      out_label[c] = index[static_cast<std::size_t>(l[c])];
      lik[c] = 1.0f;
    }
  }
}

}  // namespace heed::core
