// Face verification (core/README.md §5) on Debian's public-domain photos: a head ROI around a real
// face verifies at native size and when the face is only ~12 px wide (3 m at 320×240), textures and
// a cat do not, and a missing cascade is a clear error.
#include <QtTest>

#include <cmath>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/faces/face_verifier.h"
#include "support/test_data.h"

using namespace heed::core;

namespace {
const char* kGrace = heed::core::kGraceHopperPhoto.path;
const char* kSkimage = "/usr/lib/python3/dist-packages/skimage/data/";
constexpr double kFaceWidth = 0.16;  // m: the width of the detector's face box on a real face

// Faces annotated by hand on the photos (px): the box from the eyebrows' ends to the chin.
struct Photo {
  const char* path;
  cv::Rect face;
};

cv::Mat loadOrSkip(const std::string& path, const char* package, bool& ok) {
  cv::Mat m = cv::imread(path, cv::IMREAD_COLOR);
  ok = !m.empty();
  if (!ok) qWarning("missing %s (Debian package %s)", path.c_str(), package);
  return m;
}

// The head ROI the perception helper would project: 0.25 × 0.30 m head enlarged 1.3× ≈
// 2 face widths wide, 2.4 tall, starting 0.6 face widths above the face box.
cv::Rect headRoiAround(const cv::Rect& f, const cv::Size& image) {
  const int w = int(2.0 * f.width), h = int(2.4 * f.width);
  cv::Rect r(f.x + f.width / 2 - w / 2, f.y - int(0.6 * f.width), w, h);
  return r & cv::Rect(0, 0, image.width, image.height);
}

double overlap(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i / double(a.area() + b.area() - i);
}
}  // namespace

class TestFaceVerifier : public QObject {
  Q_OBJECT

 private slots:
  void photo_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("package");
    QTest::addColumn<QRect>("face");
    QTest::newRow("grace_hopper") << QString(kGrace) << "python-matplotlib-data"
                                  << QRect(149, 102, 229, 229);
    QTest::newRow("astronaut") << QString(kSkimage) + "astronaut.png"
                               << "python3-skimage" << QRect(178, 69, 92, 92);
  }

  void photo_headRoiAroundFace_verifiesAtNativeSize_data() { photo_data(); }
  void photo_headRoiAroundFace_verifiesAtNativeSize() {
    QFETCH(QString, path);
    QFETCH(QString, package);
    QFETCH(QRect, face);
    bool ok = false;
    cv::Mat img = loadOrSkip(path.toStdString(), package.toUtf8().constData(), ok);
    if (!ok)
      HEED_MISSING_DATA("public-domain photo missing: install the Debian package named above");
    auto v = FaceVerifier::create();
    QVERIFY2(v.ok(), v.ok() ? "" : v.message().c_str());
    const cv::Rect f(face.x(), face.y(), face.width(), face.height());
    const double fx = 525.0;
    const double z = fx * kFaceWidth / f.width;  // the distance at which this face has this size
    cv::Mat grey;
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    auto found = v->verify(grey, headRoiAround(f, img.size()), z, fx);
    QVERIFY2(found.has_value(), "no face found in the head ROI");
    QVERIFY2(overlap(*found, f) > 0.5, "face found, but not where the face is");
    // The same head ROI but a distance that says the face must be 3× smaller: no face.
    QVERIFY(!v->verify(grey, headRoiAround(f, img.size()), 3.5 * z, fx).has_value());
  }

  // Downscale the photo so the face is ~12 px wide, as a 0.16 m face at 3.5 m with fx = 240
  // (320×240): the verifier upscales the ROI and still finds it.
  void photo_faceTwelvePixelsWide_verifiesAfterUpscaling_data() { photo_data(); }
  void photo_faceTwelvePixelsWide_verifiesAfterUpscaling() {
    QFETCH(QString, path);
    QFETCH(QString, package);
    QFETCH(QRect, face);
    bool ok = false;
    cv::Mat img = loadOrSkip(path.toStdString(), package.toUtf8().constData(), ok);
    if (!ok)
      HEED_MISSING_DATA("public-domain photo missing: install the Debian package named above");
    auto v = FaceVerifier::create();
    QVERIFY(v.ok());
    const double k = 12.0 / face.width();
    cv::Mat small, grey;
    cv::resize(img, small, cv::Size(), k, k, cv::INTER_AREA);
    cv::cvtColor(small, grey, cv::COLOR_BGR2GRAY);
    const cv::Rect f(int(std::lround(face.x() * k)), int(std::lround(face.y() * k)), 12, 12);
    const double fx = 240.0, z = fx * kFaceWidth / 12.0;
    QVERIFY(z > 3.0);
    auto found = v->verify(grey, headRoiAround(f, grey.size()), z, fx);
    QVERIFY2(found.has_value(), "12-px face not found after upscaling");
    QVERIFY2(overlap(*found, f) > 0.4, "face found, but not where the face is");
    qInfo("12-px face found at [%d %d %d %d], annotated [%d %d %d %d]", found->x, found->y,
          found->width, found->height, f.x, f.y, f.width, f.height);

    // Without upscaling (min_face_px below the face) the 20×20 cascade cannot see it.
    FaceVerifierOptions o;
    o.min_face_px = 8;
    auto plain = FaceVerifier::create(o);
    QVERIFY(plain.ok());
    QVERIFY(!plain->verify(grey, headRoiAround(f, grey.size()), z, fx).has_value());
  }

  void negatives_noFace_notVerified_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : {"coffee.png", "chelsea.png", "brick.png", "grass.png", "gravel.png"})
      QTest::newRow(n) << QString(n);
  }
  void negatives_noFace_notVerified() {
    QFETCH(QString, name);
    bool ok = false;
    cv::Mat img = loadOrSkip(std::string(kSkimage) + name.toStdString(), "python3-skimage", ok);
    if (!ok) HEED_MISSING_DATA("skimage data missing: install the Debian package python3-skimage");
    auto v = FaceVerifier::create();
    QVERIFY(v.ok());
    cv::Mat grey;
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    const double fx = 525.0;
    // Head-ROI-sized tiles (2.4 face widths) over the whole photo at distances where a face
    // would be 12–200 px, and the whole photo as one ROI. Viola–Jones is not perfect on
    // tiny windows: at the 12-px scale (upscaled ×3.5) a texture tile can look like a face
    // now and then, so there the rate is bounded (≤ 1 %) and reported; from 24 px on it must be 0.
    for (double face_px : {12.0, 24.0, 48.0, 96.0, 200.0}) {
      const double z = fx * kFaceWidth / face_px;
      const int tile = std::min({grey.cols, grey.rows, int(2.4 * face_px)});
      int tried = 0, hits = 0;
      for (int y = 0; y + tile <= grey.rows; y += tile)
        for (int x = 0; x + tile <= grey.cols; x += tile) {
          ++tried;
          if (auto found = v->verify(grey, cv::Rect(x, y, tile, tile), z, fx)) {
            ++hits;
            if (face_px > 12)
              QFAIL(qPrintable(QString("false face [%1 %2 %3 %4] at face size %5 px")
                                   .arg(found->x)
                                   .arg(found->y)
                                   .arg(found->width)
                                   .arg(found->height)
                                   .arg(face_px)));
          }
        }
      qInfo("%s, face size %3.0f px: %d false faces in %d head ROIs", qPrintable(name), face_px,
            hits, tried);
      QVERIFY2(hits <= std::max(1, tried / 100), "more than 1 % of the head ROIs gave a face");
      if (face_px > 12)
        QVERIFY(!v->verify(grey, cv::Rect(0, 0, grey.cols, grey.rows), z, fx).has_value());
    }
  }

  void create_missingCascade_errorNamesPathAndPackage() {
    FaceVerifierOptions o;
    o.cascade_path = "/nonexistent/haarcascade_frontalface_alt2.xml";
    auto v = FaceVerifier::create(o);
    QVERIFY(!v.ok());
    QVERIFY2(v.message().find("/nonexistent/haarcascade_frontalface_alt2.xml") != std::string::npos,
             v.message().c_str());
    QVERIFY2(v.message().find("opencv-data") != std::string::npos, v.message().c_str());
    QVERIFY2(v.message().find("not found") != std::string::npos, v.message().c_str());
  }

  void create_garbageCascade_errorSaysNotACascade() {
    QTemporaryDir dir;
    const std::string p = dir.filePath("bad.xml").toStdString();
    std::ofstream(p) << "<?xml version=\"1.0\"?><opencv_storage><x>1</x></opencv_storage>\n";
    FaceVerifierOptions o;
    o.cascade_path = p;
    auto v = FaceVerifier::create(o);
    QVERIFY(!v.ok());
    QVERIFY2(v.message().find(p) != std::string::npos, v.message().c_str());
    QVERIFY2(v.message().find("opencv-data") != std::string::npos, v.message().c_str());
  }

  void create_lbpCascade_loadsAndVerifies() {
    FaceVerifierOptions o;
    o.cascade_path = heed::core::kLbpFaceCascade.path;
    auto v = FaceVerifier::create(o);
    if (!v.ok()) HEED_MISSING_DATA("LBP cascade missing (Debian package opencv-data)");
    cv::Mat img = cv::imread(kGrace);
    if (img.empty())
      HEED_MISSING_DATA("grace_hopper.jpg missing (Debian package python-matplotlib-data)");
    const cv::Rect f(149, 102, 229, 229);
    const double fx = 525.0, z = fx * kFaceWidth / f.width;
    auto found = v->verify(img, headRoiAround(f, img.size()), z, fx);  // BGR accepted
    QVERIFY(found.has_value());
    QVERIFY(overlap(*found, f) > 0.4);
  }

  void options_invalid_messageSaysWhat() {
    FaceVerifierOptions o;
    o.face_width_max = 0.1;
    auto st = o.validate();
    QVERIFY(!st.ok());
    QVERIFY2(st.message().find("face_width_max") != std::string::npos, st.message().c_str());
    o = {};
    o.min_face_px = 2;
    QVERIFY(o.validate().message().find("min_face_px") != std::string::npos);
    QVERIFY(!FaceVerifier::create(o).ok());
  }

  void verify_badInput_noFaceNoCrash() {
    auto v = FaceVerifier::create();
    if (!v.ok()) HEED_MISSING_DATA("cascade missing (Debian package opencv-data)");
    QVERIFY(!v->verify(cv::Mat(), cv::Rect(0, 0, 10, 10), 1.0, 500).has_value());
    cv::Mat f(100, 100, CV_32FC1, cv::Scalar(0.5));
    QVERIFY(!v->verify(f, cv::Rect(0, 0, 100, 100), 1.0, 500).has_value());
    cv::Mat g(100, 100, CV_8UC1, cv::Scalar(128));
    QVERIFY(!v->verify(g, cv::Rect(200, 200, 50, 50), 1.0, 500).has_value());  // outside
    QVERIFY(!v->verify(g, cv::Rect(0, 0, 100, 100), std::nan(""), 500).has_value());
    QVERIFY(!v->verify(g, cv::Rect(0, 0, 100, 100), 0.01, 500).has_value());  // face > ROI
  }
};

QTEST_APPLESS_MAIN(TestFaceVerifier)
#include "tst_face_verifier.moc"
