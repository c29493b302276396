// The camera view draws the image, each track's box in its colour with an interest bar, and a
// click on a person selects them.
#include <QtTest>

#include <QSignalSpy>

#include "widgets/camera_view.h"
#include "widgets/colormap.h"
#include "widgets/cv_image.h"
#include "widgets/track_palette.h"

using namespace heed::widgets;
using namespace heed::core;

namespace {
Track person(int id, cv::Rect box, double interest) {
  Track t;
  t.id = id;
  t.state = TrackState::Confirmed;
  t.bbox = box;
  t.base = {2.0, 0.0};
  t.interest = interest;
  t.matched = true;
  return t;
}
}  // namespace

class TestCameraView : public QObject {
  Q_OBJECT
 private slots:
  void toQImage_keepsBgrColours() {
    cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(255, 0, 0));  // blue in BGR
    const QImage img = toQImage(bgr);
    QCOMPARE(QColor(img.pixel(0, 0)), QColor(0, 0, 255));
    cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(77));
    QCOMPARE(qGray(toQImage(grey).pixel(1, 1)), 77);
  }

  void tracks_areBoxedInTheirColourWithAnInterestBar() {
    CameraView view;
    view.resize(640, 480);  // image 640×480: one widget pixel per image pixel
    view.setImage(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)));
    view.setPerception({}, {person(7, {100, 100, 80, 200}, 1.0)}, {});
    const QImage img = view.grab().toImage();
    // The box's left edge, half-way down.
    QCOMPARE(QColor(img.pixel(100, 200)).name(), trackColor(7).name());
    // The interest bar under the box is filled in the colormap's colour for interest 1.
    const QColor bar(img.pixel(140, 300 + 3 + 4));
    QCOMPARE(bar.name(), QColor(Colormap().highest()).name());
    // Inside the box the image shows through.
    QCOMPARE(QColor(img.pixel(140, 200)), QColor(128, 128, 128));
  }

  void personAtTheImageEdges_keepsLabelAndBarInView() {
    CameraView view;
    view.resize(640, 480);
    view.setImage(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)));
    view.setPerception({}, {person(2, {100, 0, 120, 480}, 1.0)}, {});  // top to bottom of the image
    const QImage img = view.grab().toImage();
    // The bar moved inside the box, above its bottom edge: find its top-colour fill.
    int filled = 0;
    for (int y = 400; y < 480; ++y)
      filled += QColor(img.pixel(150, y)).name() == QColor(Colormap().highest()).name();
    QVERIFY2(filled >= 5, qPrintable(QString::number(filled)));
    // The label sits inside the box's top, in the track colour.
    int label = 0;
    for (int y = 1; y < 25; ++y) label += QColor(img.pixel(110, y)).name() == trackColor(2).name();
    QVERIFY2(label >= 5, qPrintable(QString::number(label)));
  }

  void click_onAPerson_emitsTheTrackId() {
    CameraView view;
    view.resize(320, 240);  // the 640×480 image drawn at half size
    view.setImage(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0)));
    view.setPerception(
        {}, {person(3, {100, 100, 200, 300}, 0.4), person(5, {150, 150, 50, 100}, 0.8)}, {});
    QSignalSpy spy(&view, &CameraView::personSelected);
    QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(60, 60));  // image (120, 120): only #3
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(0).toInt(), 3);
    QTest::mouseClick(&view, Qt::LeftButton, {},
                      QPoint(85, 100));  // image (170, 200): #5 is smaller
    QCOMPARE(spy.takeFirst().at(0).toInt(), 5);
    QCOMPARE(view.selectedPerson(), 5);
    QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(300, 20));  // nobody there
    QCOMPARE(spy.count(), 0);
  }

  void untrackedCandidate_andVerifiedFace_areDrawn() {
    CameraView view;
    view.resize(640, 480);
    view.setImage(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0)));
    PersonCandidate c;
    c.bbox = {300, 50, 100, 300};
    c.face = true;
    c.face_rect = {330, 60, 40, 40};
    view.setPerception({c}, {}, {});
    const QImage img = view.grab().toImage();
    QCOMPARE(QColor(img.pixel(330, 80)).green() > 200, true);  // the face box's left edge
    // The untracked candidate's box is dashed: bright and dark stretches along its left edge.
    int bright = 0, dark = 0;
    for (int y = 120; y < 340; ++y) (QColor(img.pixel(300, y)).lightness() > 80 ? bright : dark)++;
    QVERIFY2(bright > 40 && dark > 40,
             qPrintable(QStringLiteral("%1 bright, %2 dark").arg(bright).arg(dark)));
  }
};

QTEST_MAIN(TestCameraView)
#include "tst_camera_view.moc"
