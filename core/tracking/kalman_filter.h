#pragma once
// Constant-velocity Kalman filter on the floor plane (core/README.md §7): state (x, y, vx, vy) in
// odom, F built from the real time step, process noise Q = q²·dt·I (q² is the variance added
// per second, so the growth of uncertainty does not depend on the frame rate; at dt = 1 s it
// is the papers' Q = q²·I), measurement noise R = r²·I on the position.
// Pure functions on a state and covariance held by the caller; thread-safe.
#include <Eigen/Core>

namespace heed::core {

struct KalmanFilter {
  double q2 = 0.01;  // process noise variance per second (m², m²/s²)
  double r2 = 0.01;  // position measurement variance (m²)

  // x ← F x, P ← F P Fᵀ + q²·dt·I. dt ≤ 0 or non-finite: nothing changes.
  void predict(Eigen::Vector4d& x, Eigen::Matrix4d& P, double dt) const;
  // Correction with a measured position z: K = P Hᵀ (H P Hᵀ + R)⁻¹ (Joseph form for P).
  void update(Eigen::Vector4d& x, Eigen::Matrix4d& P, const Eigen::Vector2d& z) const;
  // Innovation covariance H P Hᵀ + R of a position measurement.
  Eigen::Matrix2d innovation(const Eigen::Matrix4d& P) const;
  // Initial state and covariance of a new track: position from z with variance r², velocity
  // 0 with standard deviation sigma_v (m/s).
  void init(Eigen::Vector4d& x, Eigen::Matrix4d& P, const Eigen::Vector2d& z, double sigma_v) const;
};

}  // namespace heed::core
