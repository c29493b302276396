// Stereo stage on the real Middlebury "Motorcycle" pair: disparity quality against the
// ground truth and against plain OpenCV SGBM with the same settings, metric reprojection of
// the ground truth, both working sizes, and bad input.
#include <QtTest>

#include <cmath>
#include <cstring>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry/camera_model.h"
#include "core/io/pfm_image.h"
#include "core/stereo/stereo_matcher.h"
#include "support/test_data.h"

using namespace heed::core;

namespace {
struct Pair {
  cv::Mat left, right, gt;
  StereoCalibration calib;
  int ndisp = 0;
};

bool loadPair(Pair& p) {
  const std::string dir = std::string(HEED_SHARED_DATA) + "/stereo/motorcycle/";
  p.left = cv::imread(dir + "left.png", cv::IMREAD_COLOR);
  p.right = cv::imread(dir + "right.png", cv::IMREAD_COLOR);
  auto gt = readPfm(dir + "disp0GT.pfm");
  auto c = loadMiddleburyCalib(dir + "calib.txt");
  if (p.left.empty() || p.right.empty() || !gt || !c) return false;
  p.gt = *gt;
  p.calib = c->calib;
  p.ndisp = c->ndisp;
  return true;
}

// Bad-2px rate (%) over the pixels with a finite ground truth: a pixel is bad when the
// estimate is missing or more than 2 px off.
// The baseline, built the way a user of OpenCV writes it, with heed's default settings spelled
// out here (not taken from heed's code): P1 = 8·channels·block², P2 = 32·channels·block².
cv::Ptr<cv::StereoSGBM> plainSgbm(int num_disparities, int channels) {
  const int block = 5;
  return cv::StereoSGBM::create(/*minDisparity*/ 0, num_disparities, block,
                                /*P1*/ 8 * channels * block * block,
                                /*P2*/ 32 * channels * block * block, /*disp12MaxDiff*/ 1,
                                /*preFilterCap*/ 63, /*uniquenessRatio*/ 10,
                                /*speckleWindowSize*/ 100, /*speckleRange*/ 2,
                                cv::StereoSGBM::MODE_SGBM);
}

double bad2(const cv::Mat& disp16, const cv::Mat& gt, double* valid_fraction = nullptr) {
  long total = 0, bad = 0, have = 0;
  for (int v = 0; v < gt.rows; ++v)
    for (int u = 0; u < gt.cols; ++u) {
      const float g = gt.at<float>(v, u);
      if (!std::isfinite(g)) continue;
      ++total;
      const short d = disp16.at<short>(v, u);
      if (d < 0) {
        ++bad;
        continue;
      }
      ++have;
      if (std::abs(d / 16.0 - g) > 2.0) ++bad;
    }
  if (valid_fraction) *valid_fraction = total ? static_cast<double>(have) / total : 0;
  return total ? 100.0 * bad / total : 100.0;
}

// The pair scaled to w×h with its calibration and ground truth (scaled along x and y).
Pair scaled(const Pair& p, int w, int h) {
  Pair s;
  const double sx = static_cast<double>(w) / p.left.cols, sy = static_cast<double>(h) / p.left.rows;
  cv::resize(p.left, s.left, {w, h}, 0, 0, cv::INTER_AREA);
  cv::resize(p.right, s.right, {w, h}, 0, 0, cv::INTER_AREA);
  cv::resize(p.gt, s.gt, {w, h}, 0, 0, cv::INTER_NEAREST);
  s.gt *= sx;
  s.calib = p.calib;
  s.calib.left.fx *= sx;
  s.calib.left.cx = (p.calib.left.cx + 0.5) * sx - 0.5;
  s.calib.left.fy *= sy;
  s.calib.left.cy = (p.calib.left.cy + 0.5) * sy - 0.5;
  s.calib.left.width = w;
  s.calib.left.height = h;
  s.calib.doffs *= sx;
  s.ndisp = static_cast<int>(std::ceil(p.ndisp * sx / 16.0)) * 16;
  return s;
}
}  // namespace

class TestStereo : public QObject {
  Q_OBJECT
  Pair pair_;
  bool have_ = false;

 private slots:
  void initTestCase() { have_ = loadPair(pair_); }

  void motorcycle_bad2px_withinOnePointOfPlainSgbm() {
    if (!have_) HEED_MISSING_DATA("HEED_SHARED_DATA/stereo/motorcycle is absent or unreadable");
    StereoOptions o;
    o.num_disparities = pair_.ndisp;
    o.pad_left = 0;  // as plain SGBM (the padding has its own test below)
    auto m = StereoMatcher::create(o);
    QVERIFY(m.ok());
    cv::Mat ours;
    QVERIFY(m->computeDisparity(pair_.left, pair_.right, ours).ok());
    // Plain OpenCV, the way a user calls it on the colour images, same settings.
    cv::Mat plain_colour, plain_grey, gl, gr;
    plainSgbm(o.num_disparities, 3)->compute(pair_.left, pair_.right, plain_colour);
    cv::cvtColor(pair_.left, gl, cv::COLOR_BGR2GRAY);
    cv::cvtColor(pair_.right, gr, cv::COLOR_BGR2GRAY);
    plainSgbm(o.num_disparities, 1)->compute(gl, gr, plain_grey);
    double valid = 0;
    const double b_ours = bad2(ours, pair_.gt, &valid);
    const double b_colour = bad2(plain_colour, pair_.gt);
    const double b_grey = bad2(plain_grey, pair_.gt);
    qInfo(
        "motorcycle 741x500, ndisp %d, block %d: bad-2px ours %.2f%% (%.1f%% of GT pixels "
        "matched), plain SGBM colour %.2f%%, plain SGBM grey %.2f%%",
        o.num_disparities, o.block_size, b_ours, 100 * valid, b_colour, b_grey);
    QVERIFY2(std::abs(b_ours - b_colour) <= 1.0, "more than 1 point from plain SGBM");
    QCOMPARE(b_ours, b_grey);  // the stage is SGBM on grey, nothing hidden
    QVERIFY(b_ours < 30.0);
    // The faster 3-path mode, offered as an option, against the default with the same settings.
    StereoOptions three = o;
    three.mode = SgbmMode::Sgbm3Way;
    auto m3 = StereoMatcher::create(three);
    QVERIFY(m3.ok());
    cv::Mat ours3;
    QVERIFY(m3->computeDisparity(pair_.left, pair_.right, ours3).ok());
    const double b_three = bad2(ours3, pair_.gt);
    qInfo("3-path mode: bad-2px %.2f%% (default 5-path %.2f%%)", b_three, b_ours);
    QVERIFY2(std::abs(b_ours - b_three) <= 1.0, "3-path mode more than 1 point from 5-path");
  }

  // SGBM leaves the leftmost num_disparities columns without disparity; black columns put to
  // the left of the pair give them disparities, checked against Middlebury's ground truth.
  void motorcycle_padLeft_givesTheLeftColumnsDisparities() {
    if (!have_) HEED_MISSING_DATA("HEED_SHARED_DATA/stereo/motorcycle is absent or unreadable");
    const int nd = pair_.ndisp, w = pair_.left.cols, h = pair_.left.rows;
    auto disparity = [&](int pad) {
      StereoOptions o;
      o.num_disparities = nd;
      o.pad_left = pad;
      auto m = StereoMatcher::create(o);
      cv::Mat d;
      if (!m.ok() || !m->computeDisparity(pair_.left, pair_.right, d).ok()) return cv::Mat();
      return d;
    };
    const cv::Mat none = disparity(0), full = disparity(nd), automatic = disparity(-1);
    QVERIFY(!none.empty() && !full.empty() && !automatic.empty());
    QCOMPARE(full.size(), pair_.left.size());
    const cv::Rect strip(0, 0, nd, h), rest(nd, 0, w - nd, h);
    double valid_none = 0, valid_full = 0, valid_auto = 0;
    const double strip_none = bad2(none(strip), pair_.gt(strip), &valid_none);
    const double strip_full = bad2(full(strip), pair_.gt(strip), &valid_full);
    const double strip_auto = bad2(automatic(strip), pair_.gt(strip), &valid_auto);
    const double rest_none = bad2(none(rest), pair_.gt(rest)),
                 rest_full = bad2(full(rest), pair_.gt(rest));
    const double all_none = bad2(none, pair_.gt), all_full = bad2(full, pair_.gt),
                 all_auto = bad2(automatic, pair_.gt);
    qInfo(
        "left %d columns: matched %.1f%% / %.1f%% / %.1f%% of GT pixels, bad-2px %.1f%% / %.1f%% / "
        "%.1f%% (no pad / pad %d / pad %d); the rest bad-2px %.2f%% / %.2f%%; whole image %.2f%% / "
        "%.2f%% / %.2f%%",
        nd, 100 * valid_none, 100 * valid_full, 100 * valid_auto, strip_none, strip_full,
        strip_auto, nd, nd / 2, rest_none, rest_full, all_none, all_full, all_auto);
    QVERIFY(valid_none < 0.01);  // SGBM's own blind strip
    QVERIFY(valid_full > 0.5);
    QVERIFY(valid_auto > valid_none);
    QVERIFY(strip_full < strip_none - 30);
    QVERIFY(std::abs(rest_full - rest_none) <= 1.0);  // the rest of the image is as before
    QVERIFY(all_full < all_none && all_auto < all_none);
  }

  void motorcycle_groundTruthReprojection_matchesFormula() {
    if (!have_) HEED_MISSING_DATA("HEED_SHARED_DATA/stereo/motorcycle is absent or unreadable");
    const auto& c = pair_.calib;
    cv::Mat pts;
    StereoMatcher::disparityToPoints(pair_.gt, c, pts);
    // OpenCV's own reprojection with the equivalent Q (cx_right = cx_left + doffs).
    cv::Mat q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -c.left.cx, 0, 1, 0, -c.left.cy, 0, 0, 0,
                 c.left.fx, 0, 0, 1.0 / c.baseline, c.doffs / c.baseline);
    cv::Mat cvpts;
    cv::reprojectImageTo3D(pair_.gt, cvpts, q, false, CV_32F);
    double worst = 0, worst_cv = 0;
    long n = 0;
    for (int v = 0; v < pair_.gt.rows; ++v)
      for (int u = 0; u < pair_.gt.cols; ++u) {
        const float d = pair_.gt.at<float>(v, u);
        if (!std::isfinite(d)) {
          QVERIFY(std::isnan(pts.at<cv::Vec3f>(v, u)[2]));
          continue;
        }
        const double z = c.left.fx * c.baseline / (d + c.doffs);
        const double x = (u - c.left.cx) * z / c.left.fx, y = (v - c.left.cy) * z / c.left.fy;
        const cv::Vec3f p = pts.at<cv::Vec3f>(v, u);
        const double scale = std::sqrt(x * x + y * y + z * z);
        worst = std::max({worst, std::abs(p[0] - x) / scale, std::abs(p[1] - y) / scale,
                          std::abs(p[2] - z) / z});
        const cv::Vec3f o = cvpts.at<cv::Vec3f>(v, u);
        worst_cv = std::max(worst_cv, std::abs(o[2] - z) / z);
        ++n;
      }
    qInfo("reprojected %ld ground-truth pixels: worst relative error %.2e (OpenCV Q: %.2e)", n,
          worst, worst_cv);
    QVERIFY(n > 300000);
    QVERIFY(worst <= 1e-6);
    QVERIFY(worst_cv <= 1e-5);
  }

  void workingSizes_320x240and640x480_giveMetricDepth_data() {
    QTest::addColumn<int>("w");
    QTest::addColumn<int>("h");
    QTest::newRow("320x240") << 320 << 240;
    QTest::newRow("640x480") << 640 << 480;
  }
  void workingSizes_320x240and640x480_giveMetricDepth() {
    if (!have_) HEED_MISSING_DATA("HEED_SHARED_DATA/stereo/motorcycle is absent or unreadable");
    QFETCH(int, w);
    QFETCH(int, h);
    const Pair s = scaled(pair_, w, h);
    StereoOptions o;
    o.num_disparities = s.ndisp;
    auto m = StereoMatcher::create(o);
    QVERIFY(m.ok());
    cv::Mat depth;
    QVERIFY(m->computeDepth(s.left, s.right, s.calib, depth).ok());
    QCOMPARE(depth.size(), cv::Size(w, h));
    cv::Mat plain, gl, gr;
    cv::cvtColor(s.left, gl, cv::COLOR_BGR2GRAY);
    cv::cvtColor(s.right, gr, cv::COLOR_BGR2GRAY);
    plainSgbm(o.num_disparities, 3)->compute(s.left, s.right, plain);
    const double b_ours = bad2(m->disparity(), s.gt), b_plain = bad2(plain, s.gt);
    std::vector<double> rel;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const float g = s.gt.at<float>(v, u), z = depth.at<float>(v, u);
        if (std::isfinite(g) && std::isfinite(z))
          rel.push_back(std::abs(z - s.calib.depthFromDisparity(g)) /
                        s.calib.depthFromDisparity(g));
      }
    std::nth_element(rel.begin(), rel.begin() + rel.size() / 2, rel.end());
    qInfo("%dx%d: bad-2px ours %.2f%%, plain SGBM %.2f%%, median depth error %.2f%% over %zu px", w,
          h, b_ours, b_plain, 100 * rel[rel.size() / 2], rel.size());
    // No worse than plain SGBM (better by the left columns the default padding fills).
    QVERIFY(b_ours <= b_plain + 1.0);
    // The stage's looked-up depth is the formula's, bit for bit (NaN where invalid).
    cv::Mat formula;
    StereoMatcher::disparityToDepth(m->disparity(), s.calib, formula, o.min_disparity);
    long differ = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const float a = depth.at<float>(v, u), b = formula.at<float>(v, u);
        if (!(a == b || (std::isnan(a) && std::isnan(b)))) ++differ;
      }
    QCOMPARE(differ, 0L);
    // A second calibration through the same matcher is not served stale depths.
    Pair wider = s;
    wider.calib.baseline *= 2;
    cv::Mat depth2;
    QVERIFY(m->computeDepth(s.left, s.right, wider.calib, depth2).ok());
    StereoMatcher::disparityToDepth(m->disparity(), wider.calib, formula, o.min_disparity);
    QCOMPARE(cv::norm(depth2, formula, cv::NORM_INF, depth2 == depth2), 0.0);
    QVERIFY(rel.size() > static_cast<size_t>(w * h / 2));
    QVERIFY(rel[rel.size() / 2] < 0.05);
  }

  // heed's own PFM reader gives the very floats OpenCV's decoder does (infinities included).
  void pfmReader_motorcycleGroundTruth_equalsOpenCvsDecoding() {
    const std::string path = std::string(HEED_SHARED_DATA) + "/stereo/motorcycle/disp0GT.pfm";
    const cv::Mat ref = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (ref.empty()) HEED_MISSING_DATA("shared data missing: stereo/motorcycle");
    auto mine = readPfm(path);
    QVERIFY2(mine.ok(), mine.ok() ? "" : mine.message().c_str());
    QCOMPARE(mine->size(), ref.size());
    QCOMPARE(mine->type(), ref.type());
    for (int r = 0; r < ref.rows; ++r)
      QVERIFY(std::memcmp(mine->ptr(r), ref.ptr(r), ref.cols * ref.elemSize()) == 0);
    auto bad = decodePfm("Pf\n640 480\n-1\n" + std::string(100, '\0'), "short.pfm");
    QVERIFY(!bad.ok());
    QVERIFY2(bad.message().find("claims 640x480") != std::string::npos, bad.message().c_str());
  }

  void badInput_saysWhatIsWrong() {
    auto m = StereoMatcher::create({});
    QVERIFY(m.ok());
    cv::Mat d, grey(240, 320, CV_8UC1, cv::Scalar(0));
    auto empty = m->computeDisparity(cv::Mat(), grey, d);
    QVERIFY(!empty.ok() && empty.message().find("left image is empty") != std::string::npos);
    auto size = m->computeDisparity(grey, cv::Mat(200, 320, CV_8UC1, cv::Scalar(0)), d);
    QVERIFY(!size.ok() && size.message().find("differ in size") != std::string::npos);
    auto type = m->computeDisparity(cv::Mat(240, 320, CV_32FC1, cv::Scalar(0)), grey, d);
    QVERIFY(!type.ok() && type.message().find("8-bit") != std::string::npos);
    auto narrow = m->computeDisparity(cv::Mat(240, 40, CV_8UC1), cv::Mat(240, 40, CV_8UC1), d);
    QVERIFY(!narrow.ok() && narrow.message().find("wider") != std::string::npos);
    // The next good pair works.
    QVERIFY(m->computeDisparity(grey, grey, d).ok());
    QCOMPARE(d.size(), grey.size());
  }

  void options_invalid_areRefusedWithReason() {
    StereoOptions o;
    o.num_disparities = 50;
    auto a = StereoMatcher::create(o);
    QVERIFY(!a.ok() && a.message().find("multiple of 16") != std::string::npos);
    o = {};
    o.block_size = 4;
    auto b = StereoMatcher::create(o);
    QVERIFY(!b.ok() && b.message().find("block_size") != std::string::npos);
    o = {};
    o.p1 = 100;
    o.p2 = 50;
    auto c = StereoMatcher::create(o);
    QVERIFY(!c.ok() && c.message().find("p2") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestStereo)
#include "tst_stereo.moc"
