// RoiResampler, the face verifier's allocation-free ROI scaling: the same image as
// cv::resize (INTER_LINEAR up, INTER_AREA down) to within one grey level, on a real photo,
// and no allocation once its tables are sized.
#include <QtTest>

#include <cstdint>
#include <cstdlib>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/common/allocation_counter.h"
#include "core/faces/roi_resampler.h"
#include "support/test_data.h"

using heed::core::RoiResampler;

namespace {
// A grey photo with a face: Debian's python3-skimage astronaut.
constexpr const char* kPhoto = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";
cv::Mat photo() { return cv::imread(kPhoto, cv::IMREAD_GRAYSCALE); }
}  // namespace

class TstRoiResampler : public QObject {
  Q_OBJECT
 private slots:
  void resize_headRois_matchesOpenCvWithinOneLevel_data() {
    QTest::addColumn<double>("factor");
    for (double f : {0.3, 0.5, 0.62, 0.8, 1.25, 2.0, 2.7, 4.0})
      QTest::newRow(qPrintable(QString::number(f))) << f;
  }
  void resize_headRois_matchesOpenCvWithinOneLevel() {
    QFETCH(double, factor);
    const cv::Mat img = photo();
    if (img.empty()) HEED_MISSING_DATA("astronaut.png not found (install python3-skimage)");
    RoiResampler r;
    for (const cv::Rect roi :
         {cv::Rect(180, 40, 60, 70), cv::Rect(0, 0, 33, 41), cv::Rect(10, 100, 128, 96),
          cv::Rect(img.cols - 23, img.rows - 17, 23, 17)}) {
      const cv::Mat src = img(roi);
      cv::Mat expected;
      cv::resize(src, expected, cv::Size(), factor, factor,
                 factor > 1 ? cv::INTER_LINEAR : cv::INTER_AREA);
      cv::Mat got(RoiResampler::scaledSize(src.size(), factor), CV_8UC1);
      QCOMPARE(got.size(), expected.size());
      r.resize(src, got, factor);
      const double diff = cv::norm(got, expected, cv::NORM_INF);
      QVERIFY2(diff <= 1.0, qPrintable(QString("max difference %1 grey levels for ROI %2x%3")
                                           .arg(diff)
                                           .arg(roi.width)
                                           .arg(roi.height)));
    }
  }

  void resize_repeatedRois_allocatesNothing() {
    const cv::Mat img = photo();
    if (img.empty()) HEED_MISSING_DATA("astronaut.png not found (install python3-skimage)");
    RoiResampler r;
    cv::Mat store(480, 480, CV_8UC1);
    const heed::app::AllocationScope allocations;
    for (int i = 0; i < 200; ++i) {
      const int w = 20 + (i * 7) % 80, h = 24 + (i * 11) % 90;
      const double factor = 0.4 + (i % 9) * 0.4;
      const cv::Mat src = img(cv::Rect(i % 50, i % 40, w, h));
      cv::Mat view = store(cv::Rect(cv::Point(0, 0), RoiResampler::scaledSize(src.size(), factor)));
      r.resize(src, view, factor);
    }
    QCOMPARE(allocations.count().allocations, std::uint64_t{0});
  }
};

QTEST_APPLESS_MAIN(TstRoiResampler)
#include "tst_roi_resampler.moc"
