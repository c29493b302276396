#pragma once
// PlanViewBuilder (core/README.md §3): projects camera points into the plan-view occupancy map
// O = Σ Z²/(fx·fy) (m², the floor-plane area each pixel covers) and height map H = max z.
// Also keeps, per pixel, the map cell it fell in (or −1) and its height, so that the
// candidate stage can find a candidate's pixels without another projection, and fills
// maps.visible_low (ColumnVisibility, recomputed only when the camera pose changes). Buffers
// are reused. Not thread-safe: one per pipeline.
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/maps/column_visibility.h"
#include "core/maps/plan_view_maps.h"

namespace heed::core {

class PlanViewBuilder {
 public:
  static Result<PlanViewBuilder> create(const PlanViewOptions& options);

  // depth: CV_32FC1 in metres or CV_16UC1 × depth_scale; 0, NaN, inf and depths outside
  // [z_min, z_max] are ignored. camera_to_base: camera optical frame → base_link. The map
  // frame is base_link turned by `yaw` (the PTU pan). Fails when the depth image is empty,
  // of another type or size than the intrinsics, or holds no valid depth at all.
  Status build(const cv::Mat& depth, double depth_scale, const PinholeIntrinsics& intrinsics,
               const Eigen::Isometry3d& camera_to_base, double yaw, PlanViewMaps& maps);

  // The same from 3-D points in the camera optical frame (m); each weighs Z²/(fx·fy).
  Status buildFromPoints(const std::vector<Eigen::Vector3f>& camera_points,
                         const PinholeIntrinsics& intrinsics,
                         const Eigen::Isometry3d& camera_to_base, double yaw, PlanViewMaps& maps);

  // Per pixel of the last build(): linear cell index row·cols + col, or −1 (CV_32SC1).
  const cv::Mat& pixelCells() const { return pixel_cells_; }
  // Per pixel of the last build(): height above the floor (m) of kept pixels (CV_32FC1).
  const cv::Mat& pixelHeights() const { return pixel_heights_; }
  int validDepthPixels() const { return valid_depth_; }
  int projectedPoints() const { return projected_; }
  const PlanViewOptions& options() const { return options_; }

 private:
  explicit PlanViewBuilder(const PlanViewOptions& options) : options_(options) {}
  void reset(PlanViewMaps& maps, double yaw) const;
  PlanViewOptions options_;
  ColumnVisibility visibility_;
  cv::Mat pixel_cells_, pixel_heights_;
  std::vector<float> col_ray_, row_ray_;
  int valid_depth_ = 0, projected_ = 0;
};

}  // namespace heed::core
