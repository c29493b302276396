// Face attention's A_f (FaceAttentionOptions::face_area, 0.018 m²) was fitted on two photos
// (tests/core/tst_face_attention.cpp). Here it is checked on data it was not fitted on: the
// simulator's four subjects (two of them mirrored and tinted) rendered at 320×240 through the
// whole pipeline (SGBM depth gives Z, the verifier finds the face, the skin model is built
// from it), standing at a known distance and turning the head by known angles away from the
// camera. Frontal heads must score as the photos do (≥ 0.7), a head turned 180° at most 0.5
// (its bare nape), and the score must fall as the head turns.
#include <QtTest>

#include <array>
#include <string>

#include "core/pipeline/perception_pipeline.h"
#include "robot/sim/sim_world.h"
#include "sim_scene.h"

using namespace heed;

namespace {

constexpr std::array<double, 4> kYaw{0, 45, 90, 180};  // head turned away from the camera, °
constexpr double kHold = 1.6;                          // s per pose (0.6 s turning + 1 s held)
constexpr double kFrontal = 2.4;                       // s frontal first: face verified, model

// One subject standing at (d, 0) facing the robot, then turning to each kYaw.
std::string script(int subject, double d) {
  std::string s =
      "scenario head-pose\ninclude lab.inc\ninclude people.inc\n"
      "camera mode=stereo width=320 height=240 hfov=60 baseline=0.12 noise=2 rate=15\n"
      "robot x=0 y=0 theta=0 tilt=min(20,atan2d(0.35," +
      std::to_string(d) + "))\n" + "person P0 appearance=subject" + std::to_string(subject) +
      " x=" + std::to_string(d) + " y=0 facing=180 look=no interact=no\n";
  for (size_t i = 0; i < kYaw.size(); ++i)
    s += "waypoint x=" + std::to_string(d) +
         " y=0 pause=" + std::to_string(i == 0 ? kFrontal : kHold) +
         " face=" + std::to_string(180 + kYaw[i]) + "\n";
  return s;
}

// Mean raw attention of the one matched track over the last second of each pose; −1 where the
// track had no value.
std::array<double, 4> attentionByPose(int subject, double d) {
  const std::string dir = std::string(HEED_SOURCE_DIR) + "/resources/scenarios";
  auto sc = robot::sim::parseScenario(script(subject, d), "head-pose.scn", dir);
  if (!sc) qFatal("%s", sc.message().c_str());
  auto world_p = robot::sim::SimWorld::create(*sc, 17);
  if (!world_p) qFatal("%s", world_p.message().c_str());
  auto& world = **world_p;
  core::PerceptionOptions o = test::optionsFor(world);
  o.attention.smoothing = 0;  // the raw value per frame
  auto pipe = test::makePipeline(o);
  const double dt = 1.0 / world.scenario().camera.rate;
  std::array<double, 4> sum{}, n{};
  core::PerceptionResult out;
  double t = 0;
  for (size_t pose = 0; pose < kYaw.size(); ++pose) {
    const double end = kFrontal + kHold * static_cast<double>(pose);
    for (; t < end - 1e-9; t += dt) {
      world.step(dt);
      auto r = world.render();
      if (!r) qFatal("%s", r.message().c_str());
      if (auto st = pipe.process(r->frame, out); !st) qFatal("%s", st.message().c_str());
      if (t < end - 1.0) continue;
      for (const auto& tr : out.tracks)
        if (tr.matched && tr.attention >= 0) {
          sum[pose] += tr.attention;
          n[pose] += 1;
        }
    }
  }
  std::array<double, 4> mean{};
  for (size_t i = 0; i < mean.size(); ++i) mean[i] = n[i] > 0 ? sum[i] / n[i] : -1;
  return mean;
}

}  // namespace

class TestAttentionHeadPose : public QObject {
  Q_OBJECT

 private slots:
  void headTurnedAway_attentionFalls_data() {
    QTest::addColumn<int>("subject");
    QTest::addColumn<double>("distance");
    // Subjects 0, 1 are 1.68 / 1.60 m tall, 2, 3 1.88 / 1.78 m: nearer than 1.6 m their head
    // leaves the image at the tilt the robot uses. Skin models are built nearer than 2.5 m.
    for (int s = 0; s < 4; ++s)
      for (double d : s < 2 ? std::array<double, 2>{1.2, 2.2} : std::array<double, 2>{1.6, 2.4})
        QTest::addRow("subject%d_%.1fm", s, d) << s << d;
  }
  void headTurnedAway_attentionFalls() {
    QFETCH(int, subject);
    QFETCH(double, distance);
    const auto a = attentionByPose(subject, distance);
    qInfo("subject %d at %.1f m: attention %.3f (0°) %.3f (45°) %.3f (90°) %.3f (180°)", subject,
          distance, a[0], a[1], a[2], a[3]);
    QVERIFY2(a[0] >= 0.7, "a frontal head scores as the photos do");
    // From behind the nape and the top of the neck stay bare (no collar in the simulator).
    QVERIFY2(a[3] >= 0 && a[3] <= 0.5, "the back of the head scores at most half");
    QVERIFY2(a[1] >= 0, "45° has a value");  // the cheek and ear add skin: may exceed frontal
    QVERIFY2(a[2] >= 0 && a[2] < a[0], "90° scores less than frontal");
    QVERIFY2(a[3] < a[2], "180° scores less than 90°");
  }
};

QTEST_GUILESS_MAIN(TestAttentionHeadPose)
#include "tst_attention_head_pose.moc"
