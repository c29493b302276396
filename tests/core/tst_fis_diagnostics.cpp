// The .fis importer on a small valid FIS (fuzzylite's tipper) and on that text broken one line
// at a time: rules become the FLL text fuzzylite writes, a rule with no premise is skipped
// with a warning, and every malformed line gives a diagnostic with its line and column.
// tst_fis_import compares what the importer reads with fuzzylite's FisImporter.
#include <QtTest>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fis/fis_importer.h"

using namespace heed::core::fuzzy;

namespace {

bool mentions(const std::vector<Diagnostic>& problems, int line, const std::string& words) {
  for (const auto& p : problems) {
    if (p.line == line && p.column > 0 && p.message.find(words) != std::string::npos) return true;
  }
  return false;
}

// A small valid FIS that the malformed cases below break one line at a time.
const char* kTipper = R"([System]
Name='tipper'
Type='mamdani'
NumInputs=2
NumOutputs=1
NumRules=2
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='service'
Range=[0 10]
NumMFs=3
MF1='poor':'gaussmf',[1.5 0]
MF2='good':'gaussmf',[1.5 5]
MF3='excellent':'gaussmf',[1.5 10]

[Input2]
Name='food'
Range=[0 10]
NumMFs=2
MF1='rancid':'trapmf',[0 0 1 3]
MF2='delicious':'trapmf',[7 9 10 10]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=2
MF1='cheap':'trimf',[0 5 10]
MF2='generous':'trimf',[20 25 30]

[Rules]
1 1, 1 (1) : 2
3 2, 2 (0.5) : 1
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

class TstFisDiagnostics : public QObject {
  Q_OBJECT
 private slots:
  void tipper_rulesBecomeFllText();
  void ruleWithNoPremise_skippedWithAWarning();
  void unknownMfType_reportedAtItsColumn();
  void ruleCodeOutOfRange_reportedAtTheCode();
  void missingSystem_reported();
  void badOrMissingRange_reported();
  void countsAndParameters_mismatchesReported();
  void ruleSyntax_problemsReported();
  void brokenText_neverThrows_alwaysReports();
};

void TstFisDiagnostics::tipper_rulesBecomeFllText() {
  FisParse p = parseFis(kTipper);
  QVERIFY2(p.problems.empty(), joinDiagnostics(p.problems).c_str());
  QCOMPARE(QString::fromStdString(p.spec.name), QString("tipper"));
  QCOMPARE(p.spec.blocks.size(), size_t(1));
  const auto& b = p.spec.blocks[0];
  QCOMPARE(b.rules.size(), size_t(2));
  QCOMPARE(QString::fromStdString(b.rules[0].text),
           QString("if service is poor or food is rancid then tip is cheap"));
  QCOMPARE(QString::fromStdString(b.rules[1].text),
           QString("if service is excellent and food is delicious "
                   "then tip is generous with 0.500"));
  QCOMPARE(b.rules[1].line, 37);
  QVERIFY(b.conjunction == TNorm::Minimum && b.disjunction == SNorm::Maximum);
  QVERIFY(b.implication == TNorm::Minimum);
  QVERIFY(b.activation.kind == ActivationMethod::Kind::General);
  const auto& tip = p.spec.outputs[0];
  QVERIFY(tip.aggregation == SNorm::Maximum);
  QVERIFY(tip.defuzzifier.type == DefuzzifierType::Centroid);
  QCOMPARE(tip.defuzzifier.resolution, 100);
  QVERIFY(std::isnan(tip.default_value) && !tip.lock_previous && !tip.lock_range);
  QVERIFY(!p.spec.inputs[0].lock_range);
  QCOMPARE(p.spec.inputs[0].line, 13);
  QVERIFY(importFis(kTipper).ok());
}

void TstFisDiagnostics::ruleWithNoPremise_skippedWithAWarning() {
  // How fuzzylite's FIS export writes a chained rule: fuzzylite's import drops it, heed says so.
  const std::string fis = replaced(kTipper, "3 2, 2 (0.5) : 1", "0 0, 2 (0.5) : 1");
  FisParse p = parseFis(fis);
  QVERIFY2(p.problems.empty(), joinDiagnostics(p.problems).c_str());
  QCOMPARE(p.warnings.size(), size_t(1));
  QCOMPARE(p.warnings[0].line, 37);
  QCOMPARE(p.warnings[0].column, 1);
  const std::string& m = p.warnings[0].message;
  for (const char* words : {"no premise", "chained rule", "skipped", ".fll"}) {
    QVERIFY2(m.find(words) != std::string::npos, m.c_str());
  }
  QCOMPARE(p.spec.blocks[0].rules.size(), size_t(1));
  QVERIFY(importFis(fis).ok());  // tst_fis_import: the chained examples agree with fuzzylite
  // A rule that is malformed besides is a problem, not a warning.
  const auto q = parseFis(replaced(kTipper, "3 2, 2 (0.5) : 1", "0 0, 5 (0.5) : 1"));
  QVERIFY(mentions(q.problems, 37, "refers to MF 5 of [Output1] 'tip'"));
  QVERIFY(q.warnings.empty());
  // Broken text with a skipped rule: the failure lists the warning too.
  auto e = importFis(replaced(fis, "Range=[0 30]", "Range=[0 thirty]"));
  QVERIFY(!e.ok());
  QVERIFY2(
      e.message().find("line 37, column 1: warning: the rule has no premise") != std::string::npos,
      e.message().c_str());
}

void TstFisDiagnostics::unknownMfType_reportedAtItsColumn() {
  const std::string fis = replaced(kTipper, "MF2='good':'gaussmf'", "MF2='good':'gaussianmf'");
  const auto p = parseFis(fis);
  QCOMPARE(p.problems.size(), size_t(1));
  QCOMPARE(p.problems[0].line, 18);
  QCOMPARE(p.problems[0].column, 13);  // where 'gaussianmf' starts in the file
  const std::string& m = p.problems[0].message;
  QVERIFY2(m.find("unknown membership function type 'gaussianmf'") != std::string::npos, m.c_str());
  QVERIFY(m.find("trimf") != std::string::npos);  // lists what is known
  auto e = importFis(fis);
  QVERIFY(!e.ok());
  QVERIFY2(e.message().find("line 18, column 13") != std::string::npos, e.message().c_str());
}

void TstFisDiagnostics::ruleCodeOutOfRange_reportedAtTheCode() {
  const auto p = parseFis(replaced(kTipper, "3 2, 2 (0.5) : 1", "7 2, 2 (0.5) : 1"));
  QVERIFY(mentions(p.problems, 37, "refers to MF 7 of [Input1] 'service', which has 3 MFs"));
  QCOMPARE(p.problems[0].column, 1);
  const auto q = parseFis(replaced(kTipper, "3 2, 2 (0.5) : 1", "3 2, -3 (0.5) : 1"));
  QVERIFY(mentions(q.problems, 37, "refers to MF 3 of [Output1] 'tip', which has 2 MFs"));
  QCOMPARE(q.problems[0].column, 6);
}

void TstFisDiagnostics::missingSystem_reported() {
  std::string fis = kTipper;
  fis = fis.substr(fis.find("[Input1]"));
  const auto p = parseFis(fis);
  QVERIFY(mentions(p.problems, 1, "missing [System] section"));
  QVERIFY(!importFis(fis).ok());
  // Not FIS at all: one problem, not one per line.
  const auto q = parseFis("Engine: x\nInputVariable: a\n  range: 0 1\n");
  QCOMPARE(q.problems.size(), size_t(2));
  QVERIFY(mentions(q.problems, 1, "outside any section"));
  QVERIFY(mentions(q.problems, 1, "missing [System]"));
  QVERIFY(mentions(parseFis("").problems, 1, "missing [System]"));
}

void TstFisDiagnostics::badOrMissingRange_reported() {
  const auto bad = parseFis(replaced(kTipper, "Range=[0 10]", "Range=[0 ten]"));
  QVERIFY(mentions(bad.problems, 15, "a Range is '[minimum maximum]', found '[0 ten]'"));
  QCOMPARE(bad.problems[0].column, 7);
  for (const char* range : {"Range=0 10", "Range=[0 5 10]", "Range=[0]", "Range=[0 10"}) {
    QVERIFY2(mentions(parseFis(replaced(kTipper, "Range=[0 10]", range)).problems, 15, "a Range"),
             range);
  }
  const auto missing = parseFis(replaced(kTipper, "Range=[0 30]\n", ""));
  QVERIFY(mentions(missing.problems, 28, "[Output1] 'tip' has no Range=[minimum maximum]"));
  // An inverted range parses; building refuses it on the variable's line.
  auto e = importFis(replaced(kTipper, "Range=[0 30]", "Range=[30 0]"));
  QVERIFY(!e.ok());
  QVERIFY2(e.message().find("line 28") != std::string::npos, e.message().c_str());
}

void TstFisDiagnostics::countsAndParameters_mismatchesReported() {
  auto problems = [](const std::string& from, const std::string& to) {
    return parseFis(replaced(kTipper, from, to)).problems;
  };
  QVERIFY(mentions(problems("NumInputs=2", "NumInputs=3"), 4,
                   "NumInputs=3, but the file has 2 [Input] sections"));
  QVERIFY(mentions(problems("NumOutputs=1", "NumOutputs=0"), 5,
                   "NumOutputs=0, but the file has 1 [Output] sections"));
  // Informational, as in fuzzylite: its own 5.x export wrote stale ones.
  QVERIFY(problems("NumRules=2", "NumRules=4").empty());
  QVERIFY(problems("NumMFs=3", "NumMFs=2").empty());
  const auto params = problems("[0 5 10]", "[0 5]");
  QVERIFY(mentions(params, 32, "MF1 of [Output1] 'tip' (trimf)"));
  QVERIFY2(mentions(params, 32, "takes"), joinDiagnostics(params).c_str());
  QVERIFY(mentions(problems("[0 5 10]", "[0 five 10]"), 32, "parameter 'five' is not a number"));
  QVERIFY(mentions(problems("MF2='generous'", "MF3='generous'"), 33, "'MF3' is MF number 2"));
  QVERIFY(mentions(problems("AndMethod='min'", "AndMethod='minimum'"), 7,
                   "unknown AndMethod 'minimum'"));
  QVERIFY(mentions(problems("DefuzzMethod='centroid'", "DefuzzMethod=''"), 11,
                   "every output needs a DefuzzMethod"));
  QVERIFY(mentions(problems("Name='food'", "Label='food'"), 22, "unknown key 'Label' in [Input2]"));
  // fuzzylite's class names are FIS names too.
  QVERIFY(problems("AndMethod='min'", "AndMethod='EinsteinProduct'").empty());
}

void TstFisDiagnostics::ruleSyntax_problemsReported() {
  auto rule = [](const std::string& r) {
    return parseFis(replaced(kTipper, "3 2, 2 (0.5) : 1", r)).problems;
  };
  QVERIFY(mentions(rule("3 2, 2 (0.5) : 3"), 37, "the connector after ':' is 1 (and) or 2 (or)"));
  QVERIFY(mentions(rule("3 2 2 (0.5) : 1"), 37, "a rule is 'input codes, output codes"));
  QVERIFY(mentions(rule("3, 2 (0.5) : 1"), 37, "the rule has 1 input codes before ','"));
  QVERIFY(mentions(rule("3 2, 2 2 (0.5) : 1"), 37, "the rule has 2 output codes after ','"));
  QVERIFY(
      mentions(rule("3 2, 2 (1.5) : 1"), 37, "the rule weight '1.5' must be a number in [0, 1"));
  QVERIFY(mentions(rule("3 2, 2 (half) : 1"), 37, "the rule weight 'half'"));
  QVERIFY(mentions(rule("3.7 2, 2 (0.5) : 1"), 37, "has no hedge for its fraction"));
  QVERIFY(mentions(rule("0.2 2, 2 (0.5) : 1"), 37, "names no MF"));
  QVERIFY(mentions(rule("3 2, 0.99 (0.5) : 1"), 37, "'any' (.99) cannot be concluded"));
  QVERIFY(mentions(rule("3 2, 0 (0.5) : 1"), 37, "the rule concludes nothing"));
  QVERIFY(mentions(rule("3 x, 2 (0.5) : 1"), 37, "the rule code 'x' is not a number"));
  QVERIFY(mentions(rule("3 2, 2 (0.5) : 1 : 2"), 37, "a rule has one ','"));
  // As fuzzylite reads it: the last word before ':' is the weight, parentheses or not.
  QVERIFY(rule("3 2, 2 0.5 : 1").empty());
  QVERIFY(mentions(parseFis(std::string(kTipper) + "[Extra]\nx=1\n").problems, 38,
                   "unknown section '[Extra]'"));
}

void TstFisDiagnostics::brokenText_neverThrows_alwaysReports() {
  // Truncations and byte flips of a real file: the importer reports or builds, never throws.
  // (The fuzzer goes much further; this keeps the obvious cases in the unit test.)
  std::mt19937 rng(3);
  const std::string base = kTipper;
  const std::string alphabet = "[]()=':,.-0123456789 \n\t#%abcMF";
  int failed = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string t = base.substr(0, rng() % (base.size() + 1));
    if (i % 2) {
      t = base;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) t[rng() % t.size()] = alphabet[rng() % alphabet.size()];
    }
    auto e = importFis(t);
    if (!e) {
      ++failed;
      QVERIFY(!e.message().empty());
    }
  }
  QVERIFY(failed > 1000);
  std::string huge = "[System]\n";
  for (int i = 0; i < 5000; ++i) huge += "garbage line\n";
  QCOMPARE(parseFis(huge).problems.size(), size_t(201));  // 200 and a count of the rest
}

QTEST_GUILESS_MAIN(TstFisDiagnostics)
#include "tst_fis_diagnostics.moc"
