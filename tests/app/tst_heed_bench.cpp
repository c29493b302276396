// Smoke test of `heed-bench perception`: runs the tool with a tiny frame count and checks the
// shape of its JSON report and of its table, and that bad options are refused. Timings are
// not asserted (they belong to the benchmark, not to tests).
#include <QtTest/QtTest>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include "app/tool_run.h"
#include "support/test_data.h"

namespace {

using Run = heed::test::ToolRun;
Run runBench(const QStringList& args) { return heed::test::runTool("heed-bench", args, 300000); }

bool isStats(const QJsonValue& v, int count) {
  const QJsonObject o = v.toObject();
  for (const char* k : {"median", "p95", "mean", "min", "max"})
    if (!o.value(k).isDouble() || o.value(k).toDouble() < 0) return false;
  return o.value("count").toInt() == count;
}

bool isRun(const QJsonValue& v, int frames) {
  const QJsonObject o = v.toObject();
  const QJsonObject st = o.value("stages_ms").toObject();
  for (const char* k :
       {"stereo", "projection", "candidates", "faces", "tracking", "attention_interest", "total",
        "total_thread_cpu", "non_stereo", "non_stereo_without_faces"})
    if (!isStats(st.value(k), frames)) return false;
  return o.value("frames").toInt() == frames &&
         o.value("allocations_per_frame").toObject().value("mean").isDouble() &&
         o.value("candidates_per_frame").isDouble();
}

// The stereo runs at both sizes, with allocations and thread CPU per stage.
void checkStereoRuns(const QJsonObject& o) {
  const QJsonObject res = o.value("stereo_3_people").toObject();
  QVERIFY(isRun(res.value("320x240"), 3));
  QVERIFY(isRun(res.value("640x480"), 3));
  const QJsonObject by_stage = o.value("allocations_by_stage_320x240").toObject();
  for (const char* part : {"all", "inside_opencv"})
    for (const char* k :
         {"stereo", "projection", "likelihood_candidates", "faces", "tracking", "interest"})
      QVERIFY2(by_stage.value(part).toObject().value(k).isDouble(), k);

  const QJsonArray people = o.value("people_rgbd_320x240").toArray();
  QCOMPARE(people.size(), 3);
  QCOMPARE(people[0].toObject().value("people").toInt(), 1);
  QCOMPARE(people[1].toObject().value("people").toInt(), 3);
  QCOMPARE(people[2].toObject().value("people").toInt(), 10);
  for (const auto& p : people) QVERIFY(isRun(p, 3));
  QCOMPARE(o.value("people_rgbd_320x240_without_faces").toArray().size(), 3);
  // Thread CPU time per stage, as the pipeline itself measured it in that run.
  for (const char* size : {"320x240", "640x480"}) {
    const QJsonObject cpu = res.value(size).toObject().value("stages_thread_cpu_ms").toObject();
    for (const char* k : {"stereo", "projection", "candidates", "faces", "tracking",
                          "attention_interest", "non_stereo", "total"})
      QVERIFY2(isStats(cpu.value(k), 3), k);
  }
  QVERIFY(o.value("extra_person_ms").isDouble());
}

// The cell-size and zeta_R sweeps.
void checkSweeps(const QJsonObject& o) {
  const QJsonArray cells = o.value("cell_size_rgbd_320x240").toArray();
  QCOMPARE(cells.size(), 3);
  QCOMPARE(cells[0].toObject().value("cell_m").toDouble(), 0.01);
  QCOMPARE(cells[2].toObject().value("cell_m").toDouble(), 0.05);
  const QJsonArray zetas = o.value("region_size_rgbd_320x240").toArray();
  QCOMPARE(zetas.size(), 3);
  QCOMPARE(zetas[0].toObject().value("zeta_r_m").toDouble(), 0.3);
  QCOMPARE(zetas[2].toObject().value("zeta_r_m").toDouble(), 0.9);
  // The window grows with zeta_R (0.3 m / 0.03 m cells = 11 cells, odd, centred).
  QVERIFY(zetas[0].toObject().value("window_cells").toInt() <
          zetas[2].toObject().value("window_cells").toInt());
  QVERIFY(zetas[1].toObject().value("likelihood_only_ms").toObject().value("median").isDouble());
}

// The papers' figures and every goal, its verdict consistent with its numbers.
void checkPapersAndGoals(const QJsonObject& o) {
  const QJsonObject papers = o.value("papers").toObject();
  QCOMPARE(papers.value("stereo_ms_320x240").toDouble(), 120.0);
  QCOMPARE(papers.value("detection_tracking_ms_320x240").toDouble(), 100.0);
  QCOMPARE(papers.value("rate_hz").toDouble(), 4.0);

  const QJsonArray goals = o.value("goals").toArray();
  QCOMPARE(goals.size(), 9);  // 4 time, ζ_R, extra person, 2 allocation, peak RSS
  for (const auto& g : goals) {
    const QJsonObject go = g.toObject();
    QVERIFY(!go.value("name").toString().isEmpty());
    QVERIFY(go.value("measured").isDouble());
    QVERIFY(go.value("limit").isDouble());
    QVERIFY(go.value("met").isBool());
    if (go.contains("measured_cpu")) QVERIFY(go.value("met_cpu").isBool());
    const bool lower = !go.value("higher_is_better").toBool();
    QCOMPARE(go.value("met").toBool(),
             lower ? go.value("measured").toDouble() <= go.value("limit").toDouble()
                   : go.value("measured").toDouble() >= go.value("limit").toDouble());
  }
  QVERIFY(o.value("peak_rss_mb").toDouble() > 0);
}

// The simulator runs and the real frames (when the shared data is there).
void checkSimulatorAndRealFrames(const QJsonObject& o, bool with_data) {
  const QJsonObject sim = o.value("simulator").toObject();
  if (QFileInfo::exists(QString(HEED_SOURCE_DIR) + "/resources/scenarios/crowd.scn")) {
    const QJsonArray runs = sim.value("runs").toArray();
    QCOMPARE(runs.size(), 2);
    for (const auto& x : runs) {
      QVERIFY(isRun(x, 3));
      QVERIFY(x.toObject().value("render_ms_mean").toDouble() > 0);
    }
  } else {
    QVERIFY(!sim.value("note").toString().isEmpty());
  }

  const QJsonArray real = o.value("real_frames").toArray();
  if (with_data) {
    QCOMPARE(real.size(), 2);
    for (const auto& x : real) QVERIFY(isRun(x, 3));
    QVERIFY(o.value("real_frames_missing").toArray().isEmpty());
  } else {
    QCOMPARE(real.size(), 0);
  }
}

}  // namespace

class TestHeedBench : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(QFileInfo::exists(heed::test::toolPath("heed-bench")),
             qPrintable("heed-bench not built at " + heed::test::toolPath("heed-bench") +
                        " (build the heed-bench target)"));
  }

  void perceptionJson_tinyRun_reportHasEveryStageSweepAndGoal() {
    QStringList args = {"perception", "--frames", "3", "--json"};
    const bool with_data = QDir(QString(HEED_SHARED_DATA) + "/rgbd/five_people").exists() &&
                           QDir(QString(HEED_SHARED_DATA) + "/stereo/motorcycle").exists();
    if (with_data)
      args << "--data" << QString(HEED_SHARED_DATA);
    else if (heed::test::dataRequired())
      QFAIL("HEED_REQUIRE_DATA: HEED_SHARED_DATA/rgbd/five_people or stereo/motorcycle is missing");
    const Run r = runBench(args);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    QJsonParseError perr;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &perr);
    QVERIFY2(perr.error == QJsonParseError::NoError, qPrintable(perr.errorString()));
    const QJsonObject o = doc.object();

    QCOMPARE(o.value("threads").toInt(), 1);
    QCOMPARE(o.value("opencv_threads").toInt(), 1);
    QCOMPARE(o.value("frames_per_run").toInt(), 3);

    for (auto check : {checkStereoRuns, checkSweeps, checkPapersAndGoals}) {
      check(o);
      if (QTest::currentTestFailed()) return;
    }
    checkSimulatorAndRealFrames(o, with_data);
  }

  void perceptionTable_tinyRun_printsStagesPapersAndGoals() {
    const Run r = runBench({"perception", "--frames", "2", "--scenario", "none"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QString out = QString::fromUtf8(r.out);
    for (const char* s :
         {"cv::setNumThreads(1)", "Per stage", "stereo (SGBM + depth)", "face verification",
          "paper 320x240", "Cost against people in view", "Cost against cell size",
          "Cost against region size", "Goals", "peak RSS"})
      QVERIFY2(out.contains(s), s);
    QVERIFY(out.contains("met"));
  }

  void perception_badOptions_refusedWithReason() {
    Run r = runBench({"perception", "--frames", "x"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("--frames: Value x not in range"), r.err.constData());
    r = runBench({"perception", "--frames", "0"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("--frames: Value 0 not in range 1"), r.err.constData());
    r = runBench({"perception", "--bogus"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("unknown option '--bogus'"), r.err.constData());
    r = runBench({"perception", "--data", "no/such/folder"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("--data: Directory does not exist: no/such/folder"), r.err.constData());
  }
};

QTEST_APPLESS_MAIN(TestHeedBench)
#include "tst_heed_bench.moc"
