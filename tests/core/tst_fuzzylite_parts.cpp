// Each part of fuzzylite 6 that heed reimplements, against fuzzylite itself (Debian
// libfuzzylite-dev): every term type's membership and Tsukamoto inverse, every T-norm, S-norm
// and hedge, Function formulas, every activation method and lock-previous (issue 14).
#include <QtTest>

#include <fl/Headers.h>

#include <cmath>
#include <memory>
#include <random>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_importer.h"

using namespace heed::core::fuzzy;

namespace {

double difference(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  if (std::isnan(a) || std::isnan(b)) return INFINITY;
  if (a == b) return 0;
  return std::abs(a - b);
}

struct TermCase {
  const char* type;
  std::vector<double> params;
};

// Every numeric term type, some with a height, some with parameters in unusual order.
const std::vector<TermCase> kTerms = {
    {"Triangle", {0.1, 0.4, 0.8}},
    {"Triangle", {0.1, 0.4, 0.8, 0.7}},
    {"Trapezoid", {0.0, 0.2, 0.5, 0.9}},
    {"Rectangle", {0.3, 0.6}},
    {"Ramp", {0.2, 0.7}},
    {"Ramp", {0.8, 0.1, 0.6}},
    {"Gaussian", {0.5, 0.2}},
    {"Bell", {0.5, 0.2, 2.5}},
    {"Sigmoid", {0.5, 12.0}},
    {"Sigmoid", {0.4, -20.0, 0.9}},
    {"ZShape", {0.2, 0.7}},
    {"SShape", {0.1, 0.6, 0.8}},
    {"PiShape", {0.1, 0.3, 0.6, 0.9}},
    {"Concave", {0.4, 0.6}},
    {"Concave", {0.8, 0.3, 0.9}},
    {"Cosine", {0.5, 0.6}},
    {"Spike", {0.4, 0.5}},
    {"Binary", {0.4, 1.0}},
    {"Binary", {0.6, -1.0, 0.5}},
    {"GaussianProduct", {0.3, 0.1, 0.6, 0.2}},
    {"SigmoidDifference", {0.3, 20.0, 15.0, 0.7}},
    {"SigmoidProduct", {0.3, 15.0, -20.0, 0.8}},
    {"Discrete", {0.0, 0.2, 0.3, 1.0, 0.5, 0.4, 0.9, 0.0}},
    {"Constant", {0.42}},
};

std::string joined(const std::vector<double>& p) {
  std::string s;
  for (double v : p) s += (s.empty() ? "" : " ") + QString::number(v, 'g', 17).toStdString();
  return s;
}

std::unique_ptr<fl::Term> theirTerm(const TermCase& c) {
  std::unique_ptr<fl::Term> t(fl::FactoryManager::instance()->term()->constructObject(c.type));
  t->configure(joined(c.params));
  return t;
}

const std::string kActivationEngine = R"(Engine: activations
InputVariable: a
  range: 0.000 1.000
  term: L Triangle 0.000 0.000 0.600
  term: M Triangle 0.200 0.500 0.800
  term: H Triangle 0.400 1.000 1.000
InputVariable: b
  range: 0.000 1.000
  term: L Ramp 0.700 0.000
  term: H Gaussian 0.800 0.250
OutputVariable: y
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 300
  default: nan
  lock-previous: false
  term: L Triangle 0.000 0.250 0.500
  term: M Triangle 0.250 0.500 0.750
  term: H Triangle 0.500 0.750 1.000
OutputVariable: held
  range: 0.000 1.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.250
  lock-previous: true
  term: lo Constant 0.100
  term: hi Linear 0.500 0.250 0.100
RuleBlock: chosen
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: METHOD
  rule: if a is L and b is L then y is H
  rule: if a is M then y is M
  rule: if a is H or b is H then y is L
  rule: if a is M and b is H then y is H with 0.6
  rule: if a is very H then y is M
RuleBlock: sometimes
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: none
  activation: General
  rule: if a is H and b is H then held is hi
  rule: if a is very L and b is somewhat L then held is lo
)";

}  // namespace

class TstFuzzyliteParts : public QObject {
  Q_OBJECT
 private slots:
  void everyTerm_membershipAndTsukamoto_asFuzzylite();
  void everyNorm_andHedge_asFuzzylite();
  void formulas_evaluateAsFuzzylite();
  void everyActivationMethod_andLockPrevious_asFuzzylite_data();
  void everyActivationMethod_andLockPrevious_asFuzzylite();
};

void TstFuzzyliteParts::everyTerm_membershipAndTsukamoto_asFuzzylite() {
  for (const TermCase& c : kTerms) {
    auto ours = makeTerm("t", c.type, c.params);
    QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
    QVERIFY2(validateTerm(*ours, 0, 1, false).ok(), c.type);
    auto theirs = theirTerm(c);
    double worst = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double x = -0.25 + 1.5 * i / 4000.0;  // beyond the range on both sides
      worst = std::max(worst, difference(ours->membership(x), theirs->membership(x)));
    }
    QVERIFY2(worst <= 1e-12, qPrintable(QString("%1 %2: membership differs by %3")
                                            .arg(c.type, QString::fromStdString(joined(c.params)))
                                            .arg(worst)));
    QCOMPARE(ours->monotonic(), theirs->isMonotonic());
    double worst_z = 0;
    for (int i = 1; i < 100; ++i) {
      const double w = i / 100.0;
      worst_z = std::max(worst_z,
                         difference(ours->tsukamoto(w, 0, 1, nullptr), theirs->tsukamoto(w, 0, 1)));
    }
    QVERIFY2(worst_z <= 1e-12,
             qPrintable(QString("%1: tsukamoto differs by %2").arg(c.type).arg(worst_z)));
  }
}

void TstFuzzyliteParts::everyNorm_andHedge_asFuzzylite() {
  std::vector<double> grid;
  for (int i = 0; i <= 40; ++i) grid.push_back(i / 40.0);
  grid.insert(grid.end(), {1e-7, 1.0 - 1e-7, 0.3333333, 0.6666667});
  auto* f = fl::FactoryManager::instance();
  for (TNorm n : allTNorms()) {
    std::unique_ptr<fl::TNorm> theirs(f->tnorm()->constructObject(toString(n)));
    QVERIFY2(theirs, toString(n));
    for (double a : grid) {
      for (double b : grid) {
        QVERIFY2(difference(apply(n, a, b), theirs->compute(a, b)) <= 1e-12,
                 qPrintable(QString("%1(%2, %3)").arg(toString(n)).arg(a).arg(b)));
      }
    }
  }
  for (SNorm n : allSNorms()) {
    std::unique_ptr<fl::SNorm> theirs(f->snorm()->constructObject(toString(n)));
    QVERIFY2(theirs, toString(n));
    for (double a : grid) {
      for (double b : grid) {
        QVERIFY2(difference(apply(n, a, b), theirs->compute(a, b)) <= 1e-12,
                 qPrintable(QString("%1(%2, %3)").arg(toString(n)).arg(a).arg(b)));
      }
    }
  }
  for (Hedge h :
       {Hedge::Not, Hedge::Very, Hedge::Somewhat, Hedge::Extremely, Hedge::Seldom, Hedge::Any}) {
    std::unique_ptr<fl::Hedge> theirs(f->hedge()->constructObject(toString(h)));
    QVERIFY2(theirs, toString(h));
    for (double x : grid) {
      QVERIFY2(difference(apply(h, x), theirs->hedge(x)) <= 1e-12,
               qPrintable(QString("%1(%2)").arg(toString(h)).arg(x)));
    }
  }
}

void TstFuzzyliteParts::formulas_evaluateAsFuzzylite() {
  const char* formulas[] = {
      "sin(x)/x",
      "fabs(x - 0.5) * 2",
      "x^2 + 3*x - 1",
      "2^x^0.5",
      "exp(~x) + log(x + 1)",
      "(x + 1) * (x - 1) / 4",
      "cos(x) - tan(x / 3)",
      "sqrt(x) % 0.3",
      "pow(x, 3) - atan2(x, 2)",
      "~x + 1",  // fuzzylite negates with ~ only           "max(x, 0.3) - min(x, 0.6)", "floor(x *
                 // 10) / 10",
  };
  for (const char* text : formulas) {
    auto ours = makeFunctionTerm("f", text);
    QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
    std::unique_ptr<fl::Function> theirs;
    try {
      theirs.reset(fl::Function::create("f", text));
    } catch (const std::exception& e) {
      QFAIL(qPrintable(QString("fuzzylite refuses '%1': %2").arg(text, e.what())));
    }
    double worst = 0;
    for (int i = 1; i <= 500; ++i) {
      const double x = i / 250.0;
      worst = std::max(worst, difference(ours->membership(x), theirs->membership(x)));
    }
    QVERIFY2(worst <= 1e-12, qPrintable(QString("'%1' differs by %2").arg(text).arg(worst)));
  }
  auto bad = makeFunctionTerm("f", "sin(x");
  QVERIFY(!bad);
  QVERIFY2(QString::fromStdString(bad.message()).contains("missing ')'"), bad.message().c_str());
  auto unknown = makeFunctionTerm("f", "sine(x)");
  QVERIFY(!unknown);
  QVERIFY2(QString::fromStdString(unknown.message()).contains("unknown function 'sine'"),
           unknown.message().c_str());
}

void TstFuzzyliteParts::everyActivationMethod_andLockPrevious_asFuzzylite_data() {
  QTest::addColumn<QString>("method");
  for (const char* m :
       {"General", "Proportional", "Threshold >= 0.3", "Threshold < 0.5", "Threshold == 0.0",
        "Threshold != 0.4", "Threshold > 0.2", "Threshold <= 0.6", "First 1 0.0", "First 2 0.3",
        "Last 1 0.0", "Last 2 0.2", "Highest 1", "Highest 2", "Lowest 1", "Lowest 3"}) {
    QTest::newRow(m) << QString(m);
  }
}

void TstFuzzyliteParts::everyActivationMethod_andLockPrevious_asFuzzylite() {
  QFETCH(QString, method);
  std::string text = kActivationEngine;
  text.replace(text.find("METHOD"), 6, method.toStdString());
  BuildOptions mid;
  mid.exact_integration = false;  // the same midpoint method as fuzzylite at the same resolution
  auto ours = importFll(text, mid);
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  std::unique_ptr<fl::Engine> theirs(fl::FllImporter().fromString(text));
  Workspace ws(*ours);
  std::vector<double> out(2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  int held = 0;
  for (int i = 0; i < 2000; ++i) {
    const double a = u(rng), b = u(rng);
    ours->evaluate(std::vector<double>{a, b}, out, ws);
    theirs->setInputValue("a", a);
    theirs->setInputValue("b", b);
    theirs->process();
    worst = std::max(worst, difference(out[0], theirs->getOutputValue("y")));
    worst = std::max(worst, difference(out[1], theirs->getOutputValue("held")));
    if (theirs->getOutputVariable("held")->fuzzyOutput()->isEmpty()) ++held;
  }
  qInfo("%s: max |heed - fuzzylite| = %.3g; %d of 2000 steps held the previous value",
        qPrintable(method), worst, held);
  QVERIFY(held > 100);  // lock-previous is exercised
  QVERIFY2(worst <= 1e-9, qPrintable(QString("differs by %1").arg(worst)));
}

QTEST_GUILESS_MAIN(TstFuzzyliteParts)
#include "tst_fuzzylite_parts.moc"
