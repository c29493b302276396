// The crowd's identity and recall figures the README states, through the real heed-eval
// binary (seed 707, deterministic, single-threaded runs). Apart from tst_heed_eval_run so that
// each test executable stays within Qt Test's watchdog under the sanitizers.
#include <QtTest/QtTest>

#include <QJsonArray>
#include <QJsonObject>

#include "app/eval_json.h"

using namespace heed::test;  // runEval, onlyExperiment, column
using Run = ToolRun;

// One row of the crowd's MOT table after `seconds` of seed 707: MOTA, IDF1, IDSW, Rec (empty
// when the run or the row is missing; the failure is logged).
static QJsonArray crowdRow(int seconds, const QString& tracks) {
  const Run r = runEval({"run", "crowd", "--seconds", QString::number(seconds), "--json"});
  if (r.exit_code != 0) {
    qWarning("%s", r.err.constData());
    return {};
  }
  const QJsonObject t = onlyExperiment(r).value("tables").toObject().value("mot").toObject();
  for (const auto& v : t.value("rows").toArray()) {
    const QJsonArray row = v.toArray();
    if (row.at(column(t, "tracks")).toString() == tracks)
      return {row.at(column(t, "MOTA %")), row.at(column(t, "IDF1 %")), row.at(column(t, "IDSW")),
              row.at(column(t, "Rec %"))};
  }
  qWarning("no row '%s' in the crowd's table", qPrintable(tracks));
  return {};
}

class TestHeedEvalCrowd : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY2(evalBuilt(), kEvalNotBuilt); }

  // The crowd's first 30 s (seed 707, deterministic): MOTA 76.6 %, IDF1 72.8 %, 17 identity
  // switches. Three points of either, or three more switches, turn this red.
  void crowd_thirtySeconds_motaIdf1AndSwitchesHold() {
    const QJsonArray row = crowdRow(30, "tentative+confirmed");
    QVERIFY(!row.isEmpty());
    const double mota = row.at(0).toDouble(), idf1 = row.at(1).toDouble();
    const int idsw = row.at(2).toInt();
    qInfo("crowd, 30 s: MOTA %.1f %%, IDF1 %.1f %%, IDSW %d", mota, idf1, idsw);
    QVERIFY2(mota >= 73.6, qPrintable(QString("MOTA %1 %").arg(mota)));
    QVERIFY2(idf1 >= 69.8, qPrintable(QString("IDF1 %1 %").arg(idf1)));
    QVERIFY2(idsw <= 20, qPrintable(QString("%1 identity switches").arg(idsw)));
  }

  // The crowd's first 90 s, confirmed tracks only (what the console lists as people): recall
  // 22.8 %, IDF1 26.1 %. Before people walking away from the robot were left out of the face
  // checks (the backs of their heads, where no face can be found) it was 14.5 / 20.5 % (with
  // the narrower stereo pad of then: 23.7 / 31.4 % with the rule); three points less turns
  // this red.
  void crowd_ninetySeconds_confirmedRecallHolds() {
    const QJsonArray row = crowdRow(90, "confirmed only");
    QVERIFY(!row.isEmpty());
    const double idf1 = row.at(1).toDouble(), recall = row.at(3).toDouble();
    qInfo("crowd, 90 s, confirmed only: recall %.1f %%, IDF1 %.1f %%", recall, idf1);
    QVERIFY2(recall >= 19.8, qPrintable(QString("recall %1 %").arg(recall)));
    QVERIFY2(idf1 >= 23.1, qPrintable(QString("IDF1 %1 %").arg(idf1)));
  }
};

QTEST_APPLESS_MAIN(TestHeedEvalCrowd)
#include "tst_heed_eval_crowd.moc"
