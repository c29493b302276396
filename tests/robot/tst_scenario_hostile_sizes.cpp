// Hostile sizes in scenario files (issue 13): sweeps that multiply to more runs than any
// evaluation makes, a camera of 100000 x 100000 pixels, a scenario file of 1 TiB and an
// include of an endless file, a value nested 100000 parentheses deep and params that expand
// to 10^8 references are refused before anything that size is built, with the claim
// in the message; the process's peak resident memory is watched while each is read.
#include <QtTest>

#include <unistd.h>

#include <fstream>

#include "robot/sim/scenario.h"
#include "support/peak_rss.h"

using namespace heed::robot::sim;

namespace {
std::string scenario(const std::string& extra) {
  return "scenario hostile\n"
         "room x0=-2 y0=-3 x1=6 y1=3\n"
         "person P0 x=2 y=0 face=astronaut_face.png\n"
         "waypoint x=2 y=1 speed=0.5\n" +
         extra;
}
// Eight sweeps of ten values: 10^8 runs.
std::string hugeSweeps() {
  std::string s;
  for (int p = 0; p < 8; ++p) {
    s += "param p" + std::to_string(p) + " 0\nsweep p" + std::to_string(p);
    for (int v = 0; v < 10; ++v) s.append(" ").append(std::to_string(v));
    s += "\n";
  }
  return s;
}
// A value nested 100000 parentheses deep (each level is a few stack frames of the parser).
std::string deepParentheses() {
  return "person P1 x=" + std::string(100000, '(') + "1" + std::string(100000, ')') +
         " y=1 face=astronaut_face.png\n";
}
// Params that name the one before ten times, eight deep: 10^8 references to expand.
std::string explodingParams() {
  std::string s = "param a0 1\n";
  for (int p = 1; p <= 8; ++p) {
    const std::string prev = std::string("a") + std::to_string(p - 1);
    s.append("param a").append(std::to_string(p)).append(" ").append(prev);
    for (int k = 1; k < 10; ++k) s.append("+").append(prev);
    s += "\n";
  }
  return s + "person P1 x=a8 y=1 face=astronaut_face.png\n";
}
}  // namespace

class TestScenarioHostileSizes : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void hugeClaims_refusedBeforeBuilding_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<qint64>("file_bytes");  // > 0: written to a sparse file of that size
    QTest::addColumn<QString>("reported");
    QTest::newRow("sweeps of 1e8 runs")
        << QString::fromStdString(scenario(hugeSweeps())) << qint64(0) << "ask for 1e+08 runs";
    QTest::newRow("parentheses 100000 deep") << QString::fromStdString(scenario(deepParentheses()))
                                             << qint64(0) << "nests deeper than 64 levels";
    QTest::newRow("params expanding 1e8 times")
        << QString::fromStdString(scenario(explodingParams())) << qint64(0)
        << "expand to more than 10000 references";
    QTest::newRow("camera 100000 x 100000")
        << QString::fromStdString(scenario("camera width=100000 height=100000\n")) << qint64(0)
        << "100000x100000";
    QTest::newRow("camera 1e300 wide")
        << QString::fromStdString(scenario("camera width=1e300 height=240\n")) << qint64(0)
        << "out of range";
    QTest::newRow("include of an endless file")  // read to its end, it never ends
        << QString::fromStdString(scenario("include /dev/zero\n")) << qint64(0)
        << "not a regular file";
    QTest::newRow("scenario file of 1 TiB")
        << QString::fromStdString(scenario("")) << (qint64(1) << 40) << "limit";
  }
  void hugeClaims_refusedBeforeBuilding() {
    QFETCH(QString, text);
    QFETCH(qint64, file_bytes);
    QFETCH(QString, reported);
    const std::string path = (dir_.path() + "/hostile.scn").toStdString();
    if (file_bytes > 0) {
      { std::ofstream(path) << text.toStdString(); }
      QVERIFY(::truncate(path.c_str(), file_bytes) == 0);
    }
    const heed::test::PeakRss rss;
    auto sc = file_bytes > 0 ? loadScenario(path)
                             : parseScenario(text.toStdString(), "hostile.scn",
                                             std::string(HEED_SOURCE_DIR) + "/resources/scenarios");
    const double grew = rss.growthMb();
    QVERIFY(!sc.ok());
    QVERIFY2(QString::fromStdString(sc.message()).contains(reported), sc.message().c_str());
    qInfo("%s: peak RSS +%.1f MB; %s", QTest::currentDataTag(), grew, sc.message().c_str());
    if (!rss.valid()) QSKIP("the kernel did not reset the peak RSS (clear_refs)");
    QVERIFY2(grew < 64, qPrintable(QString::number(grew) + " MB"));
  }
};

QTEST_GUILESS_MAIN(TestScenarioHostileSizes)
#include "tst_scenario_hostile_sizes.moc"
