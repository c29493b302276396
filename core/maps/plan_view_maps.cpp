#include "core/maps/plan_view_maps.h"

#include <cmath>
#include <string>

namespace heed::core {

int PlanViewGeometry::rows() const {
  return cell > 0 ? static_cast<int>(std::lround((x_max - x_min) / cell)) : 0;
}

int PlanViewGeometry::cols() const {
  return cell > 0 ? static_cast<int>(std::lround((y_max - y_min) / cell)) : 0;
}

Eigen::Vector2d PlanViewGeometry::cellCentre(double row, double col) const {
  const double mx = x_min + (row + 0.5) * cell;
  const double my = y_max - (col + 0.5) * cell;
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * mx - s * my, s * mx + c * my};
}

bool PlanViewGeometry::toCell(const Eigen::Vector2d& base, int& row, int& col) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double mx = c * base.x() + s * base.y();
  const double my = -s * base.x() + c * base.y();
  const double fr = std::floor((mx - x_min) / cell);
  const double fc = std::floor((y_max - my) / cell);
  if (!(fr >= 0 && fr < rows() && fc >= 0 && fc < cols())) return false;
  row = static_cast<int>(fr);
  col = static_cast<int>(fc);
  return true;
}

Status PlanViewOptions::validate() const {
  const auto& g = grid;
  if (!std::isfinite(g.cell) || g.cell < 0.005 || g.cell > 0.5)
    return makeError("plan view: cell size must be in [0.005, 0.5] m (got " +
                     std::to_string(g.cell) + ")");
  for (double v : {g.x_min, g.x_max, g.y_min, g.y_max, g.yaw})
    if (!std::isfinite(v)) return makeError("plan view: the map extent must be finite");
  if (g.x_max <= g.x_min || g.y_max <= g.y_min)
    return makeError("plan view: the map extent is empty (need x_min < x_max, y_min < y_max)");
  if (static_cast<double>(g.rows()) * g.cols() > 16.0e6)
    return makeError(
        "plan view: the map has more than 16 million cells; enlarge the cell or "
        "shrink the extent");
  if (g.rows() < 1 || g.cols() < 1)
    return makeError("plan view: the map extent is smaller than one cell");
  if (!std::isfinite(h_min) || !std::isfinite(h_max) || h_min >= h_max)
    return makeError("plan view: need h_min < h_max (got " + std::to_string(h_min) + ", " +
                     std::to_string(h_max) + ")");
  if (!std::isfinite(z_min) || !std::isfinite(z_max) || z_min < 0 || z_min >= z_max)
    return makeError("plan view: need 0 <= z_min < z_max (got " + std::to_string(z_min) + ", " +
                     std::to_string(z_max) + ")");
  return {};
}

}  // namespace heed::core
