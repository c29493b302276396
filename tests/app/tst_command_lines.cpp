// The command lines of heed-eval, heed-bench and heed-fuzzy (issue 11), through the real
// binaries: an unknown option or a bad number is refused with the option's name and exit code
// 2 (never ignored), --help lists every command's options, and --json output is JSON with the
// keys its readers use.
#include <QtTest/QtTest>

#include <nlohmann/json.hpp>

#include "app/tool_run.h"
#include "net/detail/mcap_format.h"

namespace {

using heed::test::runTool;
using heed::test::ToolRun;

QString fll(const char* name) { return QString(HEED_SOURCE_DIR) + "/resources/fuzzy/" + name; }

nlohmann::json parsed(const ToolRun& r) {
  return nlohmann::json::parse(r.out.toStdString(), nullptr, false);
}

}  // namespace

class TestCommandLines : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    for (const char* tool : {"heed-eval", "heed-bench", "heed-fuzzy"})
      QVERIFY2(QFileInfo::exists(heed::test::toolPath(tool)), tool);
  }

  void unknownOption_anyCommand_refusedNamingIt_data() {
    QTest::addColumn<QString>("tool");
    QTest::addColumn<QStringList>("args");
    QTest::newRow("eval run") << "heed-eval" << QStringList{"run", "crowd", "--bogus"};
    QTest::newRow("eval calibrate") << "heed-eval" << QStringList{"calibrate", "crowd", "--bogus"};
    QTest::newRow("eval frame") << "heed-eval" << QStringList{"frame", "--bogus"};
    QTest::newRow("eval mot") << "heed-eval" << QStringList{"mot", "a.txt", "b.txt", "--bogus"};
    QTest::newRow("eval render") << "heed-eval"
                                 << QStringList{"render", "x.scn", "--out", "o", "--bogus"};
    QTest::newRow("eval replay") << "heed-eval" << QStringList{"replay", "x.mcap", "--bogus"};
    QTest::newRow("bench perception") << "heed-bench" << QStringList{"perception", "--bogus"};
    QTest::newRow("bench fuzzy") << "heed-bench" << QStringList{"fuzzy", "--bogus"};
    QTest::newRow("bench net") << "heed-bench" << QStringList{"net", "--bogus"};
    QTest::newRow("bench sim") << "heed-bench" << QStringList{"sim", "--bogus"};
    QTest::newRow("fuzzy eval") << "heed-fuzzy"
                                << QStringList{"eval", fll("interest.fll"), "--bogus"};
    QTest::newRow("fuzzy trace") << "heed-fuzzy"
                                 << QStringList{"trace", fll("interest.fll"), "--bogus"};
    QTest::newRow("fuzzy check") << "heed-fuzzy"
                                 << QStringList{"check", fll("interest.fll"), "--bogus"};
    QTest::newRow("fuzzy bench") << "heed-fuzzy"
                                 << QStringList{"bench", fll("interest.fll"), "--bogus"};
  }
  void unknownOption_anyCommand_refusedNamingIt() {
    QFETCH(QString, tool);
    QFETCH(QStringList, args);
    const ToolRun r = runTool(tool, args, 60000);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("unknown option '--bogus'"), r.err.constData());
    QVERIFY2(r.out.isEmpty(), r.out.constData());  // refused before doing anything
  }

  // Issue 13: the tool's own error is the first line printed, not OpenCV's imread warning.
  void missingImage_evalFrame_toolsOwnErrorFirst() {
    QTemporaryDir dir;
    const QString calib = dir.path() + "/calib.txt";
    {
      QFile f(calib);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(
          "cam0=[700 0 320; 0 700 240; 0 0 1]\ndoffs=0\nbaseline=120\nwidth=640\n"
          "height=480\nndisp=64\n");
    }
    const ToolRun r = runTool(
        "heed-eval",
        {"frame", "--stereo", "no/such/left.png", "no/such/right.png", "--calib", calib}, 60000);
    QVERIFY(r.exit_code > 0);
    const QByteArray first = r.err.split('\n').value(0);
    QVERIFY2(first.startsWith("heed-eval frame: ") && first.contains("no/such/left.png"),
             r.err.constData());
    QVERIFY2(!r.err.contains("imread_"), r.err.constData());
  }

  // Issue 13: a recording whose only chunk claims 1 TiB leaves replay nothing to do: it
  // fails (exit 2) naming the chunk's offset and its claim, instead of reporting success.
  void replay_onlyChunkClaims1TiB_failsNamingIt() {
    QTemporaryDir dir;
    const QString path = dir.path() + "/tib.mcap";
    {
      std::string s(heed::net::detail::mcap::kMagic, 8);
      namespace m = heed::net::detail::mcap;
      auto at = m::beginRecord(s, m::OpCode::Header);
      m::putStr(s, "");
      m::putStr(s, "heed");
      m::endRecord(s, at);
      m::put8(s, static_cast<std::uint8_t>(m::OpCode::Chunk));
      m::put64(s, 1ull << 40);
      s += std::string(64, '\0');
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(s.data(), qint64(s.size()));
    }
    const ToolRun r = runTool("heed-eval", {"replay", path}, 60000);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.startsWith("heed-eval replay: ") && r.err.contains("nothing to re-run") &&
                 r.err.contains("offset 29") && r.err.contains("1099511627776"),
             r.err.constData());
  }

  void unknownCommand_refusedNamingIt() {
    const ToolRun r = runTool("heed-bench", {"perceptoin"}, 60000);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("unknown command 'perceptoin'"), r.err.constData());
  }

  void badNumber_option_refusedNamingIt_data() {
    QTest::addColumn<QString>("tool");
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("option");
    QTest::newRow("jobs abc") << "heed-eval" << QStringList{"run", "crowd", "--jobs", "abc"}
                              << "--jobs";
    QTest::newRow("jobs 0") << "heed-eval" << QStringList{"run", "crowd", "--jobs", "0"}
                            << "--jobs";
    QTest::newRow("jobs 2.5") << "heed-eval" << QStringList{"calibrate", "crowd", "--jobs", "2.5"}
                              << "--jobs";
    QTest::newRow("seconds -1") << "heed-eval" << QStringList{"run", "crowd", "--seconds", "-1"}
                                << "--seconds";
    QTest::newRow("sweep speed") << "heed-eval"
                                 << QStringList{"run", "crowd", "--sweep-speed", "200"}
                                 << "--sweep-speed";
    QTest::newRow("max distance") << "heed-eval"
                                  << QStringList{"mot", "a", "b", "--max-distance", "x"}
                                  << "--max-distance";
    QTest::newRow("repeat 0") << "heed-eval" << QStringList{"frame", "--repeat", "0"} << "--repeat";
    QTest::newRow("minutes") << "heed-bench" << QStringList{"net", "--minutes", "ten"}
                             << "--minutes";
    QTest::newRow("runs") << "heed-bench" << QStringList{"fuzzy", "--runs", "1e3x"} << "--runs";
    QTest::newRow("fuzzy n") << "heed-fuzzy"
                             << QStringList{"bench", fll("interest.fll"), "--n", "many"} << "--n";
  }
  void badNumber_option_refusedNamingIt() {
    QFETCH(QString, tool);
    QFETCH(QStringList, args);
    QFETCH(QString, option);
    const ToolRun r = runTool(tool, args, 60000);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(option + ":"), r.err.constData());
  }

  void help_anyCommand_listsItsOptions_data() {
    QTest::addColumn<QString>("tool");
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QStringList>("options");
    QTest::newRow("eval run") << "heed-eval" << QStringList{"run", "--help"}
                              << QStringList{"--json",       "--jobs",   "--seed", "--quick",
                                             "--set",        "--record", "--mu-o", "--ptu",
                                             "--sweep-mode", "--dump"};
    QTest::newRow("eval calibrate") << "heed-eval" << QStringList{"calibrate", "--help"}
                                    << QStringList{"--jobs", "--stride", "--max-frames"};
    QTest::newRow("eval frame") << "heed-eval" << QStringList{"frame", "--help"}
                                << QStringList{"--rgbd", "--stereo", "--camera", "--calib",
                                               "--tilt-deg"};
    QTest::newRow("eval mot") << "heed-eval" << QStringList{"mot", "--help"}
                              << QStringList{"--max-distance", "--json"};
    QTest::newRow("eval render") << "heed-eval" << QStringList{"render", "--help"}
                                 << QStringList{"--out", "--size", "--rgbd", "--param", "--repeat"};
    QTest::newRow("eval replay") << "heed-eval" << QStringList{"replay", "--help"}
                                 << QStringList{"--scenario", "--frames", "--tolerance"};
    QTest::newRow("bench perception")
        << "heed-bench" << QStringList{"perception", "--help"}
        << QStringList{"--frames", "--quick", "--data", "--scenario", "--save-frames"};
    QTest::newRow("bench fuzzy") << "heed-bench" << QStringList{"fuzzy", "--help"}
                                 << QStringList{"--fll", "--n", "--runs"};
    QTest::newRow("bench net") << "heed-bench" << QStringList{"net", "--help"}
                               << QStringList{"--frames", "--minutes", "--dir"};
    QTest::newRow("bench sim") << "heed-bench" << QStringList{"sim", "--help"}
                               << QStringList{"--scenario", "--frames"};
    QTest::newRow("fuzzy eval") << "heed-fuzzy" << QStringList{"eval", "--help"}
                                << QStringList{"--input"};
    QTest::newRow("fuzzy check") << "heed-fuzzy" << QStringList{"check", "--help"}
                                 << QStringList{"--strict"};
    QTest::newRow("fuzzy bench") << "heed-fuzzy" << QStringList{"bench", "--help"}
                                 << QStringList{"--n"};
    QTest::newRow("eval commands")
        << "heed-eval" << QStringList{"--help"}
        << QStringList{"frame", "run", "calibrate", "mot", "render", "replay"};
  }
  void help_anyCommand_listsItsOptions() {
    QFETCH(QString, tool);
    QFETCH(QStringList, args);
    QFETCH(QStringList, options);
    const ToolRun r = runTool(tool, args, 60000);
    QCOMPARE(r.exit_code, 0);
    const QString out = QString::fromUtf8(r.out);
    for (const auto& o : options)
      QVERIFY2(out.contains(o), qPrintable(o + " missing from:\n" + out));
  }

  void json_evalRun_parsesWithReportKeys() {
    const ToolRun r = runTool(
        "heed-eval", {"run", "candidates-at-distance", "--quick", "--set", "d=1", "--json"});
    QVERIFY2(r.exit_code == 0, r.err.constData());
    const auto j = parsed(r);
    QVERIFY2(!j.is_discarded(), r.out.constData());
    QVERIFY(j.at("wall_seconds").is_number());
    const auto& ex = j.at("experiments");
    QCOMPARE(ex.size(), std::size_t{1});
    for (const char* k : {"scenario", "experiment", "title", "status", "message", "protocol",
                          "runs", "frames", "tables", "goals"})
      QVERIFY2(ex[0].contains(k), k);
    const auto& table = ex[0].at("tables").at("by_distance");
    QCOMPARE(table.at("rows").size(), std::size_t{1});
    QCOMPARE(table.at("rows")[0].size(), table.at("columns").size());
    const auto& goal = ex[0].at("goals").at(0);
    QCOMPARE(goal.at("goal").get<std::string>(), std::string("≥ 98 %"));
    QCOMPARE(goal.at("met").get<bool>(), goal.at("measured").get<double>() >= 98);
  }

  void json_benchFuzzy_parsesWithResultKeys() {
    const ToolRun r = runTool("heed-bench", {"fuzzy", "--fll", fll("align_robot_to_ptu.fll"), "--n",
                                             "50", "--runs", "2", "--json"});
    QVERIFY2(r.exit_code != -1, r.err.constData());  // goals may be unmet on a tiny run
    const auto j = parsed(r);
    QVERIFY2(!j.is_discarded(), r.out.constData());
    const auto& res = j.at("results");
    QCOMPARE(res.size(), std::size_t{1});
    QCOMPARE(res[0].at("rule_base").get<std::string>(), std::string("align_robot_to_ptu"));
    QCOMPARE(res[0].at("inputs").get<int>(), 50);
    for (const char* k :
         {"heed_evals_per_s", "heed_max_error", "heed_run_ms", "heed_allocations_per_eval"})
      QVERIFY2(res[0].contains(k), k);
    QCOMPARE(res[0].at("heed_run_ms").at("count").get<int>(), 2);
    QCOMPARE(j.at("goals").size(), std::size_t{3});
    for (const auto& g : j.at("goals"))
      for (const char* k : {"name", "measured", "limit", "unit", "higher_is_better", "goal", "met"})
        QVERIFY2(g.contains(k), k);
  }
};

QTEST_APPLESS_MAIN(TestCommandLines)
#include "tst_command_lines.moc"
