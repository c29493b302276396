// Face attention (core/README.md §8) on Debian's public-domain portraits: a frontal head ROI scores
// ≥ 0.7, the same ROI with the face covered by a hair-coloured texture ≤ 0.3, dark or
// saturated faces build no skin model (with the reason), hue wraps at red.
#include <QtTest>

#include <cmath>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/attention/face_attention.h"
#include "core/faces/face_verifier.h"
#include "support/test_data.h"

using namespace heed::core;

namespace {
const char* kGrace = heed::core::kGraceHopperPhoto.path;
const char* kSkimage = "/usr/lib/python3/dist-packages/skimage/data/";
constexpr double kFaceWidth = 0.16;  // m, the detector's face box on a real face
constexpr double kFx = 525.0;

cv::Rect headRoiAround(const cv::Rect& f, const cv::Size& image) {
  const int w = int(2.0 * f.width), h = int(2.4 * f.width);
  return cv::Rect(f.x + f.width / 2 - w / 2, f.y - int(0.6 * f.width), w, h) &
         cv::Rect(0, 0, image.width, image.height);
}

// Dark-brown hair colour (BGR 35, 50, 75) modulated by skimage's gravel texture.
void coverWithHair(cv::Mat& img, const cv::Rect& r, const cv::Mat& gravel) {
  cv::Mat g;
  cv::resize(gravel, g, r.size());
  cv::cvtColor(g, g, cv::COLOR_BGR2GRAY);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const float t = 0.6f + 0.8f * g.at<std::uint8_t>(y, x) / 255.0f;
      img.at<cv::Vec3b>(r.y + y, r.x + x) = cv::Vec3b(cv::saturate_cast<std::uint8_t>(35 * t),
                                                      cv::saturate_cast<std::uint8_t>(50 * t),
                                                      cv::saturate_cast<std::uint8_t>(75 * t));
    }
}

PinholeIntrinsics intrinsics(const cv::Mat& img) {
  PinholeIntrinsics K;
  K.fx = K.fy = kFx;
  K.cx = img.cols / 2.0;
  K.cy = img.rows / 2.0;
  K.width = img.cols;
  K.height = img.rows;
  return K;
}
}  // namespace

class TestFaceAttention : public QObject {
  Q_OBJECT

 private slots:
  void photo_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<QRect>("face");
    QTest::newRow("grace_hopper") << QString(kGrace) << QRect(149, 102, 229, 229);
    QTest::newRow("astronaut") << QString(kSkimage) + "astronaut.png" << QRect(178, 69, 92, 92);
  }

  void photo_frontalHigh_coveredLow_data() { photo_data(); }
  void photo_frontalHigh_coveredLow() {
    QFETCH(QString, path);
    QFETCH(QRect, face);
    cv::Mat img = cv::imread(path.toStdString(), cv::IMREAD_COLOR);
    cv::Mat gravel = cv::imread(std::string(kSkimage) + "gravel.png", cv::IMREAD_COLOR);
    if (img.empty() || gravel.empty())
      HEED_MISSING_DATA(
          "public-domain photos missing: install python-matplotlib-data and python3-skimage");
    const cv::Rect f(face.x(), face.y(), face.width(), face.height());
    const double z = kFx * kFaceWidth / f.width;  // distance consistent with the face size
    const cv::Rect roi = headRoiAround(f, img.size());

    // Through FaceAttention, as the pipeline calls it: frame 1 the face is verified.
    FaceAttentionOptions o;
    o.smoothing = 0;  // raw values for this test
    QVERIFY(o.validate().ok());
    FaceAttention fa(o);
    PersonCandidate c;
    c.distance = z;
    c.head_roi = roi;
    c.face = true;
    c.face_rect = f;
    std::vector<PersonCandidate> cands{c};
    std::vector<Track> tracks(1);
    tracks[0].id = 7;
    tracks[0].matched = true;
    tracks[0].candidate_index = 0;
    fa.update(img, tracks, cands, intrinsics(img), 0.0);
    QVERIFY2(fa.hasSkinModel(7), fa.lastRefusal(7).c_str());
    const double frontal = tracks[0].attention;
    qInfo("%s: frontal attention %.3f (Z = %.2f m)", qPrintable(QTest::currentDataTag()), frontal,
          z);
    QVERIFY(frontal >= 0.7);

    // Frame 2: the face is covered by a hair-coloured texture (as if turned away).
    cv::Mat covered = img.clone();
    coverWithHair(covered, f, gravel);
    cands[0].face = false;
    fa.update(covered, tracks, cands, intrinsics(img), 0.25);
    const double away = tracks[0].attention;
    qInfo("%s: covered attention %.3f", qPrintable(QTest::currentDataTag()), away);
    QVERIFY(away <= 0.3);
    QVERIFY(away >= 0.0);
  }

  // End to end as in the pipeline: the skin model comes from the face the verifier found.
  void photo_modelFromVerifiedFace_frontalHigh_data() { photo_data(); }
  void photo_modelFromVerifiedFace_frontalHigh() {
    QFETCH(QString, path);
    QFETCH(QRect, face);
    cv::Mat img = cv::imread(path.toStdString(), cv::IMREAD_COLOR);
    if (img.empty())
      HEED_MISSING_DATA(
          "public-domain photo missing: install python-matplotlib-data / python3-skimage");
    auto verifier = FaceVerifier::create();
    if (!verifier.ok()) HEED_MISSING_DATA("face cascade missing (Debian package opencv-data)");
    const double z = kFx * kFaceWidth / face.width();
    const cv::Rect roi =
        headRoiAround(cv::Rect(face.x(), face.y(), face.width(), face.height()), img.size());
    auto found = verifier->verify(img, roi, z, kFx);
    QVERIFY(found.has_value());
    FaceAttentionOptions o;
    o.smoothing = 0;
    FaceAttention fa(o);
    PersonCandidate c;
    c.distance = z;
    c.head_roi = roi;
    c.face = true;
    c.face_rect = *found;
    std::vector<Track> tracks(1);
    tracks[0].matched = true;
    tracks[0].candidate_index = 0;
    fa.update(img, tracks, {c}, intrinsics(img), 0.0);
    qInfo("%s: attention %.3f with the detector's face box", qPrintable(QTest::currentDataTag()),
          tracks[0].attention);
    QVERIFY(tracks[0].attention >= 0.7);
  }

  // A skin-coloured wall 2 m behind the head, around it in the counted region: counted without
  // a depth image, not with one (depth_band); nor are pixels whose depth stereo could not find.
  void skinColouredWallBehind_notCountedWithDepth() {
    cv::Mat img = cv::imread(std::string(kSkimage) + "astronaut.png", cv::IMREAD_COLOR);
    if (img.empty()) HEED_MISSING_DATA("astronaut.png missing (Debian package python3-skimage)");
    const cv::Rect f(178, 69, 92, 92);
    const double z = kFx * kFaceWidth / f.width;
    const cv::Rect roi = headRoiAround(f, img.size());
    const cv::Scalar skin = cv::mean(img(cv::Rect(f.x + 30, f.y + 40, 32, 30)));
    cv::Mat walled = img.clone();
    cv::Mat depth(img.size(), CV_32FC1, cv::Scalar(float(z + 2.0)));  // the wall
    depth(f).setTo(float(z));                                         // the head
    cv::Mat wall_mask(img.size(), CV_8UC1, cv::Scalar(255));
    wall_mask(f).setTo(0);
    walled(roi).setTo(skin, wall_mask(roi));

    auto attentionOf = [&](const cv::Mat& bgr, const cv::Mat& d) {
      FaceAttentionOptions o;
      o.smoothing = 0;
      o.face_area = 0.1;  // not capped at 1 by the wall
      FaceAttention fa(o);
      PersonCandidate c;
      c.distance = z;
      c.head_roi = roi;
      c.head_rect = f;  // the head's points (the region counted reaches a quarter beyond)
      c.face = true;
      c.face_rect = f;
      std::vector<Track> tracks(1);
      tracks[0].matched = true;
      tracks[0].candidate_index = 0;
      fa.update(bgr, tracks, {c}, intrinsics(bgr), 0.0, d);
      return tracks[0].attention;
    };
    const double clean = attentionOf(img, depth);
    const double with_depth = attentionOf(walled, depth);
    const double without = attentionOf(walled, cv::Mat());
    qInfo("attention: photo %.3f, skin-coloured wall with depth %.3f, without depth %.3f", clean,
          with_depth, without);
    QVERIFY(clean > 0.1);
    QVERIFY2(std::abs(with_depth - clean) < 0.02, "the wall 2 m behind is not counted");
    QVERIFY2(without > 2 * clean, "without depth the wall counts as skin");
    cv::Mat unknown = depth.clone();
    unknown.setTo(std::numeric_limits<float>::quiet_NaN(), wall_mask);
    QVERIFY2(std::abs(attentionOf(walled, unknown) - clean) < 0.02,
             "pixels of unknown depth are not counted");
  }

  void smoothing_emaOverTime() {
    cv::Mat img = cv::imread(kGrace);
    if (img.empty())
      HEED_MISSING_DATA("grace_hopper.jpg missing (Debian package python-matplotlib-data)");
    const cv::Rect f(149, 102, 229, 229);
    FaceAttentionOptions o;
    o.smoothing = 0.5;
    FaceAttention fa(o);
    PersonCandidate c;
    c.distance = kFx * kFaceWidth / f.width;
    c.head_roi = headRoiAround(f, img.size());
    c.face = true;
    c.face_rect = f;
    std::vector<PersonCandidate> cands{c};
    std::vector<Track> tracks(1);
    tracks[0].id = 1;
    tracks[0].matched = true;
    tracks[0].candidate_index = 0;
    fa.update(img, tracks, cands, intrinsics(img), 0.0);
    const double a0 = tracks[0].attention;
    // Head ROI now shows no skin at all (black): raw 0, smoothed a0·exp(−dt/T).
    cv::Mat black(img.size(), CV_8UC3, cv::Scalar::all(0));
    cands[0].face = false;
    fa.update(black, tracks, cands, intrinsics(img), 0.5);
    QVERIFY(std::abs(tracks[0].attention - a0 * std::exp(-1.0)) < 1e-9);
    // A predicted track keeps its value; a forgotten one has no evidence.
    tracks[0].matched = false;
    const double kept = tracks[0].attention;
    fa.update(black, tracks, cands, intrinsics(img), 0.6);
    QCOMPARE(tracks[0].attention, kept);
    fa.forget(1);
    QVERIFY(!fa.hasSkinModel(1));
    fa.update(black, tracks, cands, intrinsics(img), 0.7);
    QCOMPARE(tracks[0].attention, -1.0);
  }

  void faceTooFar_noModel_attentionUnknown() {
    cv::Mat img = cv::imread(kGrace);
    if (img.empty())
      HEED_MISSING_DATA("grace_hopper.jpg missing (Debian package python-matplotlib-data)");
    FaceAttention fa;
    PersonCandidate c;
    c.distance = 3.0;  // beyond build_max_distance 2.5 m
    c.face = true;
    c.face_rect = cv::Rect(149, 102, 229, 229);
    c.head_roi = cv::Rect(0, 0, img.cols, img.rows);
    std::vector<Track> tracks(1);
    tracks[0].matched = true;
    tracks[0].candidate_index = 0;
    fa.update(img, tracks, {c}, intrinsics(img), 0);
    QCOMPARE(tracks[0].attention, -1.0);
  }

  void darkFace_refusedWithReason() {
    cv::Mat img = cv::imread(kGrace);
    if (img.empty())
      HEED_MISSING_DATA("grace_hopper.jpg missing (Debian package python-matplotlib-data)");
    cv::Mat dark = img(cv::Rect(149, 102, 229, 229)) * 0.15;  // a face in a dark corridor
    auto m = SkinModel::fromFace(dark);
    QVERIFY(!m.ok());
    QVERIFY2(m.message().find("too dark") != std::string::npos, m.message().c_str());
    QVERIFY2(m.message().find("V < 50") != std::string::npos, m.message().c_str());
  }

  void saturatedFace_refusedWithReason() {
    cv::Mat img = cv::imread(kGrace);
    if (img.empty())
      HEED_MISSING_DATA("grace_hopper.jpg missing (Debian package python-matplotlib-data)");
    cv::Mat blown = img(cv::Rect(149, 102, 229, 229)) * 4.0;  // over-exposed: channels clip
    auto m = SkinModel::fromFace(blown);
    QVERIFY(!m.ok());
    QVERIFY2(m.message().find("saturated") != std::string::npos, m.message().c_str());
    cv::Mat white(50, 50, CV_8UC3, cv::Scalar::all(255));
    QVERIFY(SkinModel::fromFace(white).message().find("saturated") != std::string::npos);
    QVERIFY(SkinModel::fromFace(cv::Mat()).message().find("empty") != std::string::npos);
    QVERIFY(SkinModel::fromFace(cv::Mat(9, 9, CV_8UC1)).message().find("BGR") != std::string::npos);
  }

  void hueWrapsAtRed_medianAndDistance() {
    // A third of the pixels each at hue 350°, 0° and 10°: the median is red (0°), where a
    // linear median over [0, 360) would say 10° and a mean of the two halves 180° (cyan).
    const cv::Vec3b h350(150, 140, 200), h0(140, 140, 200), h10(140, 150, 200);
    cv::Mat face(40, 40, CV_8UC3);
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const int k = (x + y) % 3;
        face.at<cv::Vec3b>(y, x) = k == 0 ? h350 : k == 1 ? h0 : h10;
      }
    auto m = SkinModel::fromFace(face);
    QVERIFY(m.ok());
    QVERIFY2(m->hue() > 359.0 || m->hue() < 1.0, qPrintable(QString::number(m->hue())));
    QVERIFY(m->distance(355.0, m->saturation()) < 0.25);
    QVERIFY(m->distance(180.0, m->saturation()) > 2.5);
    QCOMPARE(m->countSkin(face, 0.4), 40 * 40);
  }

  void faceAttention_formula() {
    // A_img = 0.025 · 500 · 500 / 2² = 1562.5 px.
    QVERIFY(std::abs(faceAttention(781, 2.0, 500, 500, 0.025) - 781 / 1562.5) < 1e-12);
    QCOMPARE(faceAttention(5000, 2.0, 500, 500, 0.025), 1.0);  // capped
    QCOMPARE(faceAttention(0, 2.0, 500, 500, 0.025), 0.0);     // turned away: no skin, none
    QCOMPARE(faceAttention(100, 0.0, 500, 500, 0.025), 0.0);
    QCOMPARE(faceAttention(100, std::nan(""), 500, 500, 0.025), 0.0);
  }

  void options_invalid_messageSaysWhat() {
    FaceAttentionOptions o;
    o.face_area = 0;
    QVERIFY(o.validate().message().find("face_area") != std::string::npos);
    o = {};
    o.dark_limit = 300;
    QVERIFY(o.validate().message().find("dark_limit") != std::string::npos);
    o = {};
    o.smoothing = -1;
    QVERIFY(o.validate().message().find("smoothing") != std::string::npos);
    QVERIFY(!FaceAttention::create(o).ok());
  }
};

QTEST_APPLESS_MAIN(TestFaceAttention)
#include "tst_face_attention.moc"
