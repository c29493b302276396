// `heed-bench soak --minutes 1` (issue 13's CI soak): the robot server on the simulator in real
// time with a console and recordings rotated every 20 s. What a user reads off it is checked:
// no heap growth after the warm-up (allocator bytes in use after each rotation), nothing
// dropped, every window sampled, the recordings rotated. RSS (raised by any backlog on a
// loaded machine) and the loop's period and CPU drift are reported by the tool, not asserted.
#include <QtTest/QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "app/tool_run.h"

class TestHeedBenchSoak : public QObject {
  Q_OBJECT

 private slots:
  void oneMinute_heapFlat_nothingDropped_recordingsRotated() {
    const auto r = heed::test::runTool(
        "heed-bench", {"soak", "--minutes", "1", "--rotate", "20", "--json"}, 300000);
    QVERIFY2(r.exit_code == 0, r.err.constData());
    QJsonParseError perr;
    const QJsonObject o = QJsonDocument::fromJson(r.out, &perr).object();
    QVERIFY2(perr.error == QJsonParseError::NoError, qPrintable(perr.errorString()));
    QCOMPARE(o.value("recordings").toInt(), 3);
    const QJsonArray windows = o.value("windows").toArray();
    QVERIFY(windows.size() >= 10);  // 5 s windows (12 unless a cycle spans a window)
    const double warmup = o.value("warmup_s").toDouble();
    double first_rss = -1, last_rss = 0;
    for (const auto& v : windows) {
      const QJsonObject w = v.toObject();
      QVERIFY(w.value("cycles").toInt() > 0);
      QVERIFY(w.value("rss_mib").toDouble() > 10);
      if (first_rss < 0 && w.value("end_s").toDouble() > warmup)
        first_rss = w.value("rss_mib").toDouble();
      last_rss = w.value("rss_mib").toDouble();
    }
    const QJsonObject last = windows.last().toObject();
    // The leak measure: allocator bytes in use right after each rotation (the old recording
    // closed and drained), from the first rotation after the warm-up to the end.
    const QJsonArray heap = o.value("heap_after_rotation").toArray();
    QCOMPARE(heap.size(), 4);  // rotations at 0, 20, 40 s and the stop at the end
    double first_heap = -1;
    for (const auto& v : heap)
      if (first_heap < 0 && v.toObject().value("at_s").toDouble() >= warmup)
        first_heap = v.toObject().value("heap_mib").toDouble();
    const double last_heap = heap.last().toObject().value("heap_mib").toDouble();
    qInfo(
        "heap after rotation %.2f → %.2f MiB, RSS %.2f → %.2f MiB after a %.0f s warm-up; "
        "%d console messages",
        first_heap, last_heap, first_rss, last_rss, warmup, last.value("received").toInt());
    QVERIFY(first_heap > 0);
    QVERIFY2(last_heap - first_heap <= 1.0, "the heap grew by more than 1 MiB after the warm-up");
    QVERIFY(last.value("received").toInt() > 0);  // how many depends on the machine's load
    QCOMPARE(last.value("gaps").toInt(), 0);
    QCOMPARE(last.value("recorder_dropped").toInt(), 0);
  }
};

QTEST_APPLESS_MAIN(TestHeedBenchSoak)
#include "tst_heed_bench_soak.moc"
