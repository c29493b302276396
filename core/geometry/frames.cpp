#include "core/geometry/frames.h"

#include <cmath>
#include <numbers>
#include <string>

namespace heed::core {

namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
std::string deg(double rad) { return std::to_string(rad * kRadToDeg) + " deg"; }

// Optical frame (x right, y down, z forward) → body frame (x forward, y left, z up).
Eigen::Matrix3d opticalToBody() {
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;
}
}  // namespace

Status PtuLimits::check(const PtuAngles& a) const {
  if (!std::isfinite(a.pan) || !std::isfinite(a.tilt))
    return makeError("PTU angles must be finite");
  if (a.pan < pan_min || a.pan > pan_max)
    return makeError("PTU pan " + deg(a.pan) + " is outside its limits [" + deg(pan_min) + ", " +
                     deg(pan_max) + "]");
  if (a.tilt < tilt_min || a.tilt > tilt_max)
    return makeError("PTU tilt " + deg(a.tilt) + " is outside its limits [" + deg(tilt_min) + ", " +
                     deg(tilt_max) + "]");
  return {};
}

Status CameraMount::validate() const {
  for (double v : {height, forward_offset, lateral_offset, camera_forward, camera_up})
    if (!std::isfinite(v)) return makeError("camera mount: all offsets must be finite");
  if (height <= 0 || height > 5.0)
    return makeError("camera mount: height must be in (0, 5] m (got " + std::to_string(height) +
                     ")");
  return {};
}

Eigen::Isometry3d cameraToBase(const CameraMount& mount, const PtuAngles& ptu) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(mount.forward_offset, mount.lateral_offset, mount.height));
  t.rotate(Eigen::AngleAxisd(ptu.pan, Eigen::Vector3d::UnitZ()));
  // Tilt up (positive) turns the forward axis towards +z: a negative rotation about +y.
  t.rotate(Eigen::AngleAxisd(-ptu.tilt, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(mount.camera_forward, 0, mount.camera_up));
  t.rotate(opticalToBody());
  return t;
}

Eigen::Isometry3d baseToOdom(const Pose2D& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(pose.x, pose.y, 0));
  t.rotate(Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Vector2d baseToOdom2D(const Pose2D& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()};
}

Eigen::Vector2d odomToBase2D(const Pose2D& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double dx = p.x() - pose.x, dy = p.y() - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// The plane's sign convention varies between tools (PCL writes it with the normal pointing
// down in the optical frame); "up" is taken as the side of the plane the camera is on, so
// either sign gives the same pose.
Eigen::Isometry3d cameraToBaseFromGroundPlane(const Eigen::Vector4d& plane) {
  Eigen::Vector3d n = plane.head<3>();
  const double norm = n.norm();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (!(norm > 0) || !std::isfinite(norm)) return t;
  n /= norm;
  const double d = plane[3] / norm;
  const Eigen::Vector3d up = d < 0 ? Eigen::Vector3d(-n) : n;
  const double height = std::abs(d);
  Eigen::Vector3d fwd = Eigen::Vector3d::UnitZ() - up * up.z();
  if (fwd.norm() < 1e-9)
    fwd = -Eigen::Vector3d::UnitY() - up * (-up.y());  // straight down: image top
  fwd.normalize();
  const Eigen::Vector3d left = up.cross(fwd);
  Eigen::Matrix3d r;  // rows: base axes in camera coordinates
  r.row(0) = fwd.transpose();
  r.row(1) = left.transpose();
  r.row(2) = up.transpose();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(0, 0, height);
  return t;
}

}  // namespace heed::core
