// The simulator's images work with the real algorithms: OpenCV's face cascade finds the
// rendered faces, StereoSGBM recovers the rendered depth, RGB-D depth matches the truth, and
// the camera pose agrees with core::cameraToBase.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "core/common/cpu_clock.h"
#include "core/common/system_files.h"
#include "core/geometry/frames.h"
#include "robot/sim/sim_devices.h"
#include "robot/sim/sim_world.h"
#include "support/test_data.h"

using namespace heed::robot;
using namespace heed::robot::sim;

namespace {
const std::string kDir = std::string(HEED_SOURCE_DIR) + "/resources/scenarios";
const char* kCascade = heed::core::kHaarFaceCascade.path;

std::shared_ptr<SimWorld> load(const std::string& name, const ScenarioParams& p = {}) {
  auto w = SimWorld::load(kDir + "/" + name, p);
  if (!w) qFatal("%s", w.message().c_str());
  return *w;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double overlap(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i / std::max(1.0, static_cast<double>(a.area() + b.area()) - i);
}
}  // namespace

class TestSimRender : public QObject {
  Q_OBJECT
 private slots:
  void cascade_findsRenderedFace_atOneMetre_data() {
    QTest::addColumn<int>("subject");
    QTest::addColumn<QString>("size");
    for (int s = 0; s < 4; ++s) {
      QTest::newRow(qPrintable(QString("subject%1 320x240").arg(s))) << s << "320x240";
      QTest::newRow(qPrintable(QString("subject%1 640x480").arg(s))) << s << "640x480";
    }
  }
  void cascade_findsRenderedFace_atOneMetre() {
    QFETCH(int, subject);
    QFETCH(QString, size);
    if (!QFile::exists(kCascade))
      HEED_MISSING_DATA("opencv-data's haarcascade_frontalface_alt2.xml is not installed");
    cv::CascadeClassifier cascade(kCascade);
    QVERIFY(!cascade.empty());
    auto w = load("faces-at-distance.scn", {{"d", "1"}, {"subject", std::to_string(subject)}});
    CameraSpec cam = w->scenario().camera;
    if (size == "640x480") {
      cam.width = 640;
      cam.height = 480;
    }
    int found = 0, frames = 0;
    for (double t = 1.0; t < 13.0; t += 1.5) {
      w->step(t - w->time());
      auto f = w->render(cam);
      QVERIFY(f.ok());
      const PersonView& v = f->truth.views[0];
      if (!v.face_visible) continue;
      ++frames;
      cv::Mat grey;
      cv::cvtColor(f->frame.left, grey, cv::COLOR_BGR2GRAY);
      std::vector<cv::Rect> faces;
      cascade.detectMultiScale(grey, faces, 1.1, 3, 0, cv::Size(20, 20));
      for (const auto& r : faces)
        if (overlap(r, v.face_box) > 0.3) {
          ++found;
          break;
        }
    }
    QVERIFY(frames >= 6);
    qInfo("subject %d %s: face found in %d of %d frames at 1 m", subject, qPrintable(size), found,
          frames);
    QVERIFY2(found >= frames - 1, qPrintable(QString("%1 of %2").arg(found).arg(frames)));
  }

  // The faces stay faces further away: the cascade on the head region, upscaled so the face
  // is ≥ 24 px (core/README.md §5), finds them in most frames up to 3 m at 320x240.
  void cascade_findsFarFaces_onUpscaledHeadRegion_data() {
    QTest::addColumn<double>("d");
    QTest::addColumn<double>("min_rate");
    QTest::newRow("2 m") << 2.0 << 0.9;
    QTest::newRow("2.5 m") << 2.5 << 0.75;
    QTest::newRow("3 m") << 3.0 << 0.75;
    QTest::newRow("3.5 m") << 3.5 << 0.5;
  }
  void cascade_findsFarFaces_onUpscaledHeadRegion() {
    QFETCH(double, d);
    QFETCH(double, min_rate);
    if (!QFile::exists(kCascade))
      HEED_MISSING_DATA("opencv-data's haarcascade_frontalface_alt2.xml is not installed");
    cv::CascadeClassifier cascade(kCascade);
    int found = 0, frames = 0;
    for (int subject = 0; subject < 4; ++subject) {
      auto w = load("faces-at-distance.scn",
                    {{"d", std::to_string(d)}, {"subject", std::to_string(subject)}});
      for (double t = 0.5; t < 14.0; t += 1.0) {
        w->step(t - w->time());
        auto f = w->render();
        QVERIFY(f.ok());
        const PersonView& v = f->truth.views[0];
        if (!v.face_visible) continue;
        ++frames;
        // Head region from the ground-truth face box, enlarged as perception would.
        const cv::Point c = (v.face_box.tl() + v.face_box.br()) / 2;
        const int half = static_cast<int>(v.face_box.width * 1.3);
        const cv::Rect roi = cv::Rect(c.x - half, c.y - half, 2 * half, 2 * half) &
                             cv::Rect(0, 0, f->frame.left.cols, f->frame.left.rows);
        const double scale = std::max(1.0, 24.0 / v.face_size_px * 1.2);
        cv::Mat grey, big;
        cv::cvtColor(f->frame.left(roi), grey, cv::COLOR_BGR2GRAY);
        cv::resize(grey, big, cv::Size(), scale, scale, cv::INTER_LINEAR);
        std::vector<cv::Rect> faces;
        cascade.detectMultiScale(big, faces, 1.1, 3, 0, cv::Size(20, 20));
        if (!faces.empty()) ++found;
      }
    }
    const double rate = frames ? double(found) / frames : 0;
    qInfo("faces at %.1f m (face %.0f px): found in %d of %d frames (%.0f %%)", d, 0.15 * 277.1 / d,
          found, frames, 100 * rate);
    QVERIFY(frames >= 30);
    QVERIFY2(rate >= min_rate, qPrintable(QString::number(rate)));
  }

  void sgbm_recoversRenderedDepth_atTwoMetres() {
    auto w = load("faces-at-distance.scn", {{"d", "2"}, {"subject", "2"}});
    w->step(2.0);
    SimStereoCamera cam(w);
    auto f = cam.grab();
    QVERIFY(f.ok());
    const auto& truth = *cam.lastTruth();
    const auto calib = cam.calibration();
    QCOMPARE(calib.baseline, 0.12);
    cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 3 * 25, 32 * 3 * 25, 1, 0,
                                                          10, 100, 2, cv::StereoSGBM::MODE_SGBM);
    cv::Mat disp16;
    sgbm->compute(f->left, f->right, disp16);
    std::vector<double> person_err, all_err;
    for (int v = 0; v < disp16.rows; ++v)
      for (int u = 64; u < disp16.cols; ++u) {
        const short d = disp16.at<short>(v, u);
        const float z = truth.depth.at<float>(v, u);
        if (d <= 0 || z <= 0) continue;
        const double est = calib.depthFromDisparity(d / 16.0);
        const double e = std::abs(est - z) / z;
        all_err.push_back(e);
        if (truth.ids.at<uint8_t>(v, u) == 1) person_err.push_back(e);
      }
    const double mp = median(person_err), ma = median(all_err);
    qInfo(
        "SGBM at 2 m: median depth error %.2f %% on the person (%zu px), %.2f %% on the image (%zu "
        "px)",
        100 * mp, person_err.size(), 100 * ma, all_err.size());
    QVERIFY(person_err.size() > 1500);
    QVERIFY(mp < 0.03);
    QVERIFY(ma < 0.05);  // the image includes far walls and the floor at grazing angles
    // The person is at 2 m from the robot centre; the camera sees it there.
    QVERIFY(std::abs(truth.world.people[0].distance - 2.0) < 0.05);
  }

  void rgbd_depthIsMillimetres_nearTruth() {
    auto w = load("faces-at-distance.scn", {{"d", "2"}});
    SimRgbdCamera cam(w);
    auto f = cam.grab();
    QVERIFY(f.ok());
    QCOMPARE(f->kind, heed::core::FrameKind::Rgbd);
    QCOMPARE(f->depth.type(), CV_16UC1);
    QCOMPARE(f->rgbd.depth_scale, 0.001);
    const auto& truth = *cam.lastTruth();
    std::vector<double> err;
    for (int v = 0; v < f->depth.rows; ++v)
      for (int u = 0; u < f->depth.cols; ++u)
        if (truth.ids.at<uint8_t>(v, u) == 1)
          err.push_back(
              std::abs(f->depth.at<uint16_t>(v, u) * 0.001 - truth.depth.at<float>(v, u)));
    QVERIFY(err.size() > 1000);
    const double me = median(err);
    qInfo("RGB-D at 2 m: median |depth − truth| %.1f mm", me * 1000);
    QVERIFY(me < 0.01);
  }

  void cameraPose_agreesWithCoreFrames() {
    // A PTU turned left and up: the head centre projected with core::cameraToBase must land
    // on the person in the id buffer.
    auto w = load("interest.scn");
    QVERIFY(w->setPtuTarget({0.25, 0.15}).ok());
    w->step(1.0);
    auto f = w->render();
    QVERIFY(f.ok());
    const auto& t = f->truth.world;
    const auto mount = w->scenario().camera.mount;
    const Eigen::Isometry3d cam =
        heed::core::baseToOdom(t.robot_pose) * heed::core::cameraToBase(mount, f->frame.ptu);
    const auto& K = f->frame.stereo.left;
    int checked = 0;
    for (const auto& p : t.people) {
      const Eigen::Vector3d c =
          cam.inverse() * Eigen::Vector3d(p.pos_odom.x(), p.pos_odom.y(), p.height - 0.25);
      if (c.z() <= 0) continue;
      const int u = static_cast<int>(std::lround(K.fx * c.x() / c.z() + K.cx));
      const int v = static_cast<int>(std::lround(K.fy * c.y() / c.z() + K.cy));
      if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
      if (f->truth.views[p.id].visible_fraction < 0.9) continue;
      QCOMPARE(static_cast<int>(f->truth.ids.at<uint8_t>(v, u)), p.id + 1);
      ++checked;
    }
    QVERIFY(checked >= 1);
  }

  void groundTruth_visibilityAndFaces() {
    // face-person at the start: P0 at 1 m looking at the robot; P2 partly hidden later.
    auto w = load("face-person.scn");
    w->step(2.5);
    auto f = w->render();
    QVERIFY(f.ok());
    const auto& v0 = f->truth.views[0];
    QVERIFY(v0.in_view && v0.face_visible);
    QVERIFY(std::abs(v0.face_size_px - 0.15 * f->frame.stereo.left.fx / v0.camera_distance) < 1e-6);
    QVERIFY(v0.face_box.area() > 0 &&
            v0.bbox.contains(v0.face_box.tl() +
                             cv::Point(v0.face_box.width / 2, v0.face_box.height / 2)));
    double min_fraction = 1;
    for (double t = 3; t < 20; t += 0.25) {
      w->step(0.25);
      auto g = w->render();
      QVERIFY(g.ok());
      if (g->truth.views[0].unoccluded_pixels > 200)
        min_fraction = std::min(min_fraction, g->truth.views[0].visible_fraction);
    }
    qInfo("P0's smallest visible fraction while walking behind P2: %.2f", min_fraction);
    QVERIFY(min_fraction < 0.5);  // occlusion by P2 shows in the ground truth
  }

  void brightnessChanges_darkenTheImage() {
    auto sc = parseScenario(
        "scenario b\nroom x0=-2 y0=-3 x1=6 y1=3 texture=brick.png\n"
        "brightness time=1 factor=0.5\nbrightness time=3 factor=1.6 ramp=2\n"
        "person P0 x=2 y=0 face=astronaut_face.png\nwaypoint x=2 y=0 pause=10\n",
        "b.scn", kDir);
    QVERIFY2(sc.ok(), sc.ok() ? "" : sc.message().c_str());
    auto w = SimWorld::create(*sc);
    QVERIFY(w.ok());
    auto mean = [&] { return cv::mean((*w)->render()->frame.left)[1]; };
    const double m0 = mean();
    (*w)->step(1.5);
    const double m1 = mean();  // sudden change to half
    (*w)->step(2.5);           // t = 4: half way through the ramp to 0.5 · 1.6 = 0.8
    const double m2 = mean();
    QVERIFY2(std::abs(m1 / m0 - 0.5) < 0.03, qPrintable(QString::number(m1 / m0)));
    QVERIFY2(std::abs(m2 / m0 - 0.65) < 0.03, qPrintable(QString::number(m2 / m0)));
  }

  void renderTime_isReported() {
    auto w = load("face-person.scn");
    w->step(5);
    for (const auto& size : {std::pair{320, 240}, std::pair{640, 480}}) {
      CameraSpec cam = w->scenario().camera;
      cam.width = size.first;
      cam.height = size.second;
      std::vector<double> ms, cpu;
      for (int i = 0; i < 10; ++i) {
        QElapsedTimer t;
        t.start();
        const double c0 = heed::core::threadCpuMs();
        auto f = w->render(cam);
        cpu.push_back(heed::core::threadCpuMs() - c0);
        ms.push_back(t.nsecsElapsed() / 1e6);
        QVERIFY(f.ok());
      }
      qInfo(
          "stereo pair %dx%d with ground truth: median %.1f ms CPU, %.1f ms wall (benchmark: "
          "heed-bench sim)",
          size.first, size.second, median(cpu), median(ms));
    }
  }
};

QTEST_APPLESS_MAIN(TestSimRender)
#include "tst_sim_render.moc"
