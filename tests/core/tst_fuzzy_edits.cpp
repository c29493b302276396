// Live edits of a FuzzySystem: accepted edits publish a new engine, bad ones are refused with
// their reason and the running engine keeps evaluating unchanged; evaluation on one thread
// while another edits sees only whole engines (issue 3).
#include <QtTest>

#include <atomic>
#include <cmath>
#include <thread>

#include "core/fuzzy/fll/fll_importer.h"
#include "core/fuzzy/fuzzy_system.h"

using namespace heed::core::fuzzy;
using heed::core::Status;

namespace {

std::string interestText() {
  return *readTextFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
}

FuzzySystem makeSystem() {
  auto s = FuzzySystem::fromFll(interestText());
  if (!s) qFatal("%s", s.message().c_str());
  return std::move(*s);
}

double interest(const FuzzySystem& s, double d, double a, double att) {
  auto e = s.snapshot();
  Workspace ws(*e);
  double in[3] = {d, a, att}, out[1];
  e->evaluate(in, out, ws);
  return out[0];
}

// A grid of inputs evaluated on the current engine: "unchanged" means bit-identical here.
std::vector<double> probe(const FuzzySystem& s) {
  std::vector<double> r;
  for (double d : {0.5, 1.5, 2.5, 4.0})
    for (double a : {-60.0, -10.0, 0.0, 20.0})
      for (double att : {0.1, 0.5, 0.9}) r.push_back(interest(s, d, a, att));
  return r;
}

void expectRefused(FuzzySystem& s, const Status& st, const QString& message) {
  QVERIFY(!st.ok());
  QVERIFY2(QString::fromStdString(st.message()).contains(message), st.message().c_str());
  Q_UNUSED(s);
}

}  // namespace

class TstFuzzyEdits : public QObject {
  Q_OBJECT
 private slots:
  void setTerm_valid_publishesNewEngine();
  void setTerm_cLessThanB_refusedEngineUnchanged();
  void setTerm_unknownTermOrVariable_refused();
  void setTerm_outsideRangeOrNaN_refused();
  void setFunction_formula_evaluatedOrRefusedWithWhere();
  void setRule_unknownVariable_refusedEngineUnchanged();
  void addRemoveRule_valid_applied();
  void loadFll_truncated_refusedEngineUnchanged();
  void loadFll_valid_replacesWhole();
  void snapshot_heldAcrossEdit_staysTheOldEngine();
  void concurrent_evaluateWhileEditing_seesWholeEngines();
};

void TstFuzzyEdits::setTerm_valid_publishesNewEngine() {
  FuzzySystem s = makeSystem();
  const double before = interest(s, 1.5, 0, 0.9);
  const std::vector<double> p{0, 0, 1.5, 2.5};  // "Low" distance reaches further
  QVERIFY(s.setTerm("Distance", "Low", p).ok());
  QCOMPARE(s.version(), std::uint64_t(1));
  QVERIFY(interest(s, 1.5, 0, 0.9) > before);
  const std::vector<double> tri{0.0, 0.5, 1.5};
  QVERIFY(s.setTerm("Distance", "Low", "Triangle", tri).ok());  // type change
  QCOMPARE(std::string(s.snapshot()->spec().inputs[0].terms[0].typeName()),
           std::string("Triangle"));
}

void TstFuzzyEdits::setFunction_formula_evaluatedOrRefusedWithWhere() {
  FuzzySystem s = makeSystem();
  // "Low" distance as a formula of x: 1 at 0 m, falling to e^-2 at 2 m.
  QVERIFY(s.setFunction("Distance", "Low", "exp(-x)").ok());
  const Term& low = s.snapshot()->spec().inputs[0].terms[0];
  QCOMPARE(std::string(low.typeName()), std::string("Function"));
  QVERIFY(std::abs(low.membership(2.0) - std::exp(-2.0)) < 1e-12);
  const auto version = s.version();
  expectRefused(s, s.setFunction("Distance", "Low", "exp(-x"), "column");
  expectRefused(s, s.setFunction("Distance", "Low", "exp(-Speed)"), "Speed");
  expectRefused(s, s.setFunction("Distance", "Far", "x"), "no term 'Far'");
  QCOMPARE(s.version(), version);  // nothing refused was published
}

void TstFuzzyEdits::setTerm_cLessThanB_refusedEngineUnchanged() {
  FuzzySystem s = makeSystem();
  const auto before = probe(s);
  const std::vector<double> bad{1.0, 2.0, 1.5};
  expectRefused(s, s.setTerm("Distance", "Medium", bad),
                "variable 'Distance': term 'Medium' (Triangle): c = 1.5 is less than b = 2");
  const std::vector<double> trap{2.0, 3.5, 3.0, 6.0};
  expectRefused(s, s.setTerm("Distance", "High", trap), "c = 3 is less than b = 3.5");
  QCOMPARE(s.version(), std::uint64_t(0));
  QCOMPARE(probe(s), before);
}

void TstFuzzyEdits::setTerm_unknownTermOrVariable_refused() {
  FuzzySystem s = makeSystem();
  const auto before = probe(s);
  const std::vector<double> p{0, 1, 2};
  expectRefused(s, s.setTerm("Distance", "VeryFar", p),
                "variable 'Distance' has no term 'VeryFar'");
  expectRefused(s, s.setTerm("Speed", "Low", p), "unknown variable 'Speed'");
  expectRefused(s, s.setTerm("Distance", "Medium", "Cauchy", p), "unsupported term type 'Cauchy'");
  expectRefused(s, s.setTerm("Distance", "Medium", std::vector<double>{1, 2}),
                "Triangle takes 3 parameters (or 4 with a height), got 2");
  QCOMPARE(probe(s), before);
}

void TstFuzzyEdits::setTerm_outsideRangeOrNaN_refused() {
  FuzzySystem s = makeSystem();
  const auto before = probe(s);
  expectRefused(s, s.setTerm("Distance", "High", std::vector<double>{2, 3.5, 6, 8}),
                "d = 8 lies outside the range [0, 6]");
  expectRefused(s, s.setTerm("Distance", "Medium", std::vector<double>{1, std::nan(""), 3}),
                "parameter 2 is NaN");
  expectRefused(s, s.setTerm("Distance", "Medium", std::vector<double>{1, 2, INFINITY}),
                "c = inf is not finite");
  QCOMPARE(probe(s), before);
}

void TstFuzzyEdits::setRule_unknownVariable_refusedEngineUnchanged() {
  FuzzySystem s = makeSystem();
  const auto before = probe(s);
  expectRefused(s, s.setRule(0, "if Speed is Low then Interest is High"),
                "column 4: unknown input variable 'Speed'");
  expectRefused(s, s.setRule(0, "if Distance is Near then Interest is High"),
                "unknown term 'Near' of 'Distance'");
  expectRefused(s, s.setRule(0, "if Distance is Low then Mood is High"),
                "unknown output variable 'Mood'");
  expectRefused(s, s.setRule(99, "if Distance is Low then Interest is High"),
                "no rule 99 (the block has 27 rules)");
  QCOMPARE(probe(s), before);
  QCOMPARE(s.snapshot()->spec().blocks[0].rules[0].text,
           std::string(
               "if Attention is High and Distance is Low and Angle is Left then Interest is High"));
}

void TstFuzzyEdits::addRemoveRule_valid_applied() {
  FuzzySystem s = makeSystem();
  QVERIFY(s.setRule(0,
                    "if Attention is very High and Distance is Low and Angle is Left then Interest "
                    "is VeryHigh")
              .ok());
  QVERIFY(s.addRule("if Distance is Low and Angle is any then Interest is Medium with 0.2").ok());
  QCOMPARE(s.snapshot()->ruleCount(), size_t(28));
  QVERIFY(s.removeRule(27).ok());
  QVERIFY(s.removeRule(0).ok());
  QCOMPARE(s.snapshot()->ruleCount(), size_t(26));
  QCOMPARE(s.version(), std::uint64_t(4));
}

void TstFuzzyEdits::loadFll_truncated_refusedEngineUnchanged() {
  FuzzySystem s = makeSystem();
  const auto before = probe(s);
  const std::string text = interestText();
  const std::string cut =
      text.substr(0, text.find("and Angle is Center then Interest is VeryHigh") + 10);
  const Status st = s.loadFll(cut);
  QVERIFY(!st.ok());
  QVERIFY2(QString::fromStdString(st.message()).contains("column 59: expected 'is' after 'Angle'"),
           st.message().c_str());
  QVERIFY(QString::fromStdString(st.message()).startsWith("line "));
  QCOMPARE(probe(s), before);
  QCOMPARE(s.version(), std::uint64_t(0));
}

void TstFuzzyEdits::loadFll_valid_replacesWhole() {
  FuzzySystem s = makeSystem();
  std::string text = interestText();
  text.replace(text.find("term: Medium Triangle 1.000 2.000 3.500"), 39,
               "term: Medium Triangle 1.000 2.500 3.500");
  QVERIFY(s.loadFll(text).ok());
  QCOMPARE(s.snapshot()->spec().inputs[0].terms[1].parameters()[1], 2.5);
  // A live load must keep every vertex inside its range.
  std::string outside = text;
  outside.replace(outside.find("term: Low Trapezoid 0.000 0.000 1.000 2.000"), 43,
                  "term: Low Trapezoid -1.000 0.000 1.000 2.000");
  expectRefused(s, s.loadFll(outside),
                "line 20: input variable 'Distance': term 'Low' (Trapezoid): a = -1 lies outside "
                "the range [0, 6]");
}

void TstFuzzyEdits::snapshot_heldAcrossEdit_staysTheOldEngine() {
  FuzzySystem s = makeSystem();
  const auto old = s.snapshot();
  QVERIFY(s.setTerm("Attention", "High", std::vector<double>{0.7, 0.9, 1, 1}).ok());
  QCOMPARE(old->spec().inputs[2].terms[2].parameters()[0], 0.55);
  QCOMPARE(s.snapshot()->spec().inputs[2].terms[2].parameters()[0], 0.7);
}

void TstFuzzyEdits::concurrent_evaluateWhileEditing_seesWholeEngines() {
  // The editor alternates "Low" distance between two shapes; the evaluator must always get
  // exactly one of the two engines' answers — never a half-edited mixture, never a crash.
  FuzzySystem s = makeSystem();
  const std::vector<double> a{0, 0, 1, 2}, b{0, 0, 1.8, 3.2};
  const double in_probe[3] = {1.6, 3.0, 0.8};
  double expected_a = 0, expected_b = 0;
  QVERIFY(s.setTerm("Distance", "Low", b).ok());
  expected_b = interest(s, 1.6, 3.0, 0.8);
  QVERIFY(s.setTerm("Distance", "Low", a).ok());
  expected_a = interest(s, 1.6, 3.0, 0.8);
  QVERIFY(expected_a != expected_b);

  constexpr int kEdits = 400;
  std::atomic<bool> done{false};
  std::atomic<int> bad{0}, evaluations{0};
  std::thread reader([&] {
    Workspace ws;
    double out[1];
    while (!done.load() || evaluations.load() < 100) {
      auto e = s.snapshot();
      e->evaluate(in_probe, out, ws);
      if (out[0] != expected_a && out[0] != expected_b) ++bad;
      ++evaluations;
    }
  });
  for (int i = 0; i < kEdits; ++i) {
    if (!s.setTerm("Distance", "Low", (i % 2) ? a : b).ok()) ++bad;
  }
  done = true;
  reader.join();
  QCOMPARE(bad.load(), 0);
  QVERIFY(evaluations.load() >= 100);
  QCOMPARE(s.version(), std::uint64_t(2 + kEdits));
}

QTEST_APPLESS_MAIN(TstFuzzyEdits)
#include "tst_fuzzy_edits.moc"
