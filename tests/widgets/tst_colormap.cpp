// Colormaps, colour bar ticks: the tables are matplotlib's, values map to the right ends.
#include <QtTest>

#include "widgets/color_bar.h"
#include "widgets/colormap.h"

using namespace heed::widgets;

class TestColormap : public QObject {
  Q_OBJECT
 private slots:
  void viridis_ends_areMatplotlibs() {
    const Colormap v(ColormapKind::Viridis);
    QCOMPARE(v.lowest(), qRgb(0x44, 0x01, 0x54));
    QCOMPARE(v.highest(), qRgb(0xfd, 0xe7, 0x25));
    const Colormap i(ColormapKind::Inferno);
    QCOMPARE(i.lowest(), qRgb(0x00, 0x00, 0x04));
    QCOMPARE(i.highest(), qRgb(0xfc, 0xff, 0xa4));
  }

  void at_outsideOrNaN_clampsToTheEnds() {
    const Colormap v;
    QCOMPARE(v.at(-3), v.lowest());
    QCOMPARE(v.at(7), v.highest());
    QCOMPARE(v.at(std::nan("")), v.lowest());
    QCOMPARE(v.at(0.5), v.entry(128));
  }

  void colorize_mapsLoAndHiToTheEnds() {
    cv::Mat m = (cv::Mat_<float>(1, 4) << 1.0f, 2.0f, 3.0f, 9.0f);
    const Colormap v;
    const QImage img = colorize(m, v, 1.0, 3.0);
    QCOMPARE(img.size(), QSize(4, 1));
    QCOMPARE(img.pixel(0, 0), v.lowest());
    QCOMPARE(img.pixel(1, 0), v.entry(128));
    QCOMPARE(img.pixel(2, 0), v.highest());
    QCOMPARE(img.pixel(3, 0), v.highest());  // above hi: clamped
  }

  void colorizeInto_flipsRowsAndReusesThePixelsOfTheSameSize() {
    cv::Mat m = (cv::Mat_<float>(2, 2) << 1.0f, 1.0f, 3.0f, 3.0f);
    const Colormap v;
    QImage img;
    colorizeInto(img, m, v, 1.0, 3.0, true);
    QCOMPARE(img.size(), QSize(2, 2));
    QCOMPARE(img.pixel(0, 0), v.highest());  // map row 1 at the top
    QCOMPARE(img.pixel(1, 1), v.lowest());
    const uchar* pixels = img.constBits();
    m.setTo(2.0f);
    colorizeInto(img, m, v, 1.0, 3.0, true);
    QCOMPARE(img.constBits(), pixels);  // the next frame writes the same pixels
    QCOMPARE(img.pixel(0, 0), v.entry(128));
    // A copy still held (a frame being painted) keeps its colours.
    const QImage held = img;
    m.setTo(3.0f);
    colorizeInto(img, m, v, 1.0, 3.0, true);
    QCOMPARE(held.pixel(0, 0), v.entry(128));
    QCOMPARE(img.pixel(0, 0), v.highest());
    colorizeInto(img, cv::Mat(), v, 1.0, 3.0);
    QVERIFY(img.isNull());
  }

  void finiteRange_skipsNaNAndWidensConstantMaps() {
    cv::Mat m = (cv::Mat_<float>(1, 3) << std::nanf(""), 2.0f, 5.0f);
    const ValueRange r = finiteRange(m);
    QCOMPARE(r.lo, 2.0);
    QCOMPARE(r.hi, 5.0);
    const ValueRange c = finiteRange(cv::Mat(2, 2, CV_32FC1, cv::Scalar(4.0)), 0.5);
    QCOMPARE(c.lo, 4.0);
    QCOMPARE(c.hi, 4.5);
  }

  void niceTicks_useOneTwoFiveSteps() {
    const auto t = niceTicks(0.0, 1.0, 6);
    QCOMPARE(t.size(), size_t(6));
    QCOMPARE(t[1], 0.2);
    const auto h = niceTicks(0.5, 2.3, 5);
    QCOMPARE(h.front(), 0.5);
    QVERIFY(h.back() <= 2.3);
    QCOMPARE(tickText(-0.5, 0.5), QStringLiteral("−0.5"));
    QCOMPARE(tickText(2.0, 1.0), QStringLiteral("2"));
  }
};

QTEST_MAIN(TestColormap)
#include "tst_colormap.moc"
