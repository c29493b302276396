#include "core/tracking/kalman_filter.h"

#include <cmath>

#include <Eigen/LU>

namespace heed::core {

void KalmanFilter::predict(Eigen::Vector4d& x, Eigen::Matrix4d& P, double dt) const {
  if (!(dt > 0) || !std::isfinite(dt)) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = dt;
  F(1, 3) = dt;
  x = F * x;
  P = F * P * F.transpose();
  P.diagonal().array() += q2 * dt;
}

Eigen::Matrix2d KalmanFilter::innovation(const Eigen::Matrix4d& P) const {
  Eigen::Matrix2d S = P.topLeftCorner<2, 2>();
  S(0, 0) += r2;
  S(1, 1) += r2;
  return S;
}

void KalmanFilter::update(Eigen::Vector4d& x, Eigen::Matrix4d& P, const Eigen::Vector2d& z) const {
  const Eigen::Matrix2d S = innovation(P);
  const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
  const Eigen::Vector2d y = z - x.head<2>();
  x += K * y;
  // Joseph form keeps P symmetric positive definite.
  Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
  IKH.leftCols<2>() -= K;
  P = IKH * P * IKH.transpose() + r2 * K * K.transpose();
  P = 0.5 * (P + P.transpose());
}

void KalmanFilter::init(Eigen::Vector4d& x, Eigen::Matrix4d& P, const Eigen::Vector2d& z,
                        double sigma_v) const {
  x << z.x(), z.y(), 0.0, 0.0;
  P.setZero();
  P(0, 0) = P(1, 1) = r2;
  P(2, 2) = P(3, 3) = sigma_v * sigma_v;
}

}  // namespace heed::core
