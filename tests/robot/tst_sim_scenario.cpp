// Scenario files: the shipped ones load; bad input is refused with file:line and the problem.
#include <QtTest>

#include <filesystem>
#include <numbers>

#include "robot/sim/scenario.h"
#include "robot/sim/sim_world.h"

using namespace heed::robot::sim;

namespace {
const std::string kDir = std::string(HEED_SOURCE_DIR) + "/resources/scenarios";

// A valid scenario; tests break one line of it.
std::string base(const std::string& extra) {
  return "scenario test\n"                                 // 1
         "room x0=-2 y0=-3 x1=6 y1=3 texture=brick.png\n"  // 2
         "box table x=3 y=2 sx=1 sy=0.6 sz=0.75\n"         // 3
         "person P0 x=2 y=0 face=astronaut_face.png\n"     // 4
         "waypoint x=2 y=1 speed=0.5\n" +                  // 5
         extra;
}
}  // namespace

class TestSimScenario : public QObject {
  Q_OBJECT
 private slots:
  void shippedScenarios_load_withSweeps() {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(kDir)) {
      if (e.path().extension() != ".scn") continue;
      auto sc = loadScenario(e.path().string());
      QVERIFY2(sc.ok(), sc.ok() ? "" : sc.message().c_str());
      QVERIFY(!sc->people.empty());
      for (const auto& params : expandSweeps(*sc)) {
        auto run = loadScenario(e.path().string(), params);
        QVERIFY2(run.ok(), run.ok() ? "" : run.message().c_str());
      }
      ++n;
    }
    QVERIFY(n >= 7);
  }

  void sweeps_expandToCartesianProduct() {
    auto sc = loadScenario(kDir + "/candidates-at-distance.scn");
    QVERIFY(sc.ok());
    QCOMPARE(expandSweeps(*sc).size(), size_t(9 * 4));
    auto d3 = loadScenario(kDir + "/candidates-at-distance.scn", {{"d", "3"}, {"subject", "2"}});
    QVERIFY(d3.ok());
    // The person walks on the arc of radius d around the robot.
    for (const auto& w : d3->people[0].path) QVERIFY(std::abs(w.pos.norm() - 3.0) < 0.01);
    QCOMPARE(d3->people[0].height, 1.88);
  }

  void randomValues_repeatPerRun_differBetweenRuns() {
    auto a = loadScenario(kDir + "/look-for-person.scn", {{"run", "1"}});
    auto b = loadScenario(kDir + "/look-for-person.scn", {{"run", "1"}});
    auto c = loadScenario(kDir + "/look-for-person.scn", {{"run", "2"}});
    QVERIFY(a.ok() && b.ok() && c.ok());
    QCOMPARE(a->people[0].start.x(), b->people[0].start.x());
    QVERIFY(a->people[0].start.x() != c->people[0].start.x());
    for (int run = 0; run < 10; ++run) {
      auto r = loadScenario(kDir + "/look-for-person.scn", {{"run", std::to_string(run)}});
      QVERIFY(r.ok());
      const double angle =
          std::atan2(r->people[0].start.y(), r->people[0].start.x()) * 180 / std::numbers::pi;
      QVERIFY(std::abs(angle) <= 60.0 + 1e-9);
    }
  }

  void validBase_parses() {
    auto sc = parseScenario(base(""), "t.scn", kDir);
    QVERIFY2(sc.ok(), sc.ok() ? "" : sc.message().c_str());
    QCOMPARE(sc->walls.size(), size_t(4));
    QCOMPARE(sc->people[0].path.size(), size_t(1));
  }

  void badInput_isRefused_withFileLineAndProblem_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("unknown key") << QString::fromStdString(base("waypoint x=2 y=2 sped=1\n"))
                                 << "t.scn:6: unknown key 'sped' for 'waypoint'";
    QTest::newRow("unknown keyword")
        << QString::fromStdString(base("persn P1 x=1 y=1\n")) << "t.scn:6: unknown keyword 'persn'";
    QTest::newRow("path through wall") << QString::fromStdString(base("waypoint x=8 y=1\n"))
                                       << "t.scn:6: path of person 'P0' from (2.00, 1.00) to "
                                          "(8.00, 1.00) goes through wall 'room-east' (line 2)";
    QTest::newRow("path through furniture") << QString::fromStdString(base("waypoint x=3 y=2.5\n"))
                                            << "goes through box 'table' (line 3)";
    QTest::newRow("no waypoints") << QString::fromStdString(
                                         base("person P1 x=1 y=1 face=astronaut_face.png\n"))
                                  << "t.scn:6: person 'P1' has no waypoints";
    QTest::newRow("missing texture")
        << QString::fromStdString(base("box shelf x=-1 y=2 texture=no_such_texture.png\n"))
        << "t.scn:6: texture: file 'no_such_texture.png' not found";
    QTest::newRow("missing face") << QString::fromStdString(
                                         base("person P1 x=1 y=1 face=nobody.png\n"))
                                  << "t.scn:6: face: file 'nobody.png' not found";
    QTest::newRow("bad number") << QString::fromStdString(base("waypoint x=2+ y=2\n"))
                                << "t.scn:6: x: bad number '2+'";
    QTest::newRow("unknown param")
        << QString::fromStdString(base("waypoint x=dist y=2\n")) << "unknown name 'dist'";
    QTest::newRow("too tall") << QString::fromStdString(
                                     base("person P1 x=1 y=1 height=2.5 face=astronaut_face.png\n"))
                              << "t.scn:6: person 'P1' height";
    QTest::newRow("ptu limit") << QString::fromStdString(base("robot tilt=45\n"))
                               << "t.scn:6: PTU tilt";
    QTest::newRow("waypoint first") << QString::fromStdString("scenario x\nwaypoint x=1 y=1\n")
                                    << "t.scn:2: waypoint before any 'person' line";
  }
  void badInput_isRefused_withFileLineAndProblem() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    auto sc = parseScenario(text.toStdString(), "t.scn", kDir);
    QVERIFY(!sc.ok());
    QVERIFY2(QString::fromStdString(sc.message()).contains(expected), sc.message().c_str());
  }

  void undeclaredOverride_isRefused() {
    auto sc = loadScenario(kDir + "/interest.scn", {{"distance", "2"}});
    QVERIFY(!sc.ok());
    QVERIFY2(QString::fromStdString(sc.message()).contains("parameter 'distance' is not declared"),
             sc.message().c_str());
  }

  void missingFile_isRefused_andNoWorldIsBuilt() {
    auto w = SimWorld::load(kDir + "/does-not-exist.scn");
    QVERIFY(!w.ok());
    QVERIFY(QString::fromStdString(w.message()).contains("cannot open scenario file"));
    auto bad = parseScenario(base("waypoint x=8 y=1\n"), "t.scn", kDir);
    QVERIFY(!bad.ok());  // nothing to build from: SimWorld::create only takes a parsed Scenario
  }
};

QTEST_APPLESS_MAIN(TestSimScenario)
#include "tst_sim_scenario.moc"
