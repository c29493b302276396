// Halo labels (plan-view grid and track ids): the cached label looks like the one stroked as a
// path, on any background, and the cache stays bounded.
#include <QtTest>

#include <QImage>
#include <QPainter>

#include "widgets/halo_text.h"

using namespace heed::widgets;

namespace {

QImage canvas(QColor background) {
  QImage img(160, 48, QImage::Format_ARGB32_Premultiplied);
  img.fill(background);
  return img;
}

QImage drawn(bool cached, QColor background, const QString& text, QColor color) {
  QImage img = canvas(background);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  QFont f = p.font();
  f.setPixelSize(14);
  p.setFont(f);
  if (cached)
    drawHaloText(p, QPointF(12, 30), text, color);
  else
    drawHaloTextUncached(p, QPointF(12, 30), text, color);
  return img;
}

// Largest difference of any channel over the two images.
int maxChannelDifference(const QImage& a, const QImage& b) {
  int worst = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      worst = std::max({worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                        std::abs(qBlue(p) - qBlue(q))});
    }
  return worst;
}

int pixelsLike(const QImage& img, QColor c, int tolerance) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (std::abs(qRed(p) - c.red()) <= tolerance &&
          std::abs(qGreen(p) - c.green()) <= tolerance &&
          std::abs(qBlue(p) - c.blue()) <= tolerance)
        ++n;
    }
  return n;
}

// Pixels at most a third as bright as the background (the 200/255 dark halo over it).
int pixelsDarkerThan(const QImage& img, QColor background) {
  const int limit = qGray(background.rgb()) / 3 + 2;
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += qGray(img.pixel(x, y)) <= limit;
  return n;
}

}  // namespace

class TestHaloText : public QObject {
  Q_OBJECT
 private slots:
  void cachedLabel_looksLikeTheStrokedPath_onDarkAndBright() {
    for (const QColor bg : {QColor(40, 40, 44), QColor(253, 231, 37), QColor(68, 1, 84)}) {
      const QImage path = drawn(false, bg, "y −10 m", Qt::white);
      const QImage cached = drawn(true, bg, "y −10 m", Qt::white);
      // The label is there: white glyphs and a dark halo, where the background was.
      QVERIFY(pixelsLike(path, Qt::white, 8) > 40);
      QVERIFY(pixelsDarkerThan(path, bg) > 40);
      QVERIFY2(maxChannelDifference(path, cached) <= 6,
               qPrintable(QString("background %1: cached label differs by %2")
                              .arg(bg.name())
                              .arg(maxChannelDifference(path, cached))));
    }
  }

  void sameLabelAgain_isServedFromTheCache_andTheCacheStaysBounded() {
    (void)drawn(true, Qt::gray, "id 7", QColor(230, 120, 40));
    const int n = haloTextCacheSize();
    (void)drawn(true, Qt::gray, "id 7", QColor(230, 120, 40));
    QCOMPARE(haloTextCacheSize(), n);
    (void)drawn(true, Qt::gray, "id 7", QColor(40, 120, 230));  // another colour: a new label
    QCOMPARE(haloTextCacheSize(), n + 1);
    for (int i = 0; i < 3 * kHaloTextCacheSize; ++i) {
      (void)drawn(true, Qt::gray, QString::number(i), Qt::white);
      QVERIFY(haloTextCacheSize() <= kHaloTextCacheSize);
    }
  }
};

QTEST_MAIN(TestHaloText)
#include "tst_halo_text.moc"
