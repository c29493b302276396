#include "core/candidates/background_height_map.h"

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/maps/mat_fill.h"

namespace heed::core {

namespace {
constexpr float kUnseenHeight = -std::numeric_limits<float>::infinity();

}  // namespace

Result<BackgroundHeightMap> BackgroundHeightMap::create(const BackgroundOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  BackgroundHeightMap m(options);
  const int n = options.cellsPerSide();
  m.hmax_.create(n, n, CV_32FC1);
  m.threshold_.create(n, n, CV_32FC1);
  const int b = m.blockCells(), nb = (n + b - 1) / b;
  m.block_seen_.create(nb, nb, CV_16UC1);
  m.block_frame_.create(nb, nb, CV_32SC1);
  m.clear();
  return m;
}

void BackgroundHeightMap::clear() {
  fillMat(hmax_, kUnseenHeight);
  fillMat(block_seen_, static_cast<unsigned short>(0));
  fillMat(block_frame_, -1);
  frames_ = 0;
  ready_ = false;
}

bool BackgroundHeightMap::toCell(const Eigen::Vector2d& odom, int& row, int& col) const {
  const double inv = 1.0 / options_.cell;
  const double c = std::floor((odom.x() - origin_.x()) * inv);
  const double r = std::floor((odom.y() - origin_.y()) * inv);
  if (!(c >= 0 && r >= 0 && c < hmax_.cols && r < hmax_.rows)) return false;
  row = static_cast<int>(r);
  col = static_cast<int>(c);
  return true;
}

template <typename F>
void BackgroundHeightMap::forEachPoint(const DepthImage& d, const PinholeIntrinsics& k,
                                       const Eigen::Isometry3d& camera_to_base, const Pose2D& pose,
                                       F&& f) const {
  // camera → odom in one affine map; a pixel's ray is ((u − cx)/fx, (v − cy)/fy, 1).
  const Eigen::Isometry3d cam_to_odom = baseToOdom(pose) * camera_to_base;
  const Eigen::Matrix3d r = cam_to_odom.linear();
  const Eigen::Vector3d t = cam_to_odom.translation();
  const Eigen::Vector3d col0 = r.col(0) / k.fx, col1 = r.col(1) / k.fy;
  const Eigen::Vector3d base = r.col(2) - col0 * k.cx - col1 * k.cy;  // ray of pixel (0, 0)
  const double h_min = options_.h_min, h_max = options_.h_max;
  for (int v = 0; v < d.depth.rows; ++v) {
    const Eigen::Vector3d row_ray = base + col1 * v;
    for (int u = 0; u < d.depth.cols; ++u) {
      const float z = d.metresAt(v, u);
      if (!d.valid(z)) continue;
      const Eigen::Vector3d p = t + z * (row_ray + col0 * u);
      if (p.z() < h_min || p.z() > h_max) continue;
      f(u, v, p);
    }
  }
}

void BackgroundHeightMap::add(const DepthImage& d, const PinholeIntrinsics& k,
                              const Eigen::Isometry3d& camera_to_base, const Pose2D& pose) {
  if (frames_ == 0) {
    const double half = 0.5 * hmax_.cols * options_.cell;
    origin_ = Eigen::Vector2d(pose.x - half, pose.y - half);
  }
  ready_ = false;
  forEachPoint(d, k, camera_to_base, pose, [&](int, int, const Eigen::Vector3d& p) {
    int row, col;
    if (!toCell(p.head<2>(), row, col)) return;
    float& h = hmax_.ptr<float>(row)[col];
    h = std::max(h, static_cast<float>(p.z()));
    const int b = blockCells();
    int& last = block_frame_.ptr<int>(row / b)[col / b];
    if (last != frames_) {
      last = frames_;
      ++block_seen_.ptr<unsigned short>(row / b)[col / b];
    }
  });
  ++frames_;
}

void BackgroundHeightMap::finish() {
  const int r = static_cast<int>(std::lround(options_.tolerance / options_.cell));
  if (r > 0)
    cv::dilate(hmax_, threshold_, cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1}),
               cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(kUnseenHeight));
  else
    hmax_.copyTo(threshold_);
  threshold_ += cv::Scalar(options_.margin);
  // Cells of blocks that held points in too few registration frames are free: stereo
  // mismatches put points anywhere along a ray now and then, a surface puts them in the same
  // place frame after frame.
  const int b = blockCells();
  const double need = options_.persistence * frames_;
  for (int r2 = 0; r2 < threshold_.rows; ++r2) {
    float* t = threshold_.ptr<float>(r2);
    const unsigned short* seen = block_seen_.ptr<unsigned short>(r2 / b);
    for (int c = 0; c < threshold_.cols; ++c)
      if (seen[c / b] < need) t[c] = kUnseenHeight;
  }
  // −inf stays −inf: unseen cells are foreground
  ready_ = true;
}

int BackgroundHeightMap::foreground(const DepthImage& d, const PinholeIntrinsics& k,
                                    const Eigen::Isometry3d& camera_to_base, const Pose2D& pose,
                                    const cv::Mat& pixel_cells, cv::Mat& fg_cells) const {
  fg_cells.create(pixel_cells.size(), CV_32SC1);
  fillMat(fg_cells, -1);
  if (!ready_) return 0;
  // A kept pixel (a cell in pixel_cells) is foreground when its point stands above the
  // threshold; pixels outside [h_min, h_max] of the background (none of forEachPoint's)
  // never are.
  int n = 0;
  forEachPoint(d, k, camera_to_base, pose, [&](int u, int v, const Eigen::Vector3d& p) {
    const int cell = pixel_cells.ptr<int>(v)[u];
    if (cell < 0) return;
    int row, col;
    if (toCell(p.head<2>(), row, col) && p.z() <= threshold_.ptr<float>(row)[col]) return;
    fg_cells.ptr<int>(v)[u] = cell;
    ++n;
  });
  return n;
}

}  // namespace heed::core
