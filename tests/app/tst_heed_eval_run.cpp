// `heed-eval run` and `heed-eval calibrate` on the shipped scenarios, through the real binary in
// --quick mode: the structure of the JSON report, detection rates that are rates and sane on
// the simulator, the skill experiments (Tables IV, V, Fig. 7) through the real skills, the
// README's guarded figures, and the refusal of bad input with a message (one or two threads:
// tst_heed_eval_jobs). Timings are not asserted.
#include <QtTest/QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/imgcodecs.hpp>

#include "app/eval_json.h"

using namespace heed::test;  // runEval, onlyExperiment, column
using Run = ToolRun;

class TestHeedEvalRun : public QObject {
  Q_OBJECT

  // `heed-eval run <args> --json` of one Table I/II row: at least 200 frames, and its
  // "ours %" at least `min`.
  static void firstRowAtLeast(QStringList args, double min, const char* what) {
    args.prepend("run");
    args << "--json";
    const Run r = runEval(args);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject t =
        onlyExperiment(r).value("tables").toObject().value("by_distance").toObject();
    const int ours = column(t, "ours %"), frames = column(t, "frames");
    QVERIFY(ours >= 0 && frames >= 0);
    const QJsonArray row = t.value("rows").toArray().at(0).toArray();
    QVERIFY(row.at(frames).toInt() >= 200);
    QVERIFY2(row.at(ours).toDouble() >= min,
             qPrintable(QString("%1: %2 %").arg(what).arg(row.at(ours).toDouble())));
  }

 private slots:
  void initTestCase() {
    QVERIFY2(evalBuilt(), kEvalNotBuilt);
    QVERIFY2(
        QFile::exists(QString(HEED_SOURCE_DIR) + "/resources/scenarios/candidates-at-distance.scn"),
        "the shipped scenarios are missing from resources/scenarios");
  }

  void candidates_quickRunAtTwoMetres_tableWithSaneRate() {
    const Run r = runEval({"run", "candidates-at-distance", "--quick", "--set", "d=2", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("experiment").toString(), QString("table1"));
    QCOMPARE(ex.value("status").toString(), QString("ok"));
    QVERIFY(ex.value("frames").toInt() > 0);
    const QJsonObject t = ex.value("tables").toObject().value("by_distance").toObject();
    const int d = column(t, "d (m)"), frames = column(t, "frames"), ours = column(t, "ours %"),
              paper = column(t, "paper %");
    QVERIFY(d >= 0 && frames >= 0 && ours >= 0 && paper >= 0);
    const QJsonArray rows = t.value("rows").toArray();
    QCOMPARE(rows.size(), 1);
    const QJsonArray row = rows.at(0).toArray();
    QCOMPARE(row.at(d).toDouble(), 2.0);
    QCOMPARE(row.at(paper).toDouble(), 94.2);  // the paper's Table I at 200 cm
    QVERIFY(row.at(frames).toInt() > 0);
    const double rate = row.at(ours).toDouble() / 100.0;
    QVERIFY2(rate >= 0.0 && rate <= 1.0, qPrintable(QString::number(rate)));
    // A lone person 2 m in front of a still camera: most frames must show a candidate.
    // 30 frames at 2 m give 100 %; two missed frames (−6.7 points) turn this red.
    QVERIFY2(rate >= 0.95, qPrintable(QString("candidate rate at 2 m: %1").arg(rate)));
    // Each goal carries its measured value and a verdict.
    const QJsonArray goals = ex.value("goals").toArray();
    QCOMPARE(goals.size(), 1);
    QCOMPARE(goals.at(0).toObject().value("goal").toString(), QString("≥ 98 %"));
    QVERIFY(goals.at(0).toObject().value("met").isBool());
  }

  // Subject 1 at 2.5 m walks through the image's left edge, where SGBM alone gives no
  // disparity (88.0 % of frames with a candidate before the stereo pair was padded; 100 % with
  // it, as on held-out seeds): the Table I figure at 2.5 m rests on that strip.
  void candidates_leftEdgeAtTwoAndAHalfMetres_found() {
    firstRowAtLeast({"candidates-at-distance", "--set", "d=2.5", "--set", "subject=1"}, 98.0,
                    "candidate rate at 2.5 m, subject 1");
  }

  // Subject 2 (1.88 m) at 1 m, side-on to the tilted camera: an arm forward made a second
  // head peak, the person's cells were shared between two heads and neither share made θ_min
  // (96.0 % of frames with a candidate); a split of which neither side is a person is undone
  // (CandidateOptions::rejoin_failed_splits): 100 %. Red at 98 %.
  void candidates_tallSubjectAtOneMetre_notSplitByAnArm() {
    firstRowAtLeast({"candidates-at-distance", "--set", "d=1", "--set", "subject=2"}, 98.0,
                    "candidate rate at 1 m, subject 2");
  }

  // Subject 0 at 5 m: SGBM smears the person's disparity over the wall above their head, so
  // their cells reached the band's top (HR 2.3 m) and L fell under θ_min: 78.7 % with a
  // candidate; cells cut off by the band give no height (LikelihoodOptions::max_height):
  // 96.9 %. Red at 93 %.
  void candidates_farSubjectAtFiveMetres_heightNotTheWallSmear() {
    firstRowAtLeast({"candidates-at-distance", "--set", "d=5", "--set", "subject=0"}, 93.0,
                    "candidate rate at 5 m, subject 0");
  }

  // Subject 1's 16-px face at 2.5 m is the hardest of Table II's: 72.4 % of frames verified
  // with the cascade upscale target at 32 px, 90.2 % at 40 (FaceVerifierOptions::min_face_px),
  // and the table's 2.5 m goal rests on it.
  void faces_subjectOneAtTwoAndAHalfMetres_verified() {
    firstRowAtLeast({"faces-at-distance", "--set", "d=2.5", "--set", "subject=1"}, 87.0,
                    "face rate at 2.5 m, subject 1");
  }

  // Subject 1 at 3 m wearing subject 2's face and black hair (people.inc swap1): stereo
  // matches little on the hair, the head's dense run of columns was 0.01–0.09 m wide and no
  // face check ran (66.7 %); a narrow run is measured again over every column holding a head
  // point (CandidateOptions::sparse_head_fallback): 86.7 %. Red at 80 %.
  void faces_swappedBlackHairAtThreeMetres_headSizedAndVerified() {
    firstRowAtLeast(
        {"faces-at-distance", "--set", "d=3", "--set", "subject=1", "--set", "dress=swap"}, 80.0,
        "face rate at 3 m, subject 1, faces and clothes swapped");
  }

  // The same row with every subject's face and clothes swapped (people.inc swapK): subject 1
  // wears subject 2's face there. Measured 99.1 %; red 3 points below.
  void faces_swappedFacesAndClothes_subjectOneAtTwoAndAHalfMetres_verified() {
    firstRowAtLeast(
        {"faces-at-distance", "--set", "d=2.5", "--set", "subject=1", "--set", "dress=swap"}, 96.0,
        "face rate at 2.5 m, subject 1, faces and clothes swapped");
  }

  void faces_quickRunAtOneMetre_faceRateAndFaceSize() {
    const Run r = runEval({"run", "faces-at-distance", "--quick", "--set", "d=1", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("experiment").toString(), QString("table2"));
    const QJsonObject t = ex.value("tables").toObject().value("by_distance").toObject();
    const QJsonArray row = t.value("rows").toArray().at(0).toArray();
    const double rate = row.at(column(t, "ours %")).toDouble() / 100.0;
    QVERIFY2(rate >= 0.0 && rate <= 1.0, qPrintable(QString::number(rate)));
    // A 0.15 m face at 1 m with a 60° lens at 320 px wide is about 40 px wide.
    const double face_px = row.at(column(t, "face px")).toDouble();
    QVERIFY2(face_px > 25 && face_px < 60, qPrintable(QString::number(face_px)));
    QCOMPARE(row.at(column(t, "paper %")).toDouble(), 95.2);
  }

  // Fig. 7 through the real Interact skill: every phase, in order, read from the events.
  void interact_oneRun_everyTransitionInOrder() {
    const Run r =
        runEval({"run", "interact", "--quick", "--set", "subject=0", "--set", "run=0", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("status").toString(), QString("ok"));
    const QJsonObject t = ex.value("tables").toObject().value("runs").toObject();
    const QJsonArray rows = t.value("rows").toArray();
    QCOMPARE(rows.size(), 1);
    const QString phases = rows.at(0).toArray().at(column(t, "phases")).toString();
    QVERIFY2(rows.at(0).toArray().at(column(t, "in order")).toString() == "yes",
             qPrintable(phases));
    QVERIFY2(phases.startsWith("Look") && phases.contains("Face") && phases.contains("Follow") &&
                 phases.endsWith("(gone)"),
             qPrintable(phases));
    QVERIFY(ex.value("goals").toArray().at(0).toObject().value("met").toBool());
  }

  // Table IV / V through the real skills, first 12 s of one run each: P0 is found and served.
  // The bounds sit a few points under what the runs give, so that a change that loses P0
  // (a skill, the tracker, the detector) turns this red.
  void facePerson_oneRun_p0FoundAndTracked_data() {
    QTest::addColumn<QString>("subject");
    QTest::addColumn<QString>("run");
    QTest::newRow("subject 0") << "0"
                               << "0";
    // 1.88 m tall, standing 1 m away while P2, face-verified, stands at 1.8 m: Look For Person
    // used to watch P2 and never saw P0's head (no PersonFound at all).
    QTest::newRow("subject 2, tall, nearer than a verified person") << "2"
                                                                    << "2";
  }

  void facePerson_oneRun_p0FoundAndTracked() {
    QFETCH(QString, subject);
    QFETCH(QString, run);
    const Run r = runEval({"run", "face-person", "--quick", "--set", "subject=" + subject, "--set",
                           "run=" + run, "--set", "p1dress=own", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("status").toString(), QString("ok"));
    const QJsonObject t = ex.value("tables").toObject().value("by_variant").toObject();
    const QJsonArray row = t.value("rows").toArray().at(0).toArray();
    QCOMPARE(row.at(column(t, "runs")).toInt(), 1);
    QCOMPARE(row.at(column(t, "succeeded")).toInt(), 1);
    QCOMPARE(row.at(column(t, "restarts")).toInt(), 0);
    const double tracked = row.at(column(t, "tracked mean")).toDouble();
    QVERIFY2(tracked >= 97.0, qPrintable(QString("P0 tracked in %1 % of the frames").arg(tracked)));
  }

  // P0 walks behind P2 11–13.3 s into subject 0's run 4 (2.3 s out of sight): hidden behind a
  // nearer person, they are not lost after lost_timeout (2 s) — this run used to restart.
  void facePerson_p0HiddenBehindP2_notLost() {
    const Run r = runEval({"run", "face-person", "--seconds", "16", "--set", "subject=0", "--set",
                           "run=4", "--set", "p1dress=own", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    const QJsonObject t = ex.value("tables").toObject().value("by_variant").toObject();
    const QJsonArray row = t.value("rows").toArray().at(0).toArray();
    QCOMPARE(row.at(column(t, "restarts")).toInt(), 0);
    QCOMPARE(row.at(column(t, "succeeded")).toInt(), 1);
  }

  void followPerson_oneRun_p0FollowedWithoutCollision() {
    const Run r = runEval(
        {"run", "follow-person", "--quick", "--set", "subject=0", "--set", "run=0", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("status").toString(), QString("ok"));
    const QJsonObject t = ex.value("tables").toObject().value("runs").toObject();
    const QJsonArray row = t.value("rows").toArray().at(0).toArray();
    QCOMPARE(row.at(column(t, "runs")).toInt(), 1);
    QCOMPARE(row.at(column(t, "restarts")).toInt(), 0);
    QCOMPARE(row.at(column(t, "collisions")).toInt(), 0);
    const double tracked = row.at(column(t, "tracked mean %")).toDouble();
    // 98.7 % in these 12 s: P0 comes to 0.75 m and the robot backs away to keep them in view
    // (77 % when it only stood and turned: P0 was lost while passing beside it).
    QVERIFY2(tracked >= 95.0, qPrintable(QString("P0 tracked in %1 % of the frames").arg(tracked)));
    // Follow Person keeps its distance: the robot never comes within its 0.5 m safety margin.
    QVERIFY(row.at(column(t, "closest to P0 m")).toDouble() >= 0.45);
  }

  // Interest with both classes, run 0 of interest-classes (deterministic), with the shipped
  // rule base (interest_approach.fll): the interested person ranked first in 96.6 % of the
  // frames where someone else is confirmed too, AUROC 0.965; the paper's rule base on the same
  // tracks 79.5 % and 0.812. Three points less on either turns this red, and so does the
  // approach rule base no longer beating the paper's by 10 points. --dump writes the run's
  // interest-over-time PNG.
  void interestClasses_runZero_rankingAndAurocHold() {
    const QString dir =
        QDir::temp().filePath("heed_interest_plot_%1").arg(QCoreApplication::applicationPid());
    QDir(dir).removeRecursively();
    const Run r = runEval({"run", "interest-classes", "--set", "run=0", "--json", "--dump", dir});
    QVERIFY2(r.exit_code == 0, r.err.constData());  // both goals met
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("status").toString(), QString("ok"));
    const QJsonObject t = ex.value("tables").toObject().value("rule_bases").toObject();
    QCOMPARE(t.value("columns").toArray().at(1).toString(), QString("approach"));
    QCOMPARE(t.value("columns").toArray().at(2).toString(), QString("paper"));
    double first = -1, area = -1, first_paper = -1, area_paper = -1;
    for (const auto& v : t.value("rows").toArray()) {
      const QJsonArray row = v.toArray();
      if (row.at(0).toString() == "ranked first with >= 2 confirmed, %") {
        first = row.at(1).toDouble();
        first_paper = row.at(2).toDouble();
      }
      if (row.at(0).toString() == "AUROC interest vs wants-to-interact") {
        area = row.at(1).toDouble();
        area_paper = row.at(2).toDouble();
      }
    }
    qInfo("interest-classes run 0: ranked first %.1f %% (paper's rules %.1f %%), AUROC %.3f (%.3f)",
          first, first_paper, area, area_paper);
    QVERIFY2(first >= 93.6, qPrintable(QString("ranked first %1 %").arg(first)));
    QVERIFY2(area >= 0.935, qPrintable(QString("AUROC %1").arg(area)));
    QVERIFY2(first_paper >= 76.5, qPrintable(QString("paper: ranked first %1 %").arg(first_paper)));
    QVERIFY2(area_paper >= 0.782, qPrintable(QString("paper: AUROC %1").arg(area_paper)));
    QVERIFY(first >= first_paper + 10);
    const cv::Mat plot = cv::imread((dir + "/interest-classes_run0_interest.png").toStdString());
    QVERIFY2(!plot.empty(), "the interest plot was not written");
    QCOMPARE(plot.cols, 960);
    QCOMPARE(plot.rows, 440);
    QDir(dir).removeRecursively();
  }

  // Table III through the robot's Look For Person skill, two quick runs: both people found,
  // the median within the README's goal (≤ 200 ms; 126–128 ms measured).
  void lookForPerson_quick_bothFoundWithinTheGoal() {
    const Run r = runEval({"run", "look-for-person", "--quick", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QJsonObject ex = onlyExperiment(r);
    QCOMPARE(ex.value("status").toString(), QString("ok"));
    const QJsonObject t = ex.value("tables").toObject().value("by_person").toObject();
    const QJsonArray rows = t.value("rows").toArray();
    const QJsonArray all = rows.last().toArray();
    QCOMPARE(all.at(column(t, "person")).toString(), QString("all"));
    QCOMPARE(all.at(column(t, "detected")).toInt(), all.at(column(t, "runs")).toInt());
    QVERIFY(all.at(column(t, "runs")).toInt() >= 2);
    const QJsonObject median = ex.value("goals").toArray().at(0).toObject();
    QCOMPARE(median.value("name").toString(), QString("median time"));
    QVERIFY2(median.value("met").toBool(),
             qPrintable(QString("median %1 ms").arg(median.value("measured").toDouble())));
  }

  void unknownScenario_refused_namingIt() {
    const Run r = runEval({"run", "no-such-scenario"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY(r.err.contains("no-such-scenario"));
    QVERIFY(r.err.contains("candidates-at-distance"));  // lists what exists
  }

  void badOptions_refused_withReason_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("jobs 0") << QStringList{"run", "crowd", "--jobs", "0"} << "--jobs";
    QTest::newRow("set without =") << QStringList{"run", "crowd", "--set", "d"} << "NAME=VALUE";
    QTest::newRow("undeclared param")
        << QStringList{"run", "crowd", "--set", "d=2"} << "not declared";
    QTest::newRow("unknown option")
        << QStringList{"run", "crowd", "--fast"} << "unknown option '--fast'";
    QTest::newRow("no scenario") << QStringList{"run"} << "no scenario";
    QTest::newRow("ptu policy") << QStringList{"run", "crowd", "--ptu", "up"} << "--ptu";
  }
  void badOptions_refused_withReason() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = runEval(args);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
  }

  void calibrate_quick_fitsAndNamesTheOptionFields() {
    const Run r = runEval(
        {"calibrate", "candidates-at-distance", "--quick", "--set", "d=2", "--max-frames", "10"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY(out.contains("candidates.likelihood"));
    QVERIFY(out.contains("mu_o = "));
    QVERIFY(out.contains("sigma_o = "));
    const Run j = runEval({"calibrate", "candidates-at-distance", "--quick", "--set", "d=2",
                           "--max-frames", "10", "--json"});
    QVERIFY2(j.exit_code == 0, j.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(j.out).object();
    const double mu = o.value("f1_fit").toObject().value("mu_o").toDouble();
    const double sigma = o.value("f1_fit").toObject().value("sigma_o").toDouble();
    QVERIFY2(mu > 0 && mu < 2 && sigma > 0 && sigma < 1, j.out.constData());
    // A person's region at 2 m holds some tenths of a square metre of visible surface.
    const double or_mean = o.value("or_person").toObject().value("mean").toDouble();
    QVERIFY2(or_mean > 0.05 && or_mean < 1.5, qPrintable(QString::number(or_mean)));
  }
};

QTEST_APPLESS_MAIN(TestHeedEvalRun)
#include "tst_heed_eval_run.moc"
