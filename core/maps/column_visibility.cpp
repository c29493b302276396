#include "core/maps/column_visibility.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace heed::core {

namespace {
// One constraint α(x, y) + β·z ≥ 0 on the height z of a point of the column at map (x, y),
// α linear in x and y: α = a0 + ax·x + ay·y.
struct Constraint {
  double a0, ax, ay, beta;
};

// The six constraints of a point being seen: depth within [z_min, z_max] and projection
// inside the image (pixel centres 0 … width−1, 0 … height−1). With p = Rᵀ(P − C) the point
// in the camera frame, P = (x, y, z): p = q + x·ex + y·ey + z·ez where q = −RᵀC and
// ex, ey, ez are the rows of Rᵀ applied to the unit axes, so each constraint w·p + w0 ≥ 0 is
// linear in x, y, z.
std::array<Constraint, 6> constraints(const PlanViewOptions& o, const PinholeIntrinsics& k,
                                      const Eigen::Isometry3d& cam) {
  const Eigen::Matrix3d rt = cam.linear().transpose();
  const Eigen::Vector3d q = -rt * cam.translation();
  const Eigen::Vector3d ex = rt.col(0), ey = rt.col(1), ez = rt.col(2);
  const double z_min = std::max(o.z_min, 1e-3);
  // w·p + w0 ≥ 0 for each constraint, p = (px, py, pz).
  const std::array<std::array<double, 4>, 6> w = {{
      {0, 0, 1, -z_min},                     // pz ≥ z_min
      {0, 0, -1, o.z_max},                   // pz ≤ z_max
      {0, k.fy, k.cy, 0},                    // v ≥ 0
      {0, -k.fy, (k.height - 1) - k.cy, 0},  // v ≤ height − 1
      {k.fx, 0, k.cx, 0},                    // u ≥ 0
      {-k.fx, 0, (k.width - 1) - k.cx, 0},   // u ≤ width − 1
  }};
  std::array<Constraint, 6> c{};
  for (size_t i = 0; i < w.size(); ++i) {
    const Eigen::Vector3d wv(w[i][0], w[i][1], w[i][2]);
    c[i] = {wv.dot(q) + w[i][3], wv.dot(ex), wv.dot(ey), wv.dot(ez)};
  }
  return c;
}

// Visible z range [lo, hi] of the column at (x, y) within [lo, hi]; false if empty.
bool range(const std::array<Constraint, 6>& cs, double x, double y, double& lo, double& hi) {
  for (const Constraint& c : cs) {
    const double a = c.a0 + c.ax * x + c.ay * y;
    if (std::abs(c.beta) < 1e-12) {
      if (a < 0) return false;
      continue;
    }
    const double z = -a / c.beta;
    if (c.beta > 0)
      lo = std::max(lo, z);
    else
      hi = std::min(hi, z);
  }
  return lo <= hi;
}
}  // namespace

bool ColumnVisibility::visibleRange(const PlanViewOptions& o, const PinholeIntrinsics& k,
                                    const Eigen::Isometry3d& cam, double x, double y, double& low,
                                    double& high) {
  low = o.h_min, high = o.h_max;
  return range(constraints(o, k, cam), x, y, low, high);
}

bool ColumnVisibility::update(const PlanViewOptions& o, const PlanViewGeometry& g,
                              const PinholeIntrinsics& k, const Eigen::Isometry3d& cam,
                              cv::Mat& low) {
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0 && k.fy > 0)) {
    low.release();
    valid_ = false;
    return false;
  }
  const bool same = valid_ && pose_ == cam.matrix() && k_.fx == k.fx && k_.fy == k.fy &&
                    k_.cx == k.cx && k_.cy == k.cy && k_.width == k.width &&
                    k_.height == k.height && grid_.cell == g.cell && grid_.x_min == g.x_min &&
                    grid_.x_max == g.x_max && grid_.y_min == g.y_min && grid_.y_max == g.y_max &&
                    h_min_ == o.h_min && h_max_ == o.h_max && z_min_ == o.z_min &&
                    z_max_ == o.z_max;
  if (!same) {
    const auto cs = constraints(o, k, cam);
    const int rows = g.rows(), cols = g.cols();
    low_.create(rows, cols, CV_32FC1);
    for (int r = 0; r < rows; ++r) {
      const double x = g.x_min + (r + 0.5) * g.cell;
      float* l = low_.ptr<float>(r);
      for (int c = 0; c < cols; ++c) {
        const double y = g.y_max - (c + 0.5) * g.cell;
        double lo = o.h_min, hi = o.h_max;
        l[c] = static_cast<float>(range(cs, x, y, lo, hi) ? lo : o.h_max);
      }
    }
    pose_ = cam.matrix();
    k_ = k;
    grid_ = g;
    h_min_ = o.h_min, h_max_ = o.h_max, z_min_ = o.z_min, z_max_ = o.z_max;
    valid_ = true;
  }
  low_.copyTo(low);
  return true;
}

}  // namespace heed::core
