// Constant-velocity Kalman filter (core/README.md §7): predict and update checked by hand with a
// non-unit time step.
#include <QtTest>

#include "core/tracking/kalman_filter.h"
#include "core/tracking/track.h"

using namespace heed::core;

class TestKalman : public QObject {
  Q_OBJECT

 private slots:
  void predict_halfSecond_matchesHandComputation() {
    KalmanFilter kf;  // q² = r² = 0.01
    Eigen::Vector4d x(1.0, 2.0, 0.4, -0.2);
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    kf.predict(x, P, 0.5);
    QVERIFY(x.isApprox(Eigen::Vector4d(1.2, 1.9, 0.4, -0.2)));
    // P = F Fᵀ + q²·dt·I: 1 + dt² + 0.005 on position, 1.005 on velocity, dt off-diagonal.
    QCOMPARE(P(0, 0), 1.255);
    QCOMPARE(P(1, 1), 1.255);
    QCOMPARE(P(2, 2), 1.005);
    QCOMPARE(P(0, 2), 0.5);
    QCOMPARE(P(2, 0), 0.5);
    QCOMPARE(P(0, 1), 0.0);
  }

  void update_afterPredict_matchesHandComputation() {
    KalmanFilter kf;
    Eigen::Vector4d x(1.0, 2.0, 0.4, -0.2);
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    kf.predict(x, P, 0.5);
    kf.update(x, P, Eigen::Vector2d(1.0, 2.0));
    // Innovation variance s = 1.255 + 0.01; gains k_p = 1.255/s, k_v = 0.5/s.
    const double s = 1.265, kp = 1.255 / s, kv = 0.5 / s;
    QVERIFY(std::abs(x(0) - (1.2 + kp * (1.0 - 1.2))) < 1e-12);
    QVERIFY(std::abs(x(1) - (1.9 + kp * (2.0 - 1.9))) < 1e-12);
    QVERIFY(std::abs(x(2) - (0.4 + kv * (1.0 - 1.2))) < 1e-12);
    QVERIFY(std::abs(x(3) - (-0.2 + kv * (2.0 - 1.9))) < 1e-12);
    QVERIFY(std::abs(x(0) - 1.001581027667984) < 1e-12);    // typed out
    QVERIFY(std::abs(P(0, 0) - 1.255 * 0.01 / s) < 1e-12);  // = r²·P/(P + r²)
    QVERIFY(std::abs(P(2, 2) - (1.005 - 0.25 / s)) < 1e-12);
    QVERIFY(std::abs(P(0, 2) - 0.5 * 0.01 / s) < 1e-12);
    QVERIFY((P - P.transpose()).norm() < 1e-15);
  }

  void predict_zeroOrBadDt_changesNothing() {
    KalmanFilter kf;
    Eigen::Vector4d x(1, 2, 3, 4);
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    kf.predict(x, P, 0.0);
    kf.predict(x, P, -1.0);
    kf.predict(x, P, std::nan(""));
    QVERIFY(x == Eigen::Vector4d(1, 2, 3, 4));
    QVERIFY(P == Eigen::Matrix4d::Identity());
  }

  void constantVelocity_converges() {
    KalmanFilter kf;
    Eigen::Vector4d x;
    Eigen::Matrix4d P;
    kf.init(x, P, Eigen::Vector2d(0, 0), 0.5);
    for (int k = 1; k <= 50; ++k) {
      kf.predict(x, P, 0.1);
      kf.update(x, P, Eigen::Vector2d(0.1 * k, -0.05 * k));  // 1 m/s, −0.5 m/s
    }
    QVERIFY(std::abs(x(2) - 1.0) < 0.05);
    QVERIFY(std::abs(x(3) + 0.5) < 0.05);
    Track t;
    t.P = P;
    QVERIFY(t.sigma() < 0.1);
    QVERIFY(std::abs(t.sigma() - std::sqrt(std::max(P(0, 0), P(1, 1)))) < 1e-6);
  }
};

QTEST_APPLESS_MAIN(TestKalman)
#include "tst_kalman.moc"
