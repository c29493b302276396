// The Mamdani engine: rule evaluation (norms, hedges, weights, parentheses), defuzzifiers on
// hand-integrated sets, exact vs midpoint integration, NaN / out-of-range inputs, the trace,
// and that evaluation without a trace allocates nothing, nor with a trace that is refilled in
// place (issue 3, core/README.md §12).
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "app/common/allocation_counter.h"
#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_importer.h"

using namespace heed::core::fuzzy;

namespace {

// Inputs a, b, c in [0, 1] each with one term X = Ramp 0 1 (degree = value); output o in
// [0, 1] with the terms below.
std::string engineText(const std::string& out_terms, const std::string& rules,
                       const std::string& conj = "Minimum", const std::string& disj = "Maximum",
                       const std::string& impl = "Minimum", const std::string& agg = "Maximum",
                       const std::string& defuzz = "Centroid 1000") {
  std::string s = "Engine: t\n";
  for (const char* v : {"a", "b", "c"}) {
    s += std::string("InputVariable: ") + v + "\n  range: 0 1\n  term: X Ramp 0 1\n";
  }
  s += "OutputVariable: o\n  range: 0 1\n  aggregation: " + agg + "\n  defuzzifier: " + defuzz +
       "\n  default: nan\n" + out_terms + "RuleBlock: r\n  conjunction: " + conj +
       "\n  disjunction: " + disj + "\n  implication: " + impl + "\n  activation: General\n" +
       rules;
  return s;
}

Engine build(const std::string& text, BuildOptions o = {}) {
  auto e = importFll(text, o);
  if (!e) qFatal("%s", e.message().c_str());
  return std::move(*e);
}

double eval(const Engine& e, double a, double b = 0, double c = 0, FuzzyTrace* trace = nullptr) {
  Workspace ws(e);
  double in[3] = {a, b, c}, out[1] = {0};
  e.evaluate(in, out, ws, trace);
  return out[0];
}

double firing(const std::string& antecedent, double a, double b, double c,
              const std::string& conj = "Minimum", const std::string& disj = "Maximum") {
  std::string rule = "if " + antecedent + " then o is T";
  if (const size_t w = antecedent.find(" with "); w != std::string::npos) {  // weight goes last
    rule = "if " + antecedent.substr(0, w) + " then o is T" + antecedent.substr(w);
  }
  const Engine e =
      build(engineText("  term: T Triangle 0 0.5 1\n", "  rule: " + rule + "\n", conj, disj));
  FuzzyTrace t;
  eval(e, a, b, c, &t);
  return t.rules.at(0).firing;
}

const std::string kRampTerm = "  term: R Ramp 0 1\n";  // μ(x) = x on the output

}  // namespace

class TstFuzzyEngine : public QObject {
  Q_OBJECT
 private slots:
  void rules_normsHedgesWeights_fireAsComputed_data();
  void rules_normsHedgesWeights_fireAsComputed();
  void centroid_clippedRamp_isElevenEighteenths();
  void centroid_productImplication_isTwoThirds();
  void aggregation_maximumAndAlgebraicSum_handIntegrated();
  void bisector_clippedRamp_halvesTheArea();
  void maxima_clippedRamp_plateauEnds();
  void exactIntegration_interestEngine_matchesFineMidpoint_data();
  void exactIntegration_interestEngine_matchesFineMidpoint();
  void trace_aggregatedSet_samePointsAsEvaluatedOneByOne();
  void noRuleFires_defaultValue();
  void nanInput_flaggedAndNoEvidence();
  void outOfRange_lockRange_clampedAndFlagged();
  void outOfRange_noLockRange_rawValueAsFuzzylite();
  void trace_interestEngine_describesEverything();
  void evaluate_withoutTrace_allocatesNothing();
  void evaluate_reusedTrace_allocatesNothingAfterFirst();
};

void TstFuzzyEngine::rules_normsHedgesWeights_fireAsComputed_data() {
  QTest::addColumn<QString>("antecedent");
  QTest::addColumn<QString>("conj");
  QTest::addColumn<QString>("disj");
  QTest::addColumn<double>("expected");
  // a = 0.3, b = 0.6, c = 0.8
  QTest::newRow("and min") << "a is X and b is X"
                           << "Minimum"
                           << "Maximum" << 0.3;
  QTest::newRow("and product") << "a is X and b is X"
                               << "AlgebraicProduct"
                               << "Maximum" << 0.18;
  QTest::newRow("or max") << "a is X or b is X"
                          << "Minimum"
                          << "Maximum" << 0.6;
  QTest::newRow("or sum") << "a is X or b is X"
                          << "Minimum"
                          << "AlgebraicSum" << 0.72;
  QTest::newRow("not") << "a is not X"
                       << "Minimum"
                       << "Maximum" << 0.7;
  QTest::newRow("very") << "b is very X"
                        << "Minimum"
                        << "Maximum" << 0.36;
  QTest::newRow("somewhat") << "a is somewhat X"
                            << "Minimum"
                            << "Maximum" << std::sqrt(0.3);
  QTest::newRow("extremely") << "c is extremely X"
                             << "Minimum"
                             << "Maximum" << 1 - 2 * 0.2 * 0.2;
  QTest::newRow("seldom") << "a is seldom X"
                          << "Minimum"
                          << "Maximum" << std::sqrt(0.15);
  QTest::newRow("not very (very first)") << "b is not very X"
                                         << "Minimum"
                                         << "Maximum" << 0.64;
  QTest::newRow("any") << "a is any"
                       << "Minimum"
                       << "Maximum" << 1.0;
  QTest::newRow("and before or") << "a is X or b is X and c is X"
                                 << "Minimum"
                                 << "Maximum" << 0.6;
  QTest::newRow("parentheses") << "(a is X or b is X) and c is not X"
                               << "Minimum"
                               << "Maximum" << 0.2;
  QTest::newRow("weight") << "b is X with 0.5"
                          << "Minimum"
                          << "Maximum" << 0.3;
}

void TstFuzzyEngine::rules_normsHedgesWeights_fireAsComputed() {
  QFETCH(QString, antecedent);
  QFETCH(QString, conj);
  QFETCH(QString, disj);
  QFETCH(double, expected);
  std::string a = antecedent.toStdString();
  const double got = firing(a, 0.3, 0.6, 0.8, conj.toStdString(), disj.toStdString());
  QVERIFY2(std::abs(got - expected) < 1e-12,
           qPrintable(QString("got %1, expected %2").arg(got).arg(expected)));
}

void TstFuzzyEngine::centroid_clippedRamp_isElevenEighteenths() {
  // min(x, 0.5) on [0, 1]: area 3/8, moment 11/48 → 11/18.
  const Engine e = build(engineText(kRampTerm, "  rule: if a is X then o is R\n"));
  QVERIFY(std::abs(eval(e, 0.5) - 11.0 / 18.0) < 1e-14);
  BuildOptions mid;
  mid.exact_integration = false;  // fuzzylite's midpoint rule at 1000 samples: error O(dx²)
  QVERIFY(std::abs(eval(build(engineText(kRampTerm, "  rule: if a is X then o is R\n"), mid), 0.5) -
                   11.0 / 18.0) < 1e-6);
}

void TstFuzzyEngine::centroid_productImplication_isTwoThirds() {
  const Engine e = build(engineText(kRampTerm, "  rule: if a is X then o is R\n", "Minimum",
                                    "Maximum", "AlgebraicProduct"));
  QVERIFY(std::abs(eval(e, 0.5) - 2.0 / 3.0) < 1e-14);
}

void TstFuzzyEngine::aggregation_maximumAndAlgebraicSum_handIntegrated() {
  // A = Rectangle 0 0.5 fired 0.6, B = Rectangle 0.25 1 fired 0.4.
  const std::string terms = "  term: A Rectangle 0 0.5\n  term: B Rectangle 0.25 1\n";
  const std::string rules = "  rule: if a is X then o is A\n  rule: if b is X then o is B\n";
  // Maximum: 0.6 on [0, .5], 0.4 on (.5, 1] → area 0.5, moment 0.225 → 0.45.
  QVERIFY(std::abs(eval(build(engineText(terms, rules)), 0.6, 0.4) - 0.45) < 1e-13);
  // AlgebraicSum: 0.6, 0.76, 0.4 on the three pieces → area 0.54, moment 0.24 → 4/9
  // (midpoint rule; exact here because the jumps fall between samples).
  const double sum = eval(
      build(engineText(terms, rules, "Minimum", "Maximum", "Minimum", "AlgebraicSum")), 0.6, 0.4);
  QVERIFY2(std::abs(sum - 4.0 / 9.0) < 1e-12, qPrintable(QString::number(sum, 'g', 17)));
}

void TstFuzzyEngine::bisector_clippedRamp_halvesTheArea() {
  // min(x, 0.5): area 3/8; half 3/16 is reached at 0.625 — exactly, and within the sample
  // spacing by fuzzylite's midpoint method.
  const std::string text = engineText(kRampTerm, "  rule: if a is X then o is R\n", "Minimum",
                                      "Maximum", "Minimum", "Maximum", "Bisector 1000");
  QVERIFY(std::abs(eval(build(text), 0.5) - 0.625) <= 1e-14);
  BuildOptions mid;
  mid.exact_integration = false;
  QVERIFY(std::abs(eval(build(text, mid), 0.5) - 0.625) <= 1e-3);
}

void TstFuzzyEngine::maxima_clippedRamp_plateauEnds() {
  // min(x, 0.5) is maximal on [0.5, 1]: mean 0.75, smallest 0.5, largest 1 (within dx/2).
  auto run = [&](const char* d) {
    return eval(build(engineText(kRampTerm, "  rule: if a is X then o is R\n", "Minimum", "Maximum",
                                 "Minimum", "Maximum", std::string(d) + " 1000")),
                0.5);
  };
  QVERIFY(std::abs(run("MeanOfMaximum") - 0.75) <= 5e-4);
  QVERIFY(std::abs(run("SmallestOfMaximum") - 0.5) <= 5e-4 + 1e-9);
  QVERIFY(std::abs(run("LargestOfMaximum") - 1.0) <= 5e-4 + 1e-9);
}

void TstFuzzyEngine::exactIntegration_interestEngine_matchesFineMidpoint_data() {
  QTest::addColumn<int>("type");
  QTest::addColumn<double>("bound");
  // Midpoint error at 200,000 samples over [0, 1]: O(dx²) for the centroid; the bisector's
  // interpolated meeting point within dx = 5e-6.
  QTest::newRow("Centroid") << int(DefuzzifierType::Centroid) << 1e-8;
  QTest::newRow("Bisector") << int(DefuzzifierType::Bisector) << 5e-6;
}

void TstFuzzyEngine::exactIntegration_interestEngine_matchesFineMidpoint() {
  QFETCH(int, type);
  QFETCH(double, bound);
  auto file = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY2(file.ok(), file.ok() ? "" : file.message().c_str());
  EngineSpec spec = file->spec();
  spec.outputs[0].defuzzifier.type = static_cast<DefuzzifierType>(type);
  auto exact = Engine::build(spec);
  QVERIFY(exact.ok());
  EngineSpec fine = spec;
  fine.outputs[0].defuzzifier.resolution = 200000;
  BuildOptions mid;
  mid.exact_integration = false;
  auto sampled = Engine::build(fine, mid);
  QVERIFY(sampled.ok());
  Workspace w1(*exact), w2(*sampled);
  double worst = 0;
  std::srand(3);
  for (int i = 0; i < 300; ++i) {
    double in[3] = {6.0 * std::rand() / RAND_MAX, -90 + 180.0 * std::rand() / RAND_MAX,
                    1.0 * std::rand() / RAND_MAX};
    double o1[1], o2[1];
    exact->evaluate(in, o1, w1);
    sampled->evaluate(in, o2, w2);
    worst = std::max(worst, std::abs(o1[0] - o2[0]));
  }
  qInfo("exact vs 200000-sample midpoint %s: max |diff| = %.3g", QTest::currentDataTag(), worst);
  QVERIFY(worst < bound);
}

void TstFuzzyEngine::noRuleFires_defaultValue() {
  const Engine e = build(engineText(kRampTerm, "  rule: if a is X then o is R\n"));
  QVERIFY(std::isnan(eval(e, 0.0)));  // default: nan, as fuzzylite
}

void TstFuzzyEngine::nanInput_flaggedAndNoEvidence() {
  auto e = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY(e.ok());
  Workspace ws(*e);
  FuzzyTrace t;
  double in[3] = {std::nan(""), 0.0, 0.9}, out[1];
  e->evaluate(in, out, ws, &t);
  QCOMPARE(t.inputs[0].in_range, false);
  QVERIFY(t.inputs[1].in_range && t.inputs[2].in_range);
  for (const auto& d : t.inputs[0].terms) QCOMPARE(d.degree, 0.0);
  QCOMPARE(out[0], 0.0);  // no rule fires: interest.fll's default
  for (const auto& r : t.rules) QCOMPARE(r.firing, 0.0);
}

void TstFuzzyEngine::outOfRange_lockRange_clampedAndFlagged() {
  auto e = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY(e.ok());
  Workspace ws(*e);
  FuzzyTrace t;
  double far[3] = {10.0, 120.0, 1.7}, edge[3] = {6.0, 90.0, 1.0}, o1[1], o2[1];
  e->evaluate(far, o1, ws, &t);
  for (const auto& i : t.inputs) QCOMPARE(i.in_range, false);
  QCOMPARE(t.inputs[0].used, 6.0);
  e->evaluate(edge, o2, ws);
  QCOMPARE(o1[0], o2[0]);
}

void TstFuzzyEngine::outOfRange_noLockRange_rawValueAsFuzzylite() {
  // lock-range: false (the FLL default): terms see the raw value, so past a shoulder's end
  // the degree is 0, exactly as fuzzylite.
  const Engine e =
      build(engineText("  term: T Triangle 0 0.5 1\n", "  rule: if a is X then o is T\n"));
  FuzzyTrace t;
  eval(e, 2.0, 0, 0, &t);
  QCOMPARE(t.inputs[0].in_range, false);
  QCOMPARE(t.inputs[0].terms[0].degree, 1.0);  // Ramp 0 1 at 2
  QCOMPARE(t.inputs[0].used, 2.0);
}

void TstFuzzyEngine::trace_interestEngine_describesEverything() {
  auto e = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY(e.ok());
  Workspace ws(*e);
  FuzzyTrace t;
  double in[3] = {1.5, 10.0, 0.9}, out[1];
  e->evaluate(in, out, ws, &t);
  QCOMPARE(t.inputs.size(), size_t(3));
  QCOMPARE(t.inputs[0].variable, std::string("Distance"));
  QCOMPARE(t.inputs[0].terms[0].degree, 0.5);   // Low: Trapezoid 0 0 1 2 at 1.5
  QCOMPARE(t.inputs[0].terms[1].degree, 0.5);   // Medium: Triangle 1 2 3.5
  QCOMPARE(t.inputs[1].terms[1].degree, 0.75);  // Center: Trapezoid -25 -5 5 25 at 10
  QCOMPARE(t.inputs[1].terms[2].degree, 0.2);   // Left: Trapezoid 5 30 90 90 at 10
  QCOMPARE(t.rules.size(), size_t(27));
  // "if Attention is High and Distance is Low and Angle is Center then Interest is VeryHigh"
  QCOMPARE(t.rules[1].firing, 0.5);
  QVERIFY(t.rules[1].text.find("VeryHigh") != std::string::npos);
  QCOMPARE(t.outputs.size(), size_t(1));
  const OutputTrace& o = t.outputs[0];
  QCOMPARE(o.aggregated.size(), size_t(101));
  QCOMPARE(o.clipped[4].term, std::string("VeryHigh"));
  QCOMPARE(o.clipped[4].degree, 0.5);
  QCOMPARE(o.clipped[3].degree, 0.5);  // High: from Center/Medium (0.5) and Left/Low (0.2)
  QCOMPARE(o.crisp, out[0]);
  QCOMPARE(o.aggregated.back(), 0.5f);  // VeryHigh clipped at 0.5 at x = 1
  QVERIFY(out[0] > 0.6 && out[0] < 0.9);
}

void TstFuzzyEngine::evaluate_withoutTrace_allocatesNothing() {
  auto e = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY(e.ok());
  Workspace ws(*e);
  double in[3] = {1.0, 0.0, 0.5}, out[1];
  e->evaluate(in, out, ws);  // warm
  const heed::app::AllocationScope allocations;
  for (int i = 0; i < 1000; ++i) {
    in[0] = 6.0 * i / 1000;
    in[1] = -90 + 180.0 * i / 1000;
    in[2] = (i % 100) / 100.0;
    e->evaluate(in, out, ws);
  }
  QCOMPARE(allocations.count().allocations, std::uint64_t{0});
}

void TstFuzzyEngine::evaluate_reusedTrace_allocatesNothingAfterFirst() {
  auto e = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY(e.ok());
  Workspace ws(*e);
  FuzzyTrace t;
  double in[3] = {1.0, 0.0, 0.5}, out[1];
  {
    const heed::app::AllocationScope first;
    e->evaluate(in, out, ws, &t);  // the first call sizes the trace (names, rule text, vectors)
    QVERIFY(first.count().allocations > 0);
  }
  const heed::app::AllocationScope allocations;
  for (int i = 0; i < 1000; ++i) {
    in[0] = 6.0 * i / 1000;
    in[1] = -90 + 180.0 * i / 1000;
    in[2] = (i % 100) / 100.0;
    e->evaluate(in, out, ws, &t);
  }
  QCOMPARE(allocations.count().allocations, std::uint64_t{0});
  // Still the full, current trace: the console reads names and rule text from it.
  QCOMPARE(t.inputs[0].variable, std::string("Distance"));
  QCOMPARE(t.inputs[0].value, in[0]);
  QCOMPARE(t.rules.size(), e->ruleCount());
  QVERIFY(t.rules[0].text.find("then Interest is") != std::string::npos);
  QCOMPARE(t.outputs[0].crisp, out[0]);
  Workspace fresh(*e);
  FuzzyTrace again;
  double out2[1];
  e->evaluate(in, out2, fresh, &again);
  QCOMPARE(out2[0], out[0]);
  for (size_t r = 0; r < t.rules.size(); ++r) {
    QCOMPARE(t.rules[r].text, again.rules[r].text);
    QCOMPARE(t.rules[r].firing, again.rules[r].firing);
  }
  QCOMPARE(t.outputs[0].aggregated, again.outputs[0].aggregated);
}

void TstFuzzyEngine::trace_aggregatedSet_samePointsAsEvaluatedOneByOne() {
  // The trace samples the set from the exact integration's pieces; the midpoint engine
  // evaluates every point: the two drawings agree (to float precision) on every input.
  auto file = importFllFile(std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/interest.fll");
  QVERIFY(file.ok());
  for (auto type : {DefuzzifierType::Centroid, DefuzzifierType::Bisector}) {
    EngineSpec spec = file->spec();
    spec.outputs[0].defuzzifier.type = type;
    auto pieces = Engine::build(spec);
    BuildOptions mid;
    mid.exact_integration = false;
    auto points = Engine::build(spec, mid);
    QVERIFY(pieces.ok() && points.ok());
    Workspace w1(*pieces), w2(*points);
    FuzzyTrace t1, t2;
    std::srand(11);
    double worst = 0;
    for (int i = 0; i < 500; ++i) {
      double in[3] = {6.0 * std::rand() / RAND_MAX, -90 + 180.0 * std::rand() / RAND_MAX,
                      1.0 * std::rand() / RAND_MAX};
      double o1[1], o2[1];
      pieces->evaluate(in, o1, w1, &t1);
      points->evaluate(in, o2, w2, &t2);
      QCOMPARE(t1.outputs[0].aggregated.size(), t2.outputs[0].aggregated.size());
      for (size_t k = 0; k < t1.outputs[0].aggregated.size(); ++k) {
        worst = std::max(
            worst, double(std::abs(t1.outputs[0].aggregated[k] - t2.outputs[0].aggregated[k])));
      }
    }
    QVERIFY2(worst <= 1e-6, qPrintable(QString("%1: %2").arg(toString(type)).arg(worst)));
  }
}

QTEST_APPLESS_MAIN(TstFuzzyEngine)
#include "tst_fuzzy_engine.moc"
