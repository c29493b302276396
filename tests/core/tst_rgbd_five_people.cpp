// The RGB-D path on the real Kinect frame of five people walking away down a corridor (PCL's
// five_people.pcd): exactly five candidates, one per person (meta.yaml's rough positions,
// ±0.3 m), none on the left wall / notice board, no faces (their backs are turned). Two of
// them walk less than 0.4 m apart: the 0.6 m suppression region alone merges them.
#include <QtTest>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/frames.h"
#include "core/io/rgbd_camera_file.h"
#include "core/pipeline/perception_pipeline.h"
#include "support/resources.h"
#include "support/test_data.h"

using namespace heed::core;

namespace {
struct Reference {
  Eigen::Vector2d base;  // foot position in base_link
  int u0, u1;            // pixel extent of the head points
};

struct FivePeople {
  SensorFrame frame;
  std::vector<Reference> people;
  Eigen::Vector2d wall;
};

bool load(FivePeople& d, QString& why) {
  const std::string dir = std::string(HEED_SHARED_DATA) + "/rgbd/five_people/";
  auto frame = loadRgbdFrame(dir + "color.png", dir + "depth.png", dir + "meta.yaml");
  if (!frame) return why = QString::fromStdString(frame.message()), false;
  if (frame->depth.type() != CV_16UC1) return why = "depth.png is not 16-bit", false;
  if (!frame->has_camera_pose) return why = "meta.yaml has no ground plane", false;
  d.frame = std::move(*frame);
  const SensorFrame& f = d.frame;
  const Eigen::Vector4d plane = *readRgbdCameraFile(dir + "meta.yaml")->ground_plane;
  // The reference positions are this data set's own, not part of the camera file.
  cv::FileStorage fs(dir + "meta.yaml", cv::FileStorage::READ);
  for (const auto& p : fs["reference_people_approx"]) {
    std::vector<double> foot, u;
    p["foot_xyz"] >> foot;
    p["u"] >> u;
    const Eigen::Vector3d b = f.camera_to_base * Eigen::Vector3d(foot[0], foot[1], foot[2]);
    d.people.push_back({b.head<2>(), static_cast<int>(u[0]), static_cast<int>(u[1])});
  }
  // The wall / notice board at camera x ≈ −1.8 m, z ≈ 3.4 m, on the floor.
  const auto& n = plane;
  const double y = -(n[0] * -1.8 + n[2] * 3.4 + n[3]) / n[1];
  d.wall = (f.camera_to_base * Eigen::Vector3d(-1.8, y, 3.4)).head<2>();
  return d.people.size() == 5 || (why = "meta.yaml lists no five reference people", false);
}

PerceptionOptions options(bool separate_heads) {
  PerceptionOptions o;
  o.interest_file = heed::test::interestFll();
  // The frame reaches 9.8 m: map all of it, not only the default 6 m.
  o.plan_view.grid.x_max = 10.0;
  o.plan_view.z_max = 10.0;
  o.candidates.separate_heads = separate_heads;
  return o;
}
}  // namespace

class TestRgbdFivePeople : public QObject {
  Q_OBJECT
  FivePeople data_;
  bool have_ = false;
  QString why_;

 private slots:
  void initTestCase() { have_ = load(data_, why_); }

  void fivePeople_exactlyFiveCandidates_onePerPerson_noneOnTheWall() {
    if (!have_) HEED_MISSING_DATA(qPrintable("HEED_SHARED_DATA/rgbd/five_people: " + why_));
    auto p = PerceptionPipeline::create(options(true));
    QVERIFY2(p.ok(), p.ok() ? "" : p.message().c_str());
    auto r = p->process(data_.frame);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    for (const auto& c : r->candidates)
      qInfo(
          "candidate (%.2f, %.2f) m  OR %.3f m²  HR %.2f m  L %.3f  bbox [%d %d %d %d]  head %.2f "
          "m",
          c.base.x(), c.base.y(), c.occupancy_region, c.height_region, c.likelihood, c.bbox.x,
          c.bbox.y, c.bbox.width, c.bbox.height, c.head_width);
    QCOMPARE(r->candidates.size(), size_t(5));
    std::vector<bool> used(5, false);
    for (const auto& ref : data_.people) {
      int best = -1;
      double best_d = 1e9;
      for (int i = 0; i < 5; ++i) {
        const double d = (r->candidates[i].base - ref.base).norm();
        if (!used[i] && d < best_d) best_d = d, best = i;
      }
      QVERIFY(best >= 0);
      used[best] = true;
      const auto& c = r->candidates[best];
      qInfo("reference (%.2f, %.2f): candidate %.2f m away, height %.2f m", ref.base.x(),
            ref.base.y(), best_d, c.height_region);
      QVERIFY2(best_d <= 0.3, "a reference person has no candidate within 0.3 m");
      QVERIFY(c.height_region > 1.6 && c.height_region < 1.9);
      // Its image box covers the person's head points.
      const int mid = (ref.u0 + ref.u1) / 2;
      QVERIFY(c.bbox.x <= mid && mid <= c.bbox.x + c.bbox.width);
      QVERIFY(!c.color.empty());
      QVERIFY(c.face == false);  // backs turned
    }
    for (const auto& c : r->candidates) QVERIFY((c.base - data_.wall).norm() > 1.0);
    QVERIFY(r->faces.empty());
  }

  void fivePeople_regionAloneMergesTheClosePair() {
    if (!have_) HEED_MISSING_DATA(qPrintable("HEED_SHARED_DATA/rgbd/five_people: " + why_));
    // The closest pair (light-green polo and navy top) is < 0.4 m apart.
    const double gap = (data_.people[0].base - data_.people[1].base).norm();
    qInfo("closest pair %.2f m apart", gap);
    QVERIFY(gap < 0.4);
    auto p = PerceptionPipeline::create(options(false));
    QVERIFY(p.ok());
    auto r = p->process(data_.frame);
    QVERIFY(r.ok());
    int near_pair = 0;
    for (const auto& c : r->candidates)
      for (int i : {0, 1})
        if ((c.base - data_.people[i].base).norm() <= 0.3) {
          ++near_pair;
          break;
        }
    qInfo("without head separation: %zu candidates, %d within 0.3 m of the close pair",
          r->candidates.size(), near_pair);
    int matched_both = 0;
    for (int i : {0, 1})
      for (const auto& c : r->candidates)
        if ((c.base - data_.people[i].base).norm() <= 0.15) {
          ++matched_both;
          break;
        }
    QVERIFY2(matched_both < 2, "the plain 0.6 m region already separates the pair");
  }
};

QTEST_APPLESS_MAIN(TestRgbdFivePeople)
#include "tst_rgbd_five_people.moc"
