// Bad input to PerceptionPipeline: each bad frame or options struct is refused with a message
// a user can act on, nothing crashes, the tracks are untouched, and the next good frame works.
#include <QtTest>

#include <cmath>
#include <functional>
#include <limits>

#include "core/geometry/frames.h"
#include "core/pipeline/perception_pipeline.h"
#include "perception_scene.h"
#include "support/resources.h"

using namespace heed::core;
using Mutator = std::function<void(SensorFrame&)>;
Q_DECLARE_METATYPE(Mutator)

namespace {
PerceptionOptions quickOptions() {
  PerceptionOptions o;
  o.interest_file = heed::test::interestFll();
  o.verify_faces = false;
  o.tracker.require_face = false;
  return o;
}

SensorFrame goodRgbd(double stamp) {
  SensorFrame f;
  f.kind = FrameKind::Rgbd;
  f.stamp = stamp;
  f.rgbd.intrinsics = heed::test::intrinsics(320, 240);
  CameraMount m;
  heed::test::render(heed::test::person(2.5, 0.2, 1.75, {40, 40, 200}), f.rgbd.intrinsics,
                     cameraToBase(m, {}), f.depth, f.color);
  return f;
}

SensorFrame goodStereo(double stamp) {
  SensorFrame f;
  f.kind = FrameKind::Stereo;
  f.stamp = stamp;
  f.stereo.left = heed::test::intrinsics(320, 240);
  f.stereo.baseline = 0.12;
  CameraMount m;
  const Eigen::Isometry3d left = cameraToBase(m, {});
  auto scene = heed::test::person(2.5, 0.2, 1.75, {40, 40, 200});
  scene.push_back(heed::test::box(7.0, -8, 0, 7.2, 8, 4, {150, 140, 130}));
  cv::Mat d;
  heed::test::render(scene, f.stereo.left, left, d, f.left, true);
  heed::test::render(scene, f.stereo.left, left * Eigen::Translation3d(0.12, 0, 0), d, f.right,
                     true);
  return f;
}
}  // namespace

class TestPipelineBadInput : public QObject {
  Q_OBJECT
 private slots:
  void badFrame_isRefusedWithReason_nextGoodFrameWorks_data() {
    QTest::addColumn<bool>("stereo");
    QTest::addColumn<Mutator>("spoil");
    QTest::addColumn<QString>("message");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    QTest::newRow("empty colour") << false << Mutator([](SensorFrame& f) { f.color = cv::Mat(); })
                                  << "colour image is empty";
    QTest::newRow("empty depth") << false << Mutator([](SensorFrame& f) { f.depth = cv::Mat(); })
                                 << "depth image is empty";
    QTest::newRow("mismatched sizes") << false << Mutator([](SensorFrame& f) {
      f.depth = cv::Mat(120, 160, CV_32FC1, cv::Scalar(2));
    }) << "differ in size";
    QTest::newRow("wrong depth type")
        << false << Mutator([](SensorFrame& f) { f.depth.convertTo(f.depth, CV_8UC1); })
        << "must be CV_16UC1";
    QTest::newRow("wrong colour type")
        << false << Mutator([](SensorFrame& f) { f.color.convertTo(f.color, CV_32FC3); })
        << "8-bit BGR";
    QTest::newRow("intrinsics for another size")
        << false << Mutator([](SensorFrame& f) { f.rgbd.intrinsics.width = 640; })
        << "intrinsics are for 640x240";
    QTest::newRow("all depth invalid")
        << false << Mutator([](SensorFrame& f) { f.depth.setTo(0); }) << "no valid depth";
    QTest::newRow("all depth NaN/inf") << false << Mutator([nan, inf](SensorFrame& f) {
      f.depth.setTo(nan);
      f.depth.rowRange(0, 100).setTo(inf);
    }) << "no valid depth";
    QTest::newRow("PTU pan beyond its limit")
        << false << Mutator([](SensorFrame& f) { f.ptu.pan = 3.0; }) << "PTU pan 171";
    QTest::newRow("PTU tilt beyond its limit")
        << false << Mutator([](SensorFrame& f) { f.ptu.tilt = -1.0; }) << "PTU tilt -57";
    QTest::newRow("NaN timestamp")
        << false << Mutator([nan](SensorFrame& f) { f.stamp = nan; }) << "timestamp";
    QTest::newRow("NaN pose") << false << Mutator([nan](SensorFrame& f) { f.odom_pose.x = nan; })
                              << "robot pose";
    QTest::newRow("bad depth scale")
        << false << Mutator([](SensorFrame& f) { f.rgbd.depth_scale = 0; }) << "depth_scale";
    QTest::newRow("stereo empty left")
        << true << Mutator([](SensorFrame& f) { f.left = cv::Mat(); })
        << "left stereo image is empty";
    QTest::newRow("stereo mismatched") << true << Mutator([](SensorFrame& f) {
      f.right = cv::Mat(200, 320, CV_8UC3, cv::Scalar(1));
    }) << "differ in size";
    QTest::newRow("stereo wrong type")
        << true << Mutator([](SensorFrame& f) { f.left.convertTo(f.left, CV_16UC3); })
        << "8-bit grey or BGR";
    QTest::newRow("stereo grey and colour") << true << Mutator([](SensorFrame& f) {
      f.right = cv::Mat(240, 320, CV_8UC1, cv::Scalar(1));
    }) << "differ in type";
    QTest::newRow("stereo no baseline")
        << true << Mutator([](SensorFrame& f) { f.stereo.baseline = 0; }) << "baseline";
  }
  void badFrame_isRefusedWithReason_nextGoodFrameWorks() {
    QFETCH(bool, stereo);
    QFETCH(Mutator, spoil);
    QFETCH(QString, message);
    auto p = PerceptionPipeline::create(quickOptions());
    QVERIFY(p.ok());
    // A track exists before the bad frame and survives it untouched.
    auto first = p->process(goodRgbd(0.0));
    QVERIFY(first.ok());
    QCOMPARE(p->tracks().size(), size_t(1));
    const Eigen::Vector4d before = p->tracks()[0].x;

    SensorFrame bad = stereo ? goodStereo(0.1) : goodRgbd(0.1);
    spoil(bad);
    auto r = p->process(bad);
    QVERIFY(!r.ok());
    QVERIFY2(QString::fromStdString(r.message()).contains(message), r.message().c_str());
    PerceptionResult reused;
    QVERIFY(!p->process(bad, reused).ok());
    QCOMPARE(p->tracks().size(), size_t(1));
    QCOMPARE(p->tracks()[0].x, before);

    auto next = p->process(goodRgbd(0.2));
    QVERIFY2(next.ok(), next.ok() ? "" : next.message().c_str());
    QCOMPARE(next->candidates.size(), size_t(1));
    QCOMPARE(next->tracks.size(), size_t(1));
    QCOMPARE(next->tracks[0].id, first->tracks[0].id);
    if (stereo) QVERIFY(p->process(goodStereo(0.3)).ok());
  }

  void invalidOptions_namesTheField_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("message");
    QTest::newRow("stereo") << 0 << "options.stereo: stereo: num_disparities";
    QTest::newRow("plan view") << 1 << "options.plan_view: plan view: cell size";
    QTest::newRow("likelihood") << 2 << "options.candidates: candidates: likelihood: sigma_o";
    QTest::newRow("theta") << 3 << "options.candidates: candidates: theta_min";
    QTest::newRow("mount") << 4 << "options.mount: camera mount: height";
    QTest::newRow("ptu limits") << 5 << "options.ptu_limits";
    QTest::newRow("tracker") << 6 << "options.tracker";
    QTest::newRow("interest file") << 7 << "interest:";
    QTest::newRow("cascade") << 8 << "face verification:";
    QTest::newRow("colour bins") << 9 << "options.candidates";
    QTest::newRow("attention") << 10 << "options.attention";
  }
  void invalidOptions_namesTheField() {
    QFETCH(int, which);
    QFETCH(QString, message);
    PerceptionOptions o = quickOptions();
    switch (which) {
      case 0:
        o.stereo.num_disparities = 40;
        break;
      case 1:
        o.plan_view.grid.cell = -1;
        break;
      case 2:
        o.candidates.likelihood.sigma_o = 0;
        break;
      case 3:
        o.candidates.theta_min = std::nan("");
        break;
      case 4:
        o.mount.height = 0;
        break;
      case 5:
        o.ptu_limits.pan_min = 5;
        break;
      case 6:
        o.tracker.gate = -1;
        break;
      case 7:
        o.interest_file = "no/such/interest.fll";
        break;
      case 8:
        o.verify_faces = true;
        o.faces.cascade_path = "no/such/cascade.xml";
        break;
      case 9:
        o.candidates.color.hue_bins = 0;
        break;
      case 10:
        o.attention.tau = -1;
        break;
    }
    auto p = PerceptionPipeline::create(o);
    QVERIFY(!p.ok());
    QVERIFY2(QString::fromStdString(p.message()).contains(message), p.message().c_str());
  }
};

QTEST_APPLESS_MAIN(TestPipelineBadInput)
#include "tst_pipeline_bad_input.moc"
