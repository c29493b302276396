// `heed-eval run --jobs N` runs independent runs on N worker threads: the tables must be the
// same as with one (the CPU-time column aside). Its own executable so that ThreadSanitizer
// (scripts/test.sh --sanitize, label "threaded") runs it without the long accuracy guards of
// tst_heed_eval_run.
#include <QtTest/QtTest>

#include <QJsonArray>
#include <QJsonObject>

#include "app/eval_json.h"

using namespace heed::test;  // runEval, onlyExperiment, column
using Run = ToolRun;

class TestHeedEvalJobs : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(evalBuilt(), kEvalNotBuilt);
  }

  void candidates_twoJobs_sameTableAsOne() {
    const QStringList args = {"run", "candidates-at-distance", "--quick", "--json"};
    const Run one = runEval(args + QStringList{"--jobs", "1"});
    const Run two = runEval(args + QStringList{"--jobs", "2"});
    QVERIFY2(one.exit_code == 0 && two.exit_code == 0, (one.err + two.err).constData());
    const QJsonObject a =
        onlyExperiment(one).value("tables").toObject().value("by_distance").toObject();
    const QJsonObject b =
        onlyExperiment(two).value("tables").toObject().value("by_distance").toObject();
    const QJsonArray ra = a.value("rows").toArray(), rb = b.value("rows").toArray();
    QCOMPARE(ra.size(), 2);  // --quick: first and last distance
    QCOMPARE(rb.size(), ra.size());
    const int ms = column(a, "cpu ms/frame");
    QVERIFY(ms >= 0);
    for (int i = 0; i < ra.size(); ++i) {
      QJsonArray x = ra.at(i).toArray(), y = rb.at(i).toArray();
      x.removeAt(ms);
      y.removeAt(ms);
      QCOMPARE(x, y);
    }
  }
};

QTEST_GUILESS_MAIN(TestHeedEvalJobs)
#include "tst_heed_eval_jobs.moc"
