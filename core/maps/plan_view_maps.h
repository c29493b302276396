#pragma once
// Plan-view occupancy and height maps (core/README.md §3) and the likelihood map (§4) on a floor
// grid. The grid lives in a "map frame": base_link rotated about z by the PTU pan, so the camera's
// field of view always falls inside it when the PTU pans. Cell (row, col) has its centre at
// map-frame x = x_min + (row + 0.5)·δ, y = y_max − (col + 0.5)·δ (row = forward, col = right).
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/common/result.h"

namespace heed::core {

struct PlanViewGeometry {
  double cell = 0.03;                // δ (m)
  double x_min = 0.0, x_max = 6.0;   // forward extent (m, map frame)
  double y_min = -3.0, y_max = 3.0;  // lateral extent (m, map frame)
  double yaw = 0.0;                  // map frame yaw in base_link (rad) = PTU pan
  int rows() const;
  int cols() const;
  Eigen::Vector2d cellCentre(double row, double col) const;  // base_link (m)
  bool toCell(const Eigen::Vector2d& base, int& row, int& col) const;
};

struct PlanViewOptions {
  PlanViewGeometry grid;
  double h_min = 0.5, h_max = 2.3;  // heights kept (m)
  double z_min = 0.3, z_max = 8.0;  // valid camera depth (m)
  Status validate() const;
};

// O: Σ Z²/(fx·fy) per cell (m²); H: max height per cell, h_min if empty. CV_32FC1, rows×cols.
struct PlanViewMaps {
  PlanViewGeometry grid;
  cv::Mat occupancy;
  cv::Mat height;
  cv::Mat likelihood;
  // Per cell: the lowest height (m) of the vertical column above the cell centre that the
  // camera sees (inside the image, depth within [z_min, z_max]), clipped to [h_min, h_max];
  // h_max where the camera sees none of it. CV_32FC1, rows×cols; empty when unknown (maps
  // built from points without an image size). A camera tilted up at a near person sees only
  // the column above visible_low: the likelihood uses it to expect less occupancy there.
  cv::Mat visible_low;
  double h_min = 0.5;  // m, the height band's floor (PlanViewOptions::h_min) the maps hold
};

}  // namespace heed::core
