// The recorder on a full disk (issue 13): simulated with the file size limit (RLIMIT_FSIZE,
// SIGXFSZ ignored, so that the write fails with EFBIG as it would with ENOSPC). The recorder
// says what happened and where, the process goes on (more values are refused at once, close()
// returns the error), and what was written before the disk filled reads back.
#include <QtTest>

#include <sys/resource.h>

#include <csignal>

#include "net/net_fixtures.h"
#include "net/record/recording_reader.h"
#include "net/record/session_recorder.h"
#include "support/file_size_limit.h"

using namespace heed;

namespace {
constexpr rlim_t kLimit = 1024 * 1024;  // bytes the "disk" holds

using test::FileSizeLimit;
}  // namespace

class TestRecorderFaults : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void fullDisk_clearError_processGoesOn_writtenPartReadsBack() {
    const std::string path = (dir_.path() + "/full.mcap").toStdString();
    net::SessionRecorderOptions o;
    o.mcap.chunk_size = 4 * 1024;  // chunks reach the disk one by one, by size, not by time
    o.camera_image = false;
    o.record_sensor_frames = false;
    constexpr int kFrames = 400;     // far more than the limit holds
    o.queue_capacity = 2 * kFrames;  // every value is queued: the disk, not the queue, refuses
    net::SessionRecorderStats stats;
    core::Status closed;
    {
      FileSizeLimit limit(kLimit);
      QVERIFY(limit.ok());
      net::SessionRecorder rec(o);
      QVERIFY(rec.open(path).ok());
      for (int i = 0; i < kFrames; ++i)
        QVERIFY(rec.writePerception(test::perceptionResult(i, i * 0.1, 2)));
      closed = rec.close();
      stats = rec.stats();
    }
    // The error says what failed, where, why, and what the file keeps.
    QVERIFY(!closed.ok());
    const QString why = QString::fromStdString(closed.message());
    QVERIFY2(why.contains("recording stopped") && why.contains("File too large") &&
                 why.contains("bytes written before"),
             qPrintable(why));
    QVERIFY(stats.failed > 0);
    QVERIFY2(QString::fromStdString(stats.last_error).contains("offset"), stats.last_error.c_str());
    QVERIFY(stats.written > 0);
    QVERIFY(stats.written + stats.failed == kFrames);
    QFileInfo file(QString::fromStdString(path));
    QVERIFY(file.size() > 0 && file.size() <= qint64(kLimit));

    // What was written before reads back: a prefix of the frames, in order, none damaged.
    auto r = net::RecordingReader::open(path);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QVERIFY(!(*r)->mcap().hasSummary());
    auto results = (*r)->readPerception(false);
    QVERIFY(results.ok());
    QVERIFY(!results->empty());
    // The value being written when the disk filled may have its perception message on disk
    // and its maps not: it counts as failed but reads back.
    QVERIFY2(
        results->size() <= stats.written + 1,
        qPrintable(QString("%1 read back, %2 written").arg(results->size()).arg(stats.written)));
    for (std::size_t i = 0; i < results->size(); ++i) QCOMPARE((*results)[i].frame, long(i));
    qInfo("limit %lu bytes: %zu of %d frames read back, %lu refused; %s", (unsigned long)kLimit,
          results->size(), kFrames, (unsigned long)stats.failed, qPrintable(why));

    // The process goes on: another recording, without the limit, works.
    net::SessionRecorder again(o);
    QVERIFY(again.open((dir_.path() + "/after.mcap").toStdString()).ok());
    QVERIFY(again.writePerception(test::perceptionResult(0, 0, 1)));
    QVERIFY(again.close().ok());
  }
};

QTEST_GUILESS_MAIN(TestRecorderFaults)
#include "tst_recorder_faults.moc"
