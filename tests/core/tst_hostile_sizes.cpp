// Hostile sizes (issue 13): core's readers of outside files refuse a file or a header that
// claims a huge size before allocating it, with a message naming the claim; the process's
// peak resident memory is watched while each crafted input is read.
#include <QtTest>

#include <unistd.h>

#include <fstream>

#include "core/fuzzy/fll/fll_importer.h"
#include "core/geometry/camera_model.h"
#include "core/io/pfm_image.h"
#include "core/io/rgbd_camera_file.h"
#include "core/metrics/mot_challenge.h"
#include "support/peak_rss.h"

using namespace heed;

namespace {
constexpr double kMaxGrowthMb = 64;

// A file of `bytes` whose blocks are not allocated (a hole), as a damaged download can be.
bool sparseFile(const std::string& path, const std::string& head, off_t bytes) {
  { std::ofstream(path, std::ios::binary) << head; }
  return ::truncate(path.c_str(), bytes) == 0;
}

struct Outcome {
  bool ok = true;
  std::string message;
};
}  // namespace

class TestHostileSizes : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  std::string path(const char* name) const { return (dir_.path() + "/" + name).toStdString(); }

 private slots:
  void readers_hugeClaims_refusedBeforeAllocating_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QByteArray>("text");  // the file's start (or the whole text)
    QTest::addColumn<qint64>("bytes");     // the file's size (sparse beyond the text); 0 = text
    QTest::addColumn<QString>("reported");
    const qint64 tib = qint64(1) << 40;
    QTest::newRow("PFM claiming 100000 x 100000")
        << "pfm" << QByteArray("Pf\n100000 100000\n-1\n0123") << qint64(0) << "out of range";
    QTest::newRow("PFM claiming 16384 x 16384, 4 bytes held")
        << "pfm" << QByteArray("PF\n16384 16384\n-1\n0123") << qint64(0) << "claims 16384x16384";
    QTest::newRow("PFM file of 1 TiB")
        << "pfm-file" << QByteArray("Pf\n16384 16384\n-1\n") << tib << "limit";
    QTest::newRow("calib.txt claiming width 1e12")
        << "calib"
        << QByteArray(
               "cam0=[1 0 1; 0 1 1; 0 0 1]\ndoffs=0\nbaseline=100\n"
               "width=1e12\nheight=1e12\nndisp=64\n")
        << qint64(0) << "out of range";
    QTest::newRow("calib.txt of 1 TiB") << "calib-file" << QByteArray("cam0=") << tib << "limit";
    QTest::newRow("camera file claiming width 1e12")
        << "yaml"
        << QByteArray(
               "%YAML:1.0\nintrinsics:\n  fx: 500\n  fy: 500\n  cx: 320\n"
               "  cy: 240\n  width: 1e12\n  height: 1e12\n")
        << qint64(0) << "out of range";
    QTest::newRow("camera file of 1 TiB")
        << "yaml-file" << QByteArray("%YAML:1.0\n") << tib << "limit";
    QTest::newRow("FLL file of 1 TiB") << "fll-file" << QByteArray("Engine: x\n") << tib << "limit";
    QTest::newRow("MOTChallenge file of 1 TiB")
        << "mot-file" << QByteArray("1,1,1,1,1,1\n") << tib << "limit";
  }
  void readers_hugeClaims_refusedBeforeAllocating() {
    QFETCH(QString, kind);
    QFETCH(QByteArray, text);
    QFETCH(qint64, bytes);
    QFETCH(QString, reported);
    const std::string file = path("hostile");
    if (bytes > 0) QVERIFY(sparseFile(file, text.toStdString(), bytes));
    const std::string t = text.toStdString();
    const test::PeakRss rss;
    Outcome o;
    auto note = [&](const auto& r) {
      o.ok = r.ok();
      if (!o.ok) o.message = r.message();
    };
    if (kind == "pfm")
      note(core::decodePfm(t, "hostile.pfm"));
    else if (kind == "pfm-file")
      note(core::readPfm(file));
    else if (kind == "calib")
      note(core::parseMiddleburyCalib(t, "calib.txt"));
    else if (kind == "calib-file")
      note(core::loadMiddleburyCalib(file));
    else if (kind == "yaml")
      note(core::parseRgbdCameraFile(t, "meta.yaml"));
    else if (kind == "yaml-file")
      note(core::readRgbdCameraFile(file));
    else if (kind == "fll-file")
      note(core::fuzzy::importFllFile(file));
    else if (kind == "mot-file")
      note(core::readMotChallenge(file));
    const double grew = rss.growthMb();
    QVERIFY(!o.ok);
    QVERIFY2(QString::fromStdString(o.message).contains(reported), o.message.c_str());
    qInfo("%s: peak RSS +%.1f MB; %s", QTest::currentDataTag(), grew, o.message.c_str());
    if (!rss.valid()) QSKIP("the kernel did not reset the peak RSS (clear_refs)");
    QVERIFY2(grew < kMaxGrowthMb, qPrintable(QString::number(grew) + " MB"));
  }
};

QTEST_GUILESS_MAIN(TestHostileSizes)
#include "tst_hostile_sizes.moc"
