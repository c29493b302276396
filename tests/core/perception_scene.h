#pragma once
// Synthetic scenes for the perception tests: boxes, vertical cylinders and spheres of known
// size and colour standing on the floor of base_link, rendered by ray casting into a depth
// image (camera z, m, 0 = nothing) and a BGR image as a camera at a given pose sees them.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"

namespace heed::test {

struct Shape {
  enum Kind { Box, Cylinder, Sphere } kind = Box;
  Eigen::Vector3d lo{0, 0, 0}, hi{0, 0, 0};  // Box: corners (base_link)
  Eigen::Vector3d c{0, 0, 0};                // Cylinder: axis foot; Sphere: centre
  double r = 0, z0 = 0, z1 = 0;              // Cylinder radius and z range; Sphere radius
  cv::Vec3b bgr{128, 128, 128};
};

inline Shape box(double x0, double y0, double z0, double x1, double y1, double z1,
                 cv::Vec3b bgr = {128, 128, 128}) {
  Shape s;
  s.kind = Shape::Box;
  s.lo = {x0, y0, z0};
  s.hi = {x1, y1, z1};
  s.bgr = bgr;
  return s;
}
inline Shape cylinder(double x, double y, double r, double z0, double z1,
                      cv::Vec3b bgr = {128, 128, 128}) {
  Shape s;
  s.kind = Shape::Cylinder;
  s.c = {x, y, 0};
  s.r = r;
  s.z0 = z0;
  s.z1 = z1;
  s.bgr = bgr;
  return s;
}
inline Shape sphere(double x, double y, double z, double r, cv::Vec3b bgr = {128, 128, 128}) {
  Shape s;
  s.kind = Shape::Sphere;
  s.c = {x, y, z};
  s.r = r;
  s.bgr = bgr;
  return s;
}
// A person-like figure: body cylinder to shoulder height, head sphere on top.
inline std::vector<Shape> person(double x, double y, double height, cv::Vec3b shirt) {
  const double head_r = 0.11;
  return {
      cylinder(x, y, 0.2, 0.0, height - 2 * head_r - 0.05, shirt),
      cylinder(x, y, 0.06, height - 2 * head_r - 0.05, height - 2 * head_r + 0.02, {120, 150, 200}),
      sphere(x, y, height - head_r, head_r, {120, 150, 200})};
}

// Distance along the ray o + t·d (t > 0) to the shape, or +inf.
inline double hit(const Shape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double inf = std::numeric_limits<double>::infinity();
  if (s.kind == Shape::Box) {
    double t0 = 0, t1 = inf;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(d[i]) < 1e-12) {
        if (o[i] < s.lo[i] || o[i] > s.hi[i]) return inf;
        continue;
      }
      double a = (s.lo[i] - o[i]) / d[i], b = (s.hi[i] - o[i]) / d[i];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 > t1) return inf;
    }
    return t0 > 0 ? t0 : inf;
  }
  if (s.kind == Shape::Cylinder) {
    const double ox = o.x() - s.c.x(), oy = o.y() - s.c.y();
    const double a = d.x() * d.x() + d.y() * d.y();
    const double b = 2 * (ox * d.x() + oy * d.y());
    const double c = ox * ox + oy * oy - s.r * s.r;
    const double disc = b * b - 4 * a * c;
    if (a < 1e-12 || disc < 0) return inf;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    if (t <= 0) return inf;
    const double z = o.z() + t * d.z();
    if (z >= s.z0 && z <= s.z1) return t;
    // top cap
    if (std::abs(d.z()) > 1e-12) {
      const double tc = (s.z1 - o.z()) / d.z();
      const Eigen::Vector3d p = o + tc * d;
      if (tc > 0 && std::pow(p.x() - s.c.x(), 2) + std::pow(p.y() - s.c.y(), 2) <= s.r * s.r)
        return tc;
    }
    return inf;
  }
  const Eigen::Vector3d oc = o - s.c;
  const double b = oc.dot(d), c = oc.squaredNorm() - s.r * s.r;
  const double disc = b * b - c * d.squaredNorm();
  if (disc < 0) return inf;
  const double t = (-b - std::sqrt(disc)) / d.squaredNorm();
  return t > 0 ? t : inf;
}

// A fixed 3-D texture (2.5 cm cubes of random brightness 0.55–1.0), the same from every
// viewpoint, so that a stereo matcher finds correspondences on the rendered surfaces.
inline double texture(const Eigen::Vector3d& p) {
  const auto q = [](double v) { return static_cast<long long>(std::floor(v * 40.0)); };
  unsigned long long h = static_cast<unsigned long long>(
      q(p.x()) * 73856093LL ^ q(p.y()) * 19349663LL ^ q(p.z()) * 83492791LL);
  h ^= h >> 13;
  h *= 0x5bd1e995ULL;
  h ^= h >> 15;
  return 0.55 + 0.45 * static_cast<double>(h % 1000) / 999.0;
}

// Renders depth (CV_32FC1, camera z in m, 0 = no return) and BGR (background grey 40);
// `textured` modulates each surface's colour by texture().
inline void render(const std::vector<Shape>& shapes, const core::PinholeIntrinsics& k,
                   const Eigen::Isometry3d& camera_to_base, cv::Mat& depth, cv::Mat& bgr,
                   bool textured = false) {
  depth.create(k.height, k.width, CV_32FC1);
  bgr.create(k.height, k.width, CV_8UC3);
  const Eigen::Vector3d o = camera_to_base.translation();
  const Eigen::Matrix3d r = camera_to_base.linear();
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray_cam((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const Eigen::Vector3d d = r * ray_cam;  // t = camera z along this ray
      double best = std::numeric_limits<double>::infinity();
      const Shape* which = nullptr;
      for (const auto& s : shapes) {
        const double t = hit(s, o, d);
        if (t < best) best = t, which = &s;
      }
      depth.at<float>(v, u) = which ? static_cast<float>(best) : 0.0f;
      cv::Vec3b colour(40, 40, 40);
      if (which) {
        colour = which->bgr;
        if (textured) {
          const double t = texture(o + best * d);
          for (int c = 0; c < 3; ++c) colour[c] = cv::saturate_cast<uchar>(colour[c] * t);
        }
      }
      bgr.at<cv::Vec3b>(v, u) = colour;
    }
}

inline core::PinholeIntrinsics intrinsics(int w, int h) {
  const double f = 525.0 * w / 640.0;
  return {f, f, (w - 1) / 2.0, (h - 1) / 2.0, w, h};
}

}  // namespace heed::test
