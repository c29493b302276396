// core/README.md §12: once warmed up, PerceptionPipeline::process allocates nothing per frame in
// heed's own code. Counted with the allocation counter heed-bench uses (every new, malloc / calloc
// / realloc / aligned allocation, so std containers and cv::Mat buffers alike), on the simulator's
// one-person scene (stereo, face found and tracked, interest evaluated). The allocations inside
// OpenCV's StereoSGBM::compute and detectMultiScale (marked with core::ExternalCallScope) are
// counted apart and only reported.
#include <QtTest>

#include <cstdint>
#include <vector>

#include "app/common/allocation_counter.h"
#include "core/pipeline/perception_pipeline.h"
#include "robot/sim/sim_world.h"
#include "sim_scene.h"

using namespace heed;

namespace {

struct Counts {
  std::vector<long> own, inside_opencv;  // per counted frame
  int faces = 0, confirmed_frames = 0, interest_frames = 0;
};

// The faces-at-distance scene (one person 1.5 m away, facing the camera); frames are
// rendered first so that only process() is counted.
Counts runWith(double face_recheck_interval, bool attention, int warmup, int counted_frames) {
  auto world_p = test::loadScenario("faces-at-distance", {{"d", "1.5"}, {"subject", "0"}}, 3);
  auto& world = *world_p;
  core::PerceptionOptions o = test::optionsFor(world);
  o.face_schedule.recheck_interval = face_recheck_interval;
  o.estimate_attention = attention;
  auto pipe = test::makePipeline(o);
  std::vector<core::SensorFrame> frames;
  for (int i = 0; i < warmup + counted_frames; ++i) {
    world.step(1.0 / world.scenario().camera.rate);
    auto r = world.render();
    if (!r) qFatal("%s", r.message().c_str());
    frames.push_back(r->frame);
  }
  Counts c;
  core::PerceptionResult out;
  for (int i = 0; i < warmup + counted_frames; ++i) {
    const app::AllocationScope allocations;
    const auto st = pipe.process(frames[i], out);
    const app::AllocationCounts n = allocations.count();
    if (!st) qFatal("%s", st.message().c_str());
    if (i < warmup) continue;
    c.own.push_back(static_cast<long>(n.ownAllocations()));
    c.inside_opencv.push_back(static_cast<long>(n.external_allocations));
    c.faces += static_cast<int>(out.faces.size());
    for (const auto& t : out.tracks)
      if (t.state == core::TrackState::Confirmed && t.matched) {
        ++c.confirmed_frames;
        break;
      }
    if (!out.interest.empty()) ++c.interest_frames;
  }
  return c;
}

Counts run(double face_recheck_interval, int warmup, int counted_frames) {
  return runWith(face_recheck_interval, true, warmup, counted_frames);
}

long sum(const std::vector<long>& v) {
  long s = 0;
  for (long x : v) s += x;
  return s;
}

QString perFrame(const std::vector<long>& v) {
  QStringList l;
  for (long x : v) l << QString::number(x);
  return l.join(' ');
}

}  // namespace

class TestPipelineAllocations : public QObject {
  Q_OBJECT
 private slots:
  // The default face schedule: the cascade runs on the confirmed person about twice a second.
  void steadyScene_faceSchedule_heedAllocatesNothing() {
    const Counts c = run(0.5, 15, 30);
    qInfo("heed's code: %ld allocations in %zu frames (%s); inside OpenCV: %ld", sum(c.own),
          c.own.size(), qPrintable(perFrame(c.own)), sum(c.inside_opencv));
    QVERIFY2(c.confirmed_frames >= 27, "the person is not tracked as confirmed");
    QVERIFY2(c.interest_frames >= 27, "no interest was evaluated");
    QVERIFY(sum(c.inside_opencv) > 0);  // SGBM and the cascade do allocate, inside OpenCV
    QVERIFY2(sum(c.own) == 0, qPrintable("heed's code allocated per frame: " + perFrame(c.own)));
  }

  // The cascade and the face crop on every frame: the crops reuse their memory too.
  void steadyScene_faceEveryFrame_heedAllocatesNothing() {
    const Counts c = run(0.0, 15, 30);
    qInfo("heed's code: %ld allocations in %zu frames (%s); faces %d", sum(c.own), c.own.size(),
          qPrintable(perFrame(c.own)), c.faces);
    QVERIFY2(c.faces >= 3, "the face is never found");
    QVERIFY2(sum(c.own) == 0, qPrintable("heed's code allocated per frame: " + perFrame(c.own)));
  }

  // Without face attention (the skin model allocates, see above) only the candidate
  // detector's rare allocations remain outside the pipeline's own code; heed's own: none.
  void steadyScene_noAttention_heedAllocatesNothing() {
    const Counts c = runWith(0.0, false, 15, 30);
    qInfo("heed's code without attention: %ld allocations in %zu frames (%s)", sum(c.own),
          c.own.size(), qPrintable(perFrame(c.own)));
    QVERIFY2(sum(c.own) == 0, qPrintable("heed's code allocated per frame: " + perFrame(c.own)));
  }

  // A crop kept by the caller is never overwritten by the next frame.
  void keptFaceCrop_notOverwrittenByNextFrame() {
    auto world_p = test::loadScenario("faces-at-distance", {{"d", "1.5"}, {"subject", "0"}}, 3);
    auto& world = *world_p;
    core::PerceptionOptions o = test::optionsFor(world);
    o.face_schedule.recheck_interval = 0;
    auto pipe = test::makePipeline(o);
    core::PerceptionResult out;
    cv::Mat kept, copy;
    for (int i = 0; i < 20; ++i) {
      world.step(1.0 / world.scenario().camera.rate);
      auto r = world.render();
      QVERIFY(r.ok());
      QVERIFY(pipe.process(r->frame, out).ok());
      if (kept.empty() && !out.faces.empty()) {
        kept = out.faces[0].bgr;  // shares the pixels
        copy = kept.clone();
        QCOMPARE(kept.size(), out.faces[0].rect.size());
      } else if (!kept.empty() && !out.faces.empty()) {
        QVERIFY(out.faces[0].bgr.data != kept.data);
      }
    }
    QVERIFY2(!kept.empty(), "no face found");
    QCOMPARE(cv::norm(kept, copy, cv::NORM_INF), 0.0);
  }
};

QTEST_APPLESS_MAIN(TestPipelineAllocations)
#include "tst_pipeline_allocations.moc"
