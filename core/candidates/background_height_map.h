#pragma once
// BackgroundHeightMap (core/README.md §4b): the fuzzy paper's H_max — per floor cell of the
// odom frame, the highest point seen in [h_min, h_max] over a registration phase. Kept in
// odom, so the robot may move and the PTU turn after registration: each point is looked up
// where it stands in the room. Cells never seen are unknown (everything above them is
// foreground). Buffers are allocated once. Not thread-safe: one per pipeline.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/candidates/background_options.h"
#include "core/common/depth_image.h"
#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"

namespace heed::core {

class BackgroundHeightMap {
 public:
  static Result<BackgroundHeightMap> create(const BackgroundOptions& options);

  // Forgets the background; the next add() centres the map on the robot.
  void clear();
  // Registers one frame's points, seen from `camera_to_base` with the robot at `pose`.
  void add(const DepthImage& d, const PinholeIntrinsics& k, const Eigen::Isometry3d& camera_to_base,
           const Pose2D& pose);
  // Ends registration: builds the map foreground() compares with (H_max raised to the
  // highest value within `tolerance`, plus `margin`).
  void finish();
  int frames() const { return frames_; }
  bool ready() const { return ready_; }

  // `fg_cells` := `pixel_cells` (PlanViewBuilder's per-pixel cell, −1 for none) with −1 also
  // where the pixel's point is background: no higher than the background near it (all −1
  // before ready()).
  // Returns the number of foreground pixels.
  int foreground(const DepthImage& d, const PinholeIntrinsics& k,
                 const Eigen::Isometry3d& camera_to_base, const Pose2D& pose,
                 const cv::Mat& pixel_cells, cv::Mat& fg_cells) const;

  // H_max (CV_32FC1, −inf where never seen); row = odom y, col = odom x, from origin().
  const cv::Mat& heights() const { return hmax_; }
  Eigen::Vector2d origin() const { return origin_; }  // odom x, y of cell (0, 0)'s corner
  const BackgroundOptions& options() const { return options_; }
  // The cell of an odom point, false outside the map.
  bool toCell(const Eigen::Vector2d& odom, int& row, int& col) const;

 private:
  explicit BackgroundHeightMap(const BackgroundOptions& o) : options_(o) {}
  // Calls f(u, v, point in odom (x, y, z)) for each valid depth pixel with z in [h_min, h_max].
  template <typename F>
  void forEachPoint(const DepthImage& d, const PinholeIntrinsics& k,
                    const Eigen::Isometry3d& camera_to_base, const Pose2D& pose, F&& f) const;
  BackgroundOptions options_;
  cv::Mat hmax_;       // H_max
  cv::Mat threshold_;  // H_max dilated by tolerance, + margin (valid once ready)
  // Per block of blockCells()² cells: the registration frames that put a point in it, and
  // the last frame that did.
  cv::Mat block_seen_, block_frame_;
  int blockCells() const {
    return std::max(1, static_cast<int>(std::lround(2 * options_.tolerance / options_.cell)));
  }
  Eigen::Vector2d origin_{0, 0};
  int frames_ = 0;
  bool ready_ = false;
};

}  // namespace heed::core
