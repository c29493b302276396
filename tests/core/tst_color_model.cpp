// HSV colour model (core/README.md §6): known colours land in the right bins, grey and dark pixels
// in the grey bins, the histogram sums to 1, Bhattacharyya behaves as a distance in [0, 1].
#include <QtTest>

#include <cmath>
#include <random>

#include "core/color/color_model.h"

using namespace heed::core;

namespace {
cv::Mat patch(int b, int g, int r) { return cv::Mat(10, 12, CV_8UC3, cv::Scalar(b, g, r)); }
int argmax(const ColorModel& m) {
  return int(std::max_element(m.bins.begin(), m.bins.end()) - m.bins.begin());
}
double sum(const ColorModel& m) {
  double s = 0;
  for (float b : m.bins) s += b;
  return s;
}
}  // namespace

class TestColorModel : public QObject {
  Q_OBJECT

 private slots:
  void knownColour_landsInItsBin_data() {
    QTest::addColumn<int>("b");
    QTest::addColumn<int>("g");
    QTest::addColumn<int>("r");
    QTest::addColumn<int>("bin");
    // 8 hue bins of 45°, 8 saturation bins over [0.1, 1], then 8 grey bins by value.
    QTest::newRow("red") << 0 << 0 << 255 << (0 * 8 + 7);
    QTest::newRow("yellow 60deg") << 0 << 255 << 255 << (1 * 8 + 7);
    QTest::newRow("green 120deg") << 0 << 255 << 0 << (2 * 8 + 7);
    QTest::newRow("cyan 180deg") << 255 << 255 << 0 << (4 * 8 + 7);
    QTest::newRow("blue 240deg") << 255 << 0 << 0 << (5 * 8 + 7);
    QTest::newRow("magenta 300deg") << 255 << 0 << 255 << (6 * 8 + 7);
    QTest::newRow("pale red S=0.5") << 128 << 128 << 255 << (0 * 8 + 3);  // (0.498-0.1)/0.1125
    QTest::newRow("orange 30deg") << 0 << 128 << 255 << (0 * 8 + 7);
    QTest::newRow("black") << 0 << 0 << 0 << (64 + 0);
    QTest::newRow("mid grey") << 128 << 128 << 128 << (64 + 4);
    QTest::newRow("white") << 255 << 255 << 255 << (64 + 7);
    QTest::newRow("dark red V<0.2") << 0 << 0 << 40 << (64 + 1);
    QTest::newRow("greyish S<0.1") << 200 << 200 << 210 << (64 + 6);
  }
  void knownColour_landsInItsBin() {
    QFETCH(int, b);
    QFETCH(int, g);
    QFETCH(int, r);
    QFETCH(int, bin);
    ColorModelOptions o;
    QVERIFY(o.validate().ok());
    ColorModel m;
    computeColorModel(patch(b, g, r), cv::Mat(), o, m);
    QCOMPARE(int(m.bins.size()), 8 * 8 + 8);
    QCOMPARE(argmax(m), bin);
    QCOMPARE(m.bins[size_t(bin)], 1.0f);
  }

  void randomImage_sumsToOne_andReusesStorage() {
    cv::Mat img(40, 30, CV_8UC3);
    cv::randu(img, 0, 256);
    ColorModelOptions o;
    ColorModel m;
    computeColorModel(img, cv::Mat(), o, m);
    QVERIFY(std::abs(sum(m) - 1.0) < 1e-5);
    const float* before = m.bins.data();
    cv::randu(img, 0, 256);
    computeColorModel(img, cv::Mat(), o, m);
    QCOMPARE(m.bins.data(), before);  // no reallocation once sized
    QVERIFY(std::abs(sum(m) - 1.0) < 1e-5);
  }

  void mask_onlyMaskedPixelsCount() {
    cv::Mat img(10, 20, CV_8UC3, cv::Scalar(0, 0, 255));        // red
    img(cv::Rect(10, 0, 10, 10)).setTo(cv::Scalar(255, 0, 0));  // right half blue
    cv::Mat mask(10, 20, CV_8UC1, cv::Scalar(0));
    mask(cv::Rect(10, 0, 10, 10)).setTo(255);
    mask.at<std::uint8_t>(0, 0) = 255;  // and one red pixel
    ColorModel m;
    computeColorModel(img, mask, {}, m);
    QCOMPARE(argmax(m), 5 * 8 + 7);
    QVERIFY(std::abs(m.bins[7] - 1.0f / 101.0f) < 1e-6f);
    // Nothing masked in: no model (empty), distance 1.
    mask.setTo(0);
    computeColorModel(img, mask, {}, m);
    QVERIFY(m.empty());
  }

  void badInput_givesEmptyModel() {
    ColorModel m;
    computeColorModel(cv::Mat(), cv::Mat(), {}, m);
    QVERIFY(m.empty());
    computeColorModel(cv::Mat(5, 5, CV_32FC3), cv::Mat(), {}, m);
    QVERIFY(m.empty());
    computeColorModel(patch(1, 2, 3), cv::Mat(3, 3, CV_8UC1), {}, m);  // mask of wrong size
    QVERIFY(m.empty());
  }

  void bhattacharyya_identicalZero_disjointOne_symmetric() {
    ColorModel red, blue, mix, a, b;
    computeColorModel(patch(0, 0, 255), cv::Mat(), {}, red);
    computeColorModel(patch(255, 0, 0), cv::Mat(), {}, blue);
    QCOMPARE(bhattacharyya(red, red), 0.0);
    QCOMPARE(bhattacharyya(red, blue), 1.0);
    cv::Mat img(10, 10, CV_8UC3, cv::Scalar(0, 0, 255));
    img(cv::Rect(0, 0, 5, 10)).setTo(cv::Scalar(255, 0, 0));
    computeColorModel(img, cv::Mat(), {}, mix);
    // Half red: BC = sqrt(0.5·1) → B = sqrt(1 − 0.7071).
    QVERIFY(std::abs(bhattacharyya(red, mix) - std::sqrt(1.0 - std::sqrt(0.5))) < 1e-6);
    std::mt19937 rng(7);
    for (int i = 0; i < 20; ++i) {
      cv::Mat x(8, 8, CV_8UC3), y(8, 8, CV_8UC3);
      cv::randu(x, 0, 256);
      cv::randu(y, 0, 256);
      computeColorModel(x, cv::Mat(), {}, a);
      computeColorModel(y, cv::Mat(), {}, b);
      const double d = bhattacharyya(a, b);
      QVERIFY(d >= 0 && d <= 1);
      QCOMPARE(d, bhattacharyya(b, a));
      QVERIFY(bhattacharyya(a, a) < 1e-3);
    }
    QCOMPARE(bhattacharyya(ColorModel{}, red), 1.0);
  }

  void blend_isConvexAndNormalised() {
    ColorModel p, q;
    computeColorModel(patch(0, 0, 255), cv::Mat(), {}, p);
    computeColorModel(patch(255, 0, 0), cv::Mat(), {}, q);
    blendColorModel(p, q, 0.1);
    QVERIFY(std::abs(p.bins[7] - 0.9f) < 1e-6f);
    QVERIFY(std::abs(p.bins[47] - 0.1f) < 1e-6f);
    QVERIFY(std::abs(sum(p) - 1.0) < 1e-6);
    ColorModel empty;
    blendColorModel(empty, q, 0.1);  // no model yet: takes q
    QCOMPARE(empty.bins, q.bins);
  }

  void options_invalid_messageSaysWhat() {
    ColorModelOptions o;
    o.hue_bins = 0;
    QVERIFY(o.validate().message().find("hue_bins") != std::string::npos);
    o = {};
    o.update_rate = 1.5;
    QVERIFY(o.validate().message().find("update_rate") != std::string::npos);
    o = {};
    o.min_value = 300;
    QVERIFY(o.validate().message().find("min_value") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestColorModel)
#include "tst_color_model.moc"
