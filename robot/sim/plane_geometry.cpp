#include "robot/sim/plane_geometry.h"

#include <cmath>

namespace heed::robot::sim {

bool segmentsIntersect(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d a, Eigen::Vector2d b) {
  auto cross = [](Eigen::Vector2d u, Eigen::Vector2d v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool segmentHitsRect(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d c, Eigen::Vector2d h,
                     double yaw) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  auto toLocal = [&](Eigen::Vector2d w) {
    Eigen::Vector2d d = w - c;
    return Eigen::Vector2d(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y());
  };
  Eigen::Vector2d a = toLocal(p), b = toLocal(q);
  auto inside = [&](Eigen::Vector2d v) {
    return std::abs(v.x()) < h.x() && std::abs(v.y()) < h.y();
  };
  if (inside(a) || inside(b)) return true;
  const Eigen::Vector2d corners[4] = {
      {-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  for (int i = 0; i < 4; ++i)
    if (segmentsIntersect(a, b, corners[i], corners[(i + 1) % 4])) return true;
  return false;
}

}  // namespace heed::robot::sim
