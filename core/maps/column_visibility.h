#pragma once
// ColumnVisibility: for every plan-view cell, the lowest height at which the camera sees the
// vertical column standing on the cell centre (PlanViewMaps::visible_low). A camera tilted up
// at a person 1 m away sees them only from ~0.9 m up; the likelihood map uses this to expect
// the occupancy of the visible part of a person rather than of the whole (LikelihoodOptions::
// visibility_correction). Each constraint (in front of the camera within [z_min, z_max],
// inside the image's rows and columns) is linear in the height once multiplied by the
// camera depth, so each cell costs a few operations: O(cells), recomputed only when the
// camera pose in the map frame, the intrinsics or the grid change. Not thread-safe.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/maps/plan_view_maps.h"

namespace heed::core {

class ColumnVisibility {
 public:
  // camera_to_map: camera optical frame → map frame (base_link turned by the grid's yaw).
  // Fills `low` (CV_32FC1, grid rows × cols) with the lowest visible height of each cell's
  // column in [h_min, h_max], h_max where none of it is visible. Returns false (and leaves
  // `low` empty) when the intrinsics have no image size.
  bool update(const PlanViewOptions& options, const PlanViewGeometry& grid,
              const PinholeIntrinsics& k, const Eigen::Isometry3d& camera_to_map, cv::Mat& low);

  // The visible height range [low, high] ⊆ [h_min, h_max] of one column at map-frame (x, y);
  // false if none of it is visible.
  static bool visibleRange(const PlanViewOptions& options, const PinholeIntrinsics& k,
                           const Eigen::Isometry3d& camera_to_map, double x, double y, double& low,
                           double& high);

 private:
  cv::Mat low_;
  Eigen::Matrix4d pose_ = Eigen::Matrix4d::Zero();
  PinholeIntrinsics k_;
  PlanViewGeometry grid_;
  double h_min_ = 0, h_max_ = 0, z_min_ = 0, z_max_ = 0;
  bool valid_ = false;
};

}  // namespace heed::core
