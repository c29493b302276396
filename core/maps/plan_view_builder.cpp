#include "core/maps/plan_view_builder.h"

#include <cmath>
#include <string>

#include "core/maps/mat_fill.h"

namespace heed::core {

namespace {
std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// One point into the maps; returns the linear cell index or −1.
struct Projector {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  double x_min, y_max, inv_cell, h_min, h_max, weight_scale;
  int rows, cols;
  float* occ;
  float* hgt;

  int add(const Eigen::Vector3d& p_cam, float& height) const {
    const Eigen::Vector3d p = r * p_cam + t;
    if (!(p.z() >= h_min && p.z() <= h_max)) return -1;
    const double fr = std::floor((p.x() - x_min) * inv_cell);
    const double fc = std::floor((y_max - p.y()) * inv_cell);
    if (!(fr >= 0 && fr < rows && fc >= 0 && fc < cols)) return -1;
    const int idx = static_cast<int>(fr) * cols + static_cast<int>(fc);
    occ[idx] += static_cast<float>(p_cam.z() * p_cam.z() * weight_scale);
    height = static_cast<float>(p.z());
    if (height > hgt[idx]) hgt[idx] = height;
    return idx;
  }
};

Eigen::Isometry3d cameraToMap(const Eigen::Isometry3d& camera_to_base, double yaw) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ())) * camera_to_base;
}

Projector makeProjector(const PlanViewOptions& o, const PinholeIntrinsics& k,
                        const Eigen::Isometry3d& to_map, PlanViewMaps& maps) {
  Projector p;
  p.r = to_map.linear();
  p.t = to_map.translation();
  p.x_min = o.grid.x_min;
  p.y_max = o.grid.y_max;
  p.inv_cell = 1.0 / o.grid.cell;
  p.h_min = o.h_min;
  p.h_max = o.h_max;
  p.weight_scale = 1.0 / (k.fx * k.fy);
  p.rows = maps.grid.rows();
  p.cols = maps.grid.cols();
  p.occ = maps.occupancy.ptr<float>();
  p.hgt = maps.height.ptr<float>();
  return p;
}
}  // namespace

Result<PlanViewBuilder> PlanViewBuilder::create(const PlanViewOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  return PlanViewBuilder(options);
}

void PlanViewBuilder::reset(PlanViewMaps& maps, double yaw) const {
  maps.grid = options_.grid;
  maps.grid.yaw = yaw;
  maps.h_min = options_.h_min;
  const int rows = maps.grid.rows(), cols = maps.grid.cols();
  maps.occupancy.create(rows, cols, CV_32FC1);
  maps.height.create(rows, cols, CV_32FC1);
  fillMat(maps.occupancy, 0.0f);
  fillMat(maps.height, static_cast<float>(options_.h_min));
}

Status PlanViewBuilder::build(const cv::Mat& depth, double depth_scale, const PinholeIntrinsics& k,
                              const Eigen::Isometry3d& camera_to_base, double yaw,
                              PlanViewMaps& maps) {
  if (auto s = k.validate(); !s) return s;
  if (depth.empty()) return makeError("plan view: the depth image is empty");
  if (depth.type() != CV_32FC1 && depth.type() != CV_16UC1)
    return makeError(
        "plan view: the depth image must be CV_32FC1 (m) or CV_16UC1 (depth units), "
        "got type " +
        std::to_string(depth.type()));
  if (depth.cols != k.width || depth.rows != k.height)
    return makeError("plan view: the depth image is " + sizeText(depth.cols, depth.rows) +
                     " but the camera intrinsics are for " + sizeText(k.width, k.height));
  if (depth.type() == CV_16UC1 && !(depth_scale > 0 && std::isfinite(depth_scale)))
    return makeError("plan view: depth_scale must be > 0 for a 16-bit depth image");
  if (!std::isfinite(yaw)) return makeError("plan view: the map yaw must be finite");

  reset(maps, yaw);
  const Eigen::Isometry3d to_map = cameraToMap(camera_to_base, yaw);
  visibility_.update(options_, maps.grid, k, to_map, maps.visible_low);
  const Projector proj = makeProjector(options_, k, to_map, maps);
  pixel_cells_.create(depth.size(), CV_32SC1);
  pixel_heights_.create(depth.size(), CV_32FC1);
  col_ray_.resize(static_cast<size_t>(depth.cols));
  for (int u = 0; u < depth.cols; ++u) col_ray_[u] = static_cast<float>((u - k.cx) / k.fx);

  const bool is16 = depth.type() == CV_16UC1;
  const double z_min = options_.z_min, z_max = options_.z_max;
  int valid = 0, projected = 0;
  for (int v = 0; v < depth.rows; ++v) {
    const double b = (v - k.cy) / k.fy;
    int* cells = pixel_cells_.ptr<int>(v);
    float* heights = pixel_heights_.ptr<float>(v);
    const float* zf = is16 ? nullptr : depth.ptr<float>(v);
    const unsigned short* zu = is16 ? depth.ptr<unsigned short>(v) : nullptr;
    for (int u = 0; u < depth.cols; ++u) {
      const double z = is16 ? zu[u] * depth_scale : static_cast<double>(zf[u]);
      cells[u] = -1;
      if (!(z >= z_min && z <= z_max)) continue;  // also rejects NaN and ±inf
      ++valid;
      const int idx = proj.add(Eigen::Vector3d(col_ray_[u] * z, b * z, z), heights[u]);
      cells[u] = idx;
      if (idx >= 0) ++projected;
    }
  }
  valid_depth_ = valid;
  projected_ = projected;
  if (valid == 0)
    return makeError(
        "plan view: the depth image has no valid depth (every pixel is 0, NaN, "
        "inf or outside [" +
        std::to_string(z_min) + ", " + std::to_string(z_max) + "] m)");
  return {};
}

Status PlanViewBuilder::buildFromPoints(const std::vector<Eigen::Vector3f>& pts,
                                        const PinholeIntrinsics& k,
                                        const Eigen::Isometry3d& camera_to_base, double yaw,
                                        PlanViewMaps& maps) {
  if (!(k.fx > 0 && k.fy > 0)) return makeError("plan view: fx and fy must be > 0");
  if (!std::isfinite(yaw)) return makeError("plan view: the map yaw must be finite");
  reset(maps, yaw);
  const Eigen::Isometry3d to_map = cameraToMap(camera_to_base, yaw);
  visibility_.update(options_, maps.grid, k, to_map, maps.visible_low);
  const Projector proj = makeProjector(options_, k, to_map, maps);
  int valid = 0, projected = 0;
  for (const auto& p : pts) {
    const double z = p.z();
    if (!(z >= options_.z_min && z <= options_.z_max) || !std::isfinite(p.x()) ||
        !std::isfinite(p.y()))
      continue;
    ++valid;
    float h = 0;
    if (proj.add(p.cast<double>(), h) >= 0) ++projected;
  }
  pixel_cells_.release();
  pixel_heights_.release();
  valid_depth_ = valid;
  projected_ = projected;
  return {};
}

}  // namespace heed::core
