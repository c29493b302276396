// heed-fuzzy command line: eval / trace / check / bench on the shipped rule bases (issue 3).
#include <QtTest>

#include <QProcess>
#include <QTemporaryDir>

namespace {

struct Run {
  int code = -1;
  QString out, err;
};

Run heedFuzzy(const QStringList& args, const QByteArray& stdin_data = {}) {
  QProcess p;
  p.start(QString(HEED_BINARY_DIR) + "/bin/heed-fuzzy", args);
  if (!p.waitForStarted()) return {};
  p.write(stdin_data);
  p.closeWriteChannel();
  p.waitForFinished(60000);
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

QString fll(const char* name) { return QString(HEED_SOURCE_DIR) + "/resources/fuzzy/" + name; }

}  // namespace

class TstHeedFuzzy : public QObject {
  Q_OBJECT
 private slots:
  void check_shippedFiles_ok();
  void check_badFile_everyProblemWithLine();
  void eval_csvWithHeader_oneRowPerInput();
  void trace_namedInputs_readable();
  void trace_unknownInput_refused();
  void bench_reportsBothRates();
  void fis_checkEvalExport_sameEngineAsItsFll();
};

void TstHeedFuzzy::check_shippedFiles_ok() {
  for (const char* f : {"interest.fll", "align_robot_to_ptu.fll"}) {
    const Run r = heedFuzzy({"check", fll(f), "--strict"});
    QCOMPARE(r.code, 0);
    QCOMPARE(r.out, QString("OK\n"));
  }
}

void TstHeedFuzzy::check_badFile_everyProblemWithLine() {
  QFile in(fll("interest.fll"));
  QVERIFY(in.open(QIODevice::ReadOnly));
  QString text = QString::fromUtf8(in.readAll());
  text.replace("Triangle 1.000 2.000 3.500", "Triangle 1.000 4.000 3.500");
  text.replace("Angle is Left then Interest is High", "Angle is Lft then Interest is High");
  QTemporaryDir dir;
  const QString path = dir.filePath("bad.fll");
  QFile out(path);
  QVERIFY(out.open(QIODevice::WriteOnly));
  out.write(text.toUtf8());
  out.close();
  const Run r = heedFuzzy({"check", path});
  QCOMPARE(r.code, 1);
  QVERIFY2(
      r.out.contains(
          path +
          ":21: input variable 'Distance': term 'Medium' (Triangle): c = 3.5 is less than b = 4"),
      qPrintable(r.out));
  QVERIFY2(r.out.contains(path + ":56:63: unknown term 'Lft' of 'Angle'"), qPrintable(r.out));
}

void TstHeedFuzzy::eval_csvWithHeader_oneRowPerInput() {
  // Columns in another order than the engine's, picked by the header.
  const Run r = heedFuzzy({"eval", fll("interest.fll"), "--input", "-"},
                          "Attention,Distance,Angle\n0.9,0.8,0\n0.1,1.0,0\n0.9,5.5,60\n");
  QCOMPARE(r.code, 0);
  const QStringList lines = r.out.trimmed().split('\n');
  QCOMPARE(lines.size(), 4);
  QCOMPARE(lines[0], QString("Interest"));
  const double near = lines[1].toDouble(), away = lines[2].toDouble(), far = lines[3].toDouble();
  QVERIFY(near > 0.85);
  QVERIFY(away < near - 0.5);
  QVERIFY(far < 0.3);
  const Run bad = heedFuzzy({"eval", fll("interest.fll")}, "1.0,x,0.5\n");
  QCOMPARE(bad.code, 1);
  QVERIFY2(bad.err.contains("line 1: column 2 ('Angle') is missing or not a number"),
           qPrintable(bad.err));
}

void TstHeedFuzzy::trace_namedInputs_readable() {
  const Run r =
      heedFuzzy({"trace", fll("interest.fll"), "Distance=1.2", "Angle=10", "Attention=0.9"});
  QCOMPARE(r.code, 0);
  QVERIFY(r.out.contains("Distance = 1.2"));
  QVERIFY(r.out.contains("Low          ################.... 0.8000"));
  QVERIFY(
      r.out.contains("* 0.7500  if Attention is High and Distance is Low and Angle is Center then "
                     "Interest is VeryHigh"));
  QVERIFY(r.out.contains("aggregated set (101 samples)"));
  QVERIFY(r.out.contains("crisp Interest = 0.75"));
  const Run nan = heedFuzzy({"trace", fll("interest.fll"), "Distance=1.2", "Angle=10"});
  QCOMPARE(nan.code, 0);
  QVERIFY(nan.out.contains("(not given / NaN: no evidence)"));
}

void TstHeedFuzzy::trace_unknownInput_refused() {
  const Run r = heedFuzzy({"trace", fll("interest.fll"), "Speed=3"});
  QCOMPARE(r.code, 2);
  QCOMPARE(r.err, QString("unknown input variable 'Speed'\n"));
}

void TstHeedFuzzy::bench_reportsBothRates() {
  const Run r = heedFuzzy({"bench", fll("align_robot_to_ptu.fll"), "--n", "2000"});
  QCOMPARE(r.code, 0);
  QVERIFY(r.out.contains("without trace"));
  QVERIFY(r.out.contains("with trace"));
}

void TstHeedFuzzy::fis_checkEvalExport_sameEngineAsItsFll() {
  // A MATLAB FIS file: checked (with the warning for the premise-less rule fuzzylite writes
  // for chained rules), evaluated, exported as FLL; the FLL evaluates to the same numbers.
  const char* fis = R"([System]
Name='tip'
Type='sugeno'
NumInputs=2
NumOutputs=1
NumRules=4
AndMethod='prod'
OrMethod='max'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='service'
Range=[0 10]
NumMFs=2
MF1='poor':'gaussmf',[1.5 0]
MF2='good':'gbellmf',[2 4 10]

[Input2]
Name='food'
Range=[0 10]
NumMFs=2
MF1='rancid':'trapmf',[-2 0 1 3]
MF2='delicious':'trapmf',[7 9 10 12]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=2
MF1='cheap':'constant',[5]
MF2='generous':'linear',[1 1.5 2]

[Rules]
1 1, 1 (1) : 2
2 -2, 2 (0.5) : 1
2.2 0, 2 (1) : 1
0 0, 1 (1) : 1
)";
  QTemporaryDir dir;
  const QString path = dir.filePath("tip.fis");
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(fis);
  f.close();
  const Run check = heedFuzzy({"check", path});
  QCOMPARE(check.code, 0);
  QVERIFY2(check.out.endsWith("OK\n"), qPrintable(check.out));
  QVERIFY2(check.out.contains(path + ":38:1: warning: "), qPrintable(check.out));
  const QString out = dir.filePath("tip.fll");
  const Run exported = heedFuzzy({"export", path, "-o", out});
  QCOMPARE(exported.code, 0);
  QCOMPARE(heedFuzzy({"check", out}).out, QString("OK\n"));
  const QByteArray rows = "service,food\n1,2\n5,5\n9.5,8\n";
  const Run a = heedFuzzy({"eval", path, "--input", "-"}, rows);
  const Run b = heedFuzzy({"eval", out, "--input", "-"}, rows);
  QCOMPARE(a.code, 0);
  QCOMPARE(a.out.trimmed().split('\n').size(), 4);
  QCOMPARE(a.out, b.out);
  const Run missing = heedFuzzy({"check", dir.filePath("nothing.fis")});
  QCOMPARE(missing.code, 1);
}

QTEST_MAIN(TstHeedFuzzy)
#include "tst_heed_fuzzy.moc"
