// The real-camera devices heed-robot runs on: a UVC stereo camera's side-by-side frames (here
// a real video file of such frames, read through the same cv::VideoCapture) split and
// rectified with a cv::stereoCalibrate-style file, and a folder of RGB-D frames (the shared
// data's real five-people frame) fed to the real pipeline. Absent devices and bad folders
// give errors that name what to fix.
#include <QtTest/QtTest>

#include <QTemporaryDir>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/pipeline/perception_pipeline.h"
#include "robot/devices/camera_devices.h"
#include "robot/devices/rgbd_folder_camera.h"
#include "robot/devices/uvc_stereo_camera.h"
#include "support/test_data.h"

using namespace heed;
namespace fs = std::filesystem;

namespace {

const std::string kFive = std::string(HEED_SHARED_DATA) + "/rgbd/five_people/";
const std::string kPair = std::string(HEED_SHARED_DATA) + "/stereo/motorcycle/";

bool have(const std::string& f) { return fs::exists(f); }

// A stereoCalibrate-style file for an ideal pair of w×h cameras, `baseline` m apart.
void writeCalibration(const std::string& path, int w, int h, double f, double baseline) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  const cv::Mat k = (cv::Mat_<double>(3, 3) << f, 0, w / 2.0, 0, f, h / 2.0, 0, 0, 1);
  fs << "K1" << k << "D1" << cv::Mat::zeros(1, 5, CV_64F) << "K2" << k << "D2"
     << cv::Mat::zeros(1, 5, CV_64F);
  fs << "R" << cv::Mat::eye(3, 3, CV_64F) << "T" << (cv::Mat_<double>(3, 1) << -baseline, 0, 0);
  fs << "image_width" << w << "image_height" << h;
}

}  // namespace

class TestCameraDevices : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void uvcStereo_sideBySideVideo_givesRectifiedPairsOfTheCalibratedSize() {
    if (!have(kPair + "left.png"))
      HEED_MISSING_DATA("HEED_SHARED_DATA/stereo/motorcycle is missing");
    cv::Mat l = cv::imread(kPair + "left.png"), r = cv::imread(kPair + "right.png");
    QVERIFY(!l.empty() && !r.empty());
    const int w = 320, h = 240;
    cv::resize(l, l, {w, h}, 0, 0, cv::INTER_AREA);
    cv::resize(r, r, {w, h}, 0, 0, cv::INTER_AREA);
    cv::Mat sbs;
    cv::hconcat(l, r, sbs);
    const std::string video = dir_.filePath("sbs.avi").toStdString();
    {
      cv::VideoWriter vw(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, sbs.size());
      QVERIFY2(vw.isOpened(), "no MJPEG writer");
      for (int i = 0; i < 5; ++i) vw.write(sbs);
    }
    const std::string calib = dir_.filePath("stereo.yml").toStdString();
    writeCalibration(calib, w, h, 300, 0.12);
    robot::CameraDeviceOptions o;
    o.ptu.tilt = 0.1;
    auto dev = robot::uvcStereoDevices(video, calib, o);
    QVERIFY2(dev.ok(), dev.ok() ? "" : dev.message().c_str());
    for (int i = 0; i < 5; ++i) {
      auto f = dev->camera();
      QVERIFY2(f.ok(), f.ok() ? "" : f.message().c_str());
      QCOMPARE(f->kind, core::FrameKind::Stereo);
      QCOMPARE(f->left.size(), cv::Size(w, h));
      QCOMPARE(f->right.size(), cv::Size(w, h));
      QCOMPARE(f->ptu.tilt, 0.1);
      QVERIFY(std::abs(f->stereo.baseline - 0.12) < 1e-9);
      QVERIFY(f->stereo.left.fx > 250 && f->stereo.left.fx < 350);
      // Ideal cameras: rectification leaves the left image as it was (up to JPEG).
      cv::Mat diff;
      cv::absdiff(f->left, l, diff);
      QVERIFY2(cv::mean(diff)[0] < 12, qPrintable(QString::number(cv::mean(diff)[0])));
    }
    auto end = dev->camera();
    QVERIFY(!end.ok());
    QVERIFY2(end.message().find("no frame") != std::string::npos, end.message().c_str());
    // The robot base and PTU are not driven; stopping is fine, moving says why not.
    QVERIFY(dev->platform->setVelocity(0, 0).ok());
    const auto move = dev->platform->setVelocity(0.2, 0);
    QVERIFY(!move.ok() && move.message().find("no driver") != std::string::npos);
  }

  void uvcStereo_framesOfAnotherSize_errorSaysBothSizes() {
    cv::Mat sbs(100, 400, CV_8UC3, cv::Scalar(90, 90, 90));
    const std::string video = dir_.filePath("small.avi").toStdString();
    {
      cv::VideoWriter vw(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, sbs.size());
      QVERIFY(vw.isOpened());
      vw.write(sbs);
    }
    const std::string calib = dir_.filePath("vga.yml").toStdString();
    writeCalibration(calib, 640, 480, 500, 0.1);
    auto cam = robot::UvcStereoCamera::open(video, calib, {});
    QVERIFY(cam.ok());
    auto f = (*cam)->grab();
    QVERIFY(!f.ok());
    QVERIFY2(f.message().find("400x100") != std::string::npos &&
                 f.message().find("640x480") != std::string::npos,
             f.message().c_str());
  }

  void uvcStereo_absentDeviceOrBadCalibration_clearError() {
    const std::string calib = dir_.filePath("ok.yml").toStdString();
    writeCalibration(calib, 320, 240, 300, 0.12);
    auto none = robot::UvcStereoCamera::open("/dev/video-none", calib, {});
    QVERIFY(!none.ok());
    QVERIFY2(none.message().find("no such device") != std::string::npos, none.message().c_str());
    const std::string bad = dir_.filePath("bad.yml").toStdString();
    {
      cv::FileStorage fs(bad, cv::FileStorage::WRITE);
      fs << "K1" << cv::Mat::eye(3, 3, CV_64F);
    }
    auto cal = robot::readStereoCalibrationFile(bad);
    QVERIFY(!cal.ok());
    QVERIFY2(cal.message().find("K2") != std::string::npos, cal.message().c_str());
  }

  void rgbdFolder_fivePeople_pipelineFindsThePeople() {
    if (!have(kFive + "color.png"))
      HEED_MISSING_DATA("HEED_SHARED_DATA/rgbd/five_people is missing");
    const QString folder = dir_.filePath("frames");
    QVERIFY(QDir().mkpath(folder));
    for (const char* n : {"0001_", "0002_"}) {
      fs::copy_file(kFive + "color.png", folder.toStdString() + "/" + n + "color.png");
      fs::copy_file(kFive + "depth.png", folder.toStdString() + "/" + n + "depth.png");
    }
    robot::CameraDeviceOptions o;
    o.rate = 10;
    auto dev = robot::rgbdFolderDevices(folder.toStdString(), kFive + "meta.yaml", o);
    QVERIFY2(dev.ok(), dev.ok() ? "" : dev.message().c_str());
    QCOMPARE(dev->intrinsics.fx, 525.0);
    core::PerceptionOptions po;
    po.verify_faces = false;
    po.estimate_interest = false;
    auto pipe = core::PerceptionPipeline::create(po);
    QVERIFY2(pipe.ok(), pipe.ok() ? "" : pipe.message().c_str());
    for (int i = 0; i < 2; ++i) {
      auto f = dev->camera();
      QVERIFY2(f.ok(), f.ok() ? "" : f.message().c_str());
      QCOMPARE(f->kind, core::FrameKind::Rgbd);
      QCOMPARE(f->stamp, i / 10.0);
      QVERIFY(f->has_camera_pose);  // from the file's ground plane
      auto r = pipe->process(*f);
      QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
      QVERIFY2(r->candidates.size() >= 3, qPrintable(QString::number(r->candidates.size())));
    }
    QVERIFY(dev->ended && dev->ended());
    QVERIFY(!dev->camera().ok());  // two frames, no loop
  }

  void rgbdFolder_badFolder_errorNamesWhatToFix() {
    const QString empty = dir_.filePath("empty");
    QVERIFY(QDir().mkpath(empty));
    auto no_camera = robot::RgbdFolderCamera::open(empty.toStdString(), "", {}, 15, false);
    QVERIFY(!no_camera.ok());
    QVERIFY2(no_camera.message().find("--camera") != std::string::npos,
             no_camera.message().c_str());
    if (!have(kFive + "meta.yaml"))
      HEED_MISSING_DATA("HEED_SHARED_DATA/rgbd/five_people is missing");
    auto no_pairs =
        robot::RgbdFolderCamera::open(empty.toStdString(), kFive + "meta.yaml", {}, 15, false);
    QVERIFY(!no_pairs.ok());
    QVERIFY2(no_pairs.message().find("color.png") != std::string::npos, no_pairs.message().c_str());
    auto missing =
        robot::RgbdFolderCamera::open(dir_.filePath("nope").toStdString(), "", {}, 15, false);
    QVERIFY(!missing.ok() && missing.message().find("no such folder") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestCameraDevices)
#include "tst_camera_devices.moc"
