// FLL import/export: fuzzylite 6's own export loads unchanged, heed's export round-trips
// exactly, and every problem is reported with its line and column (issue 3).
#include <QtTest>

#include <cmath>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_exporter.h"
#include "core/fuzzy/fll/fll_importer.h"
#include "core/fuzzy/rule/rule_parser.h"

using namespace heed::core::fuzzy;

namespace {

// Written by `fuzzylite -example m -of fll` (fuzzylite 6.0), unchanged.
const char* kFuzzyliteExample = R"(Engine: simple-dimmer
InputVariable: ambient
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: DARK Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750
  term: BRIGHT Triangle 0.500 0.750 1.000
OutputVariable: power
  enabled: true
  range: 0.000 2.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: LOW Triangle 0.000 0.500 1.000
  term: MEDIUM Triangle 0.500 1.000 1.500
  term: HIGH Triangle 1.000 1.500 2.000
RuleBlock: 
  enabled: true
  conjunction: none
  disjunction: none
  implication: Minimum
  activation: General
  rule: if ambient is DARK then power is HIGH
  rule: if ambient is MEDIUM then power is MEDIUM
  rule: if ambient is BRIGHT then power is LOW)";

std::string interestPath() {
  return std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll";
}

QString firstProblem(const std::string& text) {
  auto p = checkFll(text);
  return p.empty() ? QString() : QString::fromStdString(p.front().toString());
}

}  // namespace

class TstFll : public QObject {
  Q_OBJECT
 private slots:
  void fuzzyliteExport_loadsUnchanged_andEvaluatesAsFuzzylite();
  void interestFll_isSpecSection9();
  void alignFll_loadsAndIsSymmetric();
  void export_thenImport_roundTripsExactly();
  void export_keepsFuzzyliteLayout();
  void parseErrors_nameLineAndColumn_data();
  void parseErrors_nameLineAndColumn();
  void check_reportsEveryProblem();
  void truncatedFll_refusedWithReason();
  void unsupportedFeatures_refusedWithReason();
  void deeplyNestedRule_refusedNotOverflowing();
};

void TstFll::fuzzyliteExport_loadsUnchanged_andEvaluatesAsFuzzylite() {
  BuildOptions mid;
  mid.exact_integration = false;  // fuzzylite's own method, to compare with its printed values
  auto e = importFll(kFuzzyliteExample, mid);
  QVERIFY2(e.ok(), e.ok() ? "" : e.message().c_str());
  QCOMPARE(e->name(), std::string("simple-dimmer"));
  QCOMPARE(e->spec().outputs[0].defuzzifier.resolution, 200);
  Workspace ws(*e);
  // `fuzzylite -i example.fll -of fld -d in.fld`: 0.1 → 1.500, 0.3 → 1.379, 0.6 → 0.790
  const double in[] = {0.1, 0.3, 0.6}, expected[] = {1.500, 1.379, 0.790};
  for (int i = 0; i < 3; ++i) {
    double out[1];
    e->evaluate(std::span(&in[i], 1), out, ws);
    QVERIFY2(std::abs(out[0] - expected[i]) <= 5e-4, qPrintable(QString::number(out[0])));
  }
}

void TstFll::interestFll_isSpecSection9() {
  auto e = importFllFile(interestPath(), BuildOptions{.require_inside_range = true});
  QVERIFY2(e.ok(), e.ok() ? "" : e.message().c_str());
  const EngineSpec& s = e->spec();
  QCOMPARE(s.inputs.size(), size_t(3));
  QCOMPARE(s.outputs.size(), size_t(1));
  QCOMPARE(e->ruleCount(), size_t(27));
  QCOMPARE(s.input("Distance")->terms[1].parameters(), (std::vector<double>{1, 2, 3.5}));
  QCOMPARE(s.input("Angle")->terms[0].parameters(), (std::vector<double>{-90, -90, -30, -5}));
  QCOMPARE(s.input("Attention")->terms[2].parameters(), (std::vector<double>{0.55, 0.8, 1, 1}));
  QCOMPARE(s.output("Interest")->terms[2].parameters(), (std::vector<double>{0.275, 0.5, 0.725}));
  QCOMPARE(s.blocks[0].conjunction, std::optional<TNorm>(TNorm::Minimum));
  QCOMPARE(s.blocks[0].implication, std::optional<TNorm>(TNorm::Minimum));
  QCOMPARE(s.outputs[0].aggregation, std::optional<SNorm>(SNorm::Maximum));
  QCOMPARE(s.outputs[0].defuzzifier.type, DefuzzifierType::Centroid);
}

void TstFll::alignFll_loadsAndIsSymmetric() {
  auto e = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/align_robot_to_ptu.fll",
                         BuildOptions{.require_inside_range = true});
  QVERIFY2(e.ok(), e.ok() ? "" : e.message().c_str());
  Workspace ws(*e);
  auto rate = [&](double pan) {
    double out[1];
    e->evaluate(std::span(&pan, 1), out, ws);
    return out[0];
  };
  for (double p : {-3.0, -1.0, 0.0, 2.0, 3.0}) QVERIFY(std::abs(rate(p)) < 1e-12);  // dead band
  for (double p : {40.0, 90.0, 139.0, 170.0}) QVERIFY(std::abs(rate(p) - 60.0) < 1e-9);  // limit
  double prev = rate(0);
  for (double p = 0.5; p <= 139; p += 0.5) {
    const double r = rate(p);
    QVERIFY2(r >= prev - 1e-12, qPrintable(QString("not monotone at %1").arg(p)));
    QVERIFY(std::abs(r + rate(-p)) < 1e-9);  // mirror image
    QVERIFY(r <= 60.0 + 1e-9);
    prev = r;
  }
}

void TstFll::export_thenImport_roundTripsExactly() {
  auto e = importFllFile(interestPath());
  QVERIFY(e.ok());
  EngineSpec spec = e->spec();
  // Numbers that 3 decimals cannot hold must still come back bit for bit.
  spec.inputs[0].terms[1] =
      *makeTerm("Medium", "Triangle", std::vector<double>{1.0 / 3.0, 2.0, 3.5});
  spec.outputs[0].terms[0] =
      *makeTerm("VeryLow", "Trapezoid", std::vector<double>{0, 0, 0.1 + 0.2, 0.35, 0.7});
  spec.outputs[0].default_value = std::nan("");
  const std::string text = exportFll(spec);
  auto back = importFll(text);
  QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
  QCOMPARE(back->spec().inputs[0].terms[1].parameters()[0], 1.0 / 3.0);
  QCOMPARE(back->spec().outputs[0].terms[0].parameters()[2], 0.1 + 0.2);
  QCOMPARE(back->spec().outputs[0].terms[0].height(), 0.7);
  QCOMPARE(exportFll(back->spec()), text);
  QCOMPARE(exportFll(importFll(kFuzzyliteExample)->spec()), std::string(kFuzzyliteExample) + "\n");
}

void TstFll::export_keepsFuzzyliteLayout() {
  const std::string text = exportFll(importFllFile(interestPath())->spec());
  QVERIFY(text.find(
              "InputVariable: Distance\n  enabled: true\n  range: 0.000 6.000\n  lock-range: true\n"
              "  term: Low Trapezoid 0.000 0.000 1.000 2.000\n") != std::string::npos);
  QVERIFY(text.find("  defuzzifier: Centroid 100\n  default: 0.000\n  lock-previous: false\n") !=
          std::string::npos);
}

void TstFll::parseErrors_nameLineAndColumn_data() {
  QTest::addColumn<QString>("replace");
  QTest::addColumn<QString>("with");
  QTest::addColumn<QString>("expected");
  QTest::newRow("not a number") << "term: Medium Triangle 1.000 2.000 3.500"
                                << "term: Medium Triangle 1.000 two 3.500"
                                << "line 21, column 31: term 'Medium': 'two' is not a number";
  QTest::newRow("unknown term type")
      << "term: Medium Triangle 1.000 2.000 3.500"
      << "term: Medium Triangel 1.000 2.000 3.500"
      << "line 21, column 16: term 'Medium': unsupported term type 'Triangel'";
  QTest::newRow("unknown variable in rule")
      << "rule: if Attention is High and Distance is Low and Angle is Left then Interest is High"
      << "rule: if Attention is High and Speed is Low and Angle is Left then Interest is High"
      << "line 56, column 34: unknown input variable 'Speed'";
  QTest::newRow("unknown term in rule")
      << "rule: if Attention is High and Distance is Low and Angle is Left then Interest is High"
      << "rule: if Attention is High and Distance is Near and Angle is Left then Interest is High"
      << "line 56, column 46: unknown term 'Near' of 'Distance' (terms: Low, Medium, High)";
  QTest::newRow("missing colon")
      << "  lock-range: false"
      << "  lock-range false"
      << "line 40, column 3: expected 'key: value', found 'lock-range false'";
  QTest::newRow("unordered")
      << "term: Medium Triangle 1.000 2.000 3.500"
      << "term: Medium Triangle 1.000 4.000 3.500"
      << "line 21: input variable 'Distance': term 'Medium' (Triangle): c = 3.5 is less than b = 4";
}

void TstFll::parseErrors_nameLineAndColumn() {
  QFETCH(QString, replace);
  QFETCH(QString, with);
  QFETCH(QString, expected);
  QString text = QString::fromStdString(*readTextFile(interestPath()));
  QVERIFY(text.contains(replace));
  text.replace(replace, with);
  const QString got = firstProblem(text.toStdString());
  QVERIFY2(got.startsWith(expected), qPrintable("got: " + got));
  QVERIFY(!importFll(text.toStdString()).ok());
}

void TstFll::check_reportsEveryProblem() {
  std::string text = *readTextFile(interestPath());
  text.replace(text.find("Triangle 1.000 2.000 3.500"), 8, "Triangel");
  text.replace(text.find("Angle is Left"), 13, "Angle is Lft");
  text.replace(text.find("  enabled: true"), 15, "  enabled: yes");
  auto problems = checkFll(text);
  QVERIFY(problems.size() >= 3);
  QString all;
  for (const auto& p : problems) all += QString::fromStdString(p.toString()) + "\n";
  QVERIFY2(all.contains("expected true or false, found 'yes'"), qPrintable(all));
  QVERIFY2(all.contains("unsupported term type 'Triangel'"), qPrintable(all));
  QVERIFY2(all.contains("unknown term 'Lft' of 'Angle'"), qPrintable(all));
  for (const auto& p : problems) QVERIFY(p.line > 0 || p.message.find("rule") != std::string::npos);
}

void TstFll::truncatedFll_refusedWithReason() {
  const std::string text = *readTextFile(interestPath());
  // Cut in the middle of a rule.
  const std::string mid = text.substr(0, text.find("then Interest is VeryHigh") + 5);
  auto a = importFll(mid);
  QVERIFY(!a);
  QVERIFY2(QString::fromStdString(a.message())
               .contains("the rule ends where a conclusion ('Output is Term') is expected"),
           a.message().c_str());
  // Cut before the rule block: a clean line boundary still leaves an engine with no rules.
  auto b = importFll(text.substr(0, text.find("RuleBlock:")));
  QVERIFY(!b);
  QVERIFY2(QString::fromStdString(b.message()).contains("the engine has no rules"),
           b.message().c_str());
  // Cut inside a term line.
  auto c = importFll(text.substr(0, text.find("term: Medium Triangle 1.000") + 27));
  QVERIFY(!c);
  QVERIFY2(QString::fromStdString(c.message())
               .contains("Triangle takes 3 parameters (or 4 with a height), got 1"),
           c.message().c_str());
  auto d = importFll("");
  QVERIFY(!d);
  QVERIFY(QString::fromStdString(d.message()).contains("no 'Engine:' found"));
}

void TstFll::unsupportedFeatures_refusedWithReason() {
  // Everything fuzzylite 6 writes loads (tst_fuzzylite_examples); what no fuzzylite writes is
  // refused with what to fix.
  std::string text = kFuzzyliteExample;
  std::string w = text;
  w.replace(w.find("Centroid 200"), 12, "WeightedMedian");
  auto a = importFll(w);
  QVERIFY(!a);
  QVERIFY2(QString::fromStdString(a.message())
               .contains("unsupported defuzzifier 'WeightedMedian' (Centroid, Bisector"),
           a.message().c_str());
  std::string h = text;
  h.replace(h.find("activation: General"), 19, "activation: Highest 0");
  auto b = importFll(h);
  QVERIFY(!b);
  QVERIFY2(QString::fromStdString(b.message())
               .contains("activation Highest: the number of rules '0' must be a positive integer"),
           b.message().c_str());
  std::string n = text;
  n.replace(n.find("implication: Minimum"), 20, "implication: none");
  auto c = importFll(n);
  QVERIFY(!c);
  QVERIFY2(QString::fromStdString(c.message()).contains("has no implication, but its rule"),
           c.message().c_str());
}

void TstFll::deeplyNestedRule_refusedNotOverflowing() {
  // 64 levels of parentheses parse; deeper is refused with the limit (a fuzzed rule of 1,500
  // levels overflowed the stack under ASan).
  auto engine = importFll(kFuzzyliteExample);
  QVERIFY(engine.ok());
  const auto& in = engine->spec().inputs;
  const auto& out = engine->spec().outputs;
  const std::string prop = in[0].name + " is " + in[0].terms[0].name;
  const std::string then = " then " + out[0].name + " is " + out[0].terms[0].name;
  auto nested = [&](int n) {
    return "if " + std::string(n, '(') + prop + std::string(n, ')') + then;
  };
  QVERIFY(parseRule(nested(64), in, out).ok());
  auto deep = parseRule(nested(65), in, out);
  QVERIFY(!deep.ok());
  QVERIFY2(QString::fromStdString(deep.message()).contains("nested deeper than 64 levels"),
           deep.message().c_str());
  QVERIFY(!parseRule(nested(20000), in, out).ok());
}

QTEST_APPLESS_MAIN(TstFll)
#include "tst_fll.moc"
