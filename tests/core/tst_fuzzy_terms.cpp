// Hand-computed membership of every term type, every hedge, t-norm and s-norm (issue 3).
#include <QtTest>

#include <cmath>

#include "core/fuzzy/norm/norm.h"
#include "core/fuzzy/rule/hedge.h"
#include "core/fuzzy/term/term.h"

using namespace heed::core::fuzzy;

namespace {
Term make(const char* type, std::vector<double> p) {
  auto t = makeTerm("T", type, p);
  if (!t) qFatal("%s", t.message().c_str());
  return *t;
}
}  // namespace

class TstFuzzyTerms : public QObject {
  Q_OBJECT
 private slots:
  void membership_handComputed_matches_data();
  void membership_handComputed_matches();
  void height_optionalLastParameter_scalesAndExports();
  void makeTerm_badInput_refusedWithReason();
  void validateTerm_unorderedOrOutside_refusedWithReason();
  void hedges_fuzzyliteDefinitions_match();
  void norms_handComputed_match();
};

void TstFuzzyTerms::membership_handComputed_matches_data() {
  QTest::addColumn<QString>("type");
  QTest::addColumn<QVector<double>>("params");
  QTest::addColumn<double>("x");
  QTest::addColumn<double>("expected");
  using V = QVector<double>;
  QTest::newRow("triangle rising") << "Triangle" << V{0, 1, 3} << 0.5 << 0.5;
  QTest::newRow("triangle peak") << "Triangle" << V{0, 1, 3} << 1.0 << 1.0;
  QTest::newRow("triangle falling") << "Triangle" << V{0, 1, 3} << 2.0 << 0.5;
  QTest::newRow("triangle outside") << "Triangle" << V{0, 1, 3} << 3.5 << 0.0;
  QTest::newRow("triangle left shoulder") << "Triangle" << V{0, 0, 2} << 0.0 << 1.0;
  QTest::newRow("trapezoid rising") << "Trapezoid" << V{0, 1, 2, 4} << 0.25 << 0.25;
  QTest::newRow("trapezoid plateau") << "Trapezoid" << V{0, 1, 2, 4} << 1.5 << 1.0;
  QTest::newRow("trapezoid falling") << "Trapezoid" << V{0, 1, 2, 4} << 3.0 << 0.5;
  QTest::newRow("trapezoid end") << "Trapezoid" << V{0, 1, 2, 4} << 4.0 << 0.0;
  QTest::newRow("trapezoid shoulder") << "Trapezoid" << V{0, 0, 1, 2} << 0.0 << 1.0;
  QTest::newRow("rectangle inside") << "Rectangle" << V{1, 2} << 1.5 << 1.0;
  QTest::newRow("rectangle edge") << "Rectangle" << V{1, 2} << 2.0 << 1.0;
  QTest::newRow("rectangle outside") << "Rectangle" << V{1, 2} << 2.5 << 0.0;
  QTest::newRow("ramp rising mid") << "Ramp" << V{0, 2} << 1.0 << 0.5;
  QTest::newRow("ramp rising before") << "Ramp" << V{0, 2} << -1.0 << 0.0;
  QTest::newRow("ramp rising after") << "Ramp" << V{0, 2} << 3.0 << 1.0;
  QTest::newRow("ramp falling") << "Ramp" << V{2, 0} << 0.5 << 0.75;
  QTest::newRow("ramp flat") << "Ramp" << V{1, 1} << 1.0 << 0.0;
  QTest::newRow("gaussian 1 sigma") << "Gaussian" << V{0, 1} << 1.0 << std::exp(-0.5);
  QTest::newRow("gaussian mean") << "Gaussian" << V{2, 0.5} << 2.0 << 1.0;
  QTest::newRow("bell width") << "Bell" << V{0, 2, 3} << 2.0 << 0.5;
  QTest::newRow("bell inside") << "Bell" << V{0, 2, 3} << 1.0 << 1.0 / 1.015625;
  QTest::newRow("sigmoid inflection") << "Sigmoid" << V{0, 2} << 0.0 << 0.5;
  QTest::newRow("sigmoid one") << "Sigmoid" << V{0, 2} << 1.0 << 1.0 / (1.0 + std::exp(-2.0));
  QTest::newRow("sigmoid falling") << "Sigmoid" << V{0, -2} << 1.0 << 1.0 / (1.0 + std::exp(2.0));
}

void TstFuzzyTerms::membership_handComputed_matches() {
  QFETCH(QString, type);
  QFETCH(QVector<double>, params);
  QFETCH(double, x);
  QFETCH(double, expected);
  const Term t =
      make(type.toStdString().c_str(), std::vector<double>(params.begin(), params.end()));
  QVERIFY2(std::abs(t.membership(x) - expected) < 1e-12,
           qPrintable(QString("%1 at %2: %3, expected %4")
                          .arg(type)
                          .arg(x)
                          .arg(t.membership(x))
                          .arg(expected)));
}

void TstFuzzyTerms::height_optionalLastParameter_scalesAndExports() {
  const Term t = make("Triangle", {0, 1, 3, 0.5});
  QCOMPARE(t.membership(0.5), 0.25);
  QCOMPARE(t.height(), 0.5);
  QCOMPARE(t.parameters(), (std::vector<double>{0, 1, 3, 0.5}));
  const Term g = make("Gaussian", {0, 1});
  QCOMPARE(g.parameters(), (std::vector<double>{0, 1}));  // height 1 is not written
  QCOMPARE(make("Sigmoid", {0, 2, 0.8}).membership(0.0), 0.4);
}

void TstFuzzyTerms::makeTerm_badInput_refusedWithReason() {
  std::vector<double> two{0, 1};
  auto r = makeTerm("Low", "Triangle", two);
  QVERIFY(!r);
  QCOMPARE(QString::fromStdString(r.message()),
           QString("term 'Low': Triangle takes 3 parameters (or 4 with a height), got 2"));
  auto u = makeTerm("Low", "Cauchy", two);  // not a fuzzylite term type
  QVERIFY(!u);
  QVERIFY(
      QString::fromStdString(u.message()).startsWith("term 'Low': unsupported term type 'Cauchy'"));
  std::vector<double> nan{0, std::nan(""), 1};
  auto n = makeTerm("Low", "Triangle", nan);
  QVERIFY(!n);
  QCOMPARE(QString::fromStdString(n.message()), QString("term 'Low': parameter 2 is NaN"));
}

void TstFuzzyTerms::validateTerm_unorderedOrOutside_refusedWithReason() {
  const Term bad = make("Triangle", {0, 2, 1});
  auto s = validateTerm(bad, 0, 6, false);
  QVERIFY(!s);
  QCOMPARE(QString::fromStdString(s.message()),
           QString("term 'T' (Triangle): c = 1 is less than b = 2 (need a ≤ … ≤ c)"));
  const Term outside = make("Trapezoid", {-1, 0, 1, 2});
  QVERIFY(validateTerm(outside, 0, 6, false).ok());  // files may reach past the range
  auto o = validateTerm(outside, 0, 6, true);        // live edits may not
  QVERIFY(!o);
  QCOMPARE(QString::fromStdString(o.message()),
           QString("term 'T' (Trapezoid): a = -1 lies outside the range [0, 6]"));
  auto g = validateTerm(make("Gaussian", {1, 0}), 0, 6, false);
  QVERIFY(!g);
  QVERIFY(QString::fromStdString(g.message()).contains("standard deviation must be > 0"));
  auto h = validateTerm(make("Triangle", {0, 1, 2, 1.5}), 0, 6, false);
  QVERIFY(!h);
  QVERIFY(QString::fromStdString(h.message()).contains("height 1.5 must be in [0, 1]"));
}

void TstFuzzyTerms::hedges_fuzzyliteDefinitions_match() {
  QCOMPARE(apply(Hedge::Not, 0.3), 0.7);
  QCOMPARE(apply(Hedge::Very, 0.5), 0.25);
  QCOMPARE(apply(Hedge::Somewhat, 0.25), 0.5);
  QCOMPARE(apply(Hedge::Extremely, 0.25), 0.125);
  QCOMPARE(apply(Hedge::Extremely, 0.75), 0.875);
  QVERIFY(std::abs(apply(Hedge::Seldom, 0.32) - 0.4) < 1e-15);
  QVERIFY(std::abs(apply(Hedge::Seldom, 0.68) - 0.6) < 1e-15);
  QCOMPARE(apply(Hedge::Any, 0.0), 1.0);
  QCOMPARE(parseHedge("somewhat"), std::optional<Hedge>(Hedge::Somewhat));
  QCOMPARE(parseHedge("rather"), std::optional<Hedge>());
}

void TstFuzzyTerms::norms_handComputed_match() {
  QCOMPARE(apply(TNorm::Minimum, 0.3, 0.6), 0.3);
  QVERIFY(std::abs(apply(TNorm::AlgebraicProduct, 0.3, 0.6) - 0.18) < 1e-15);
  QCOMPARE(apply(SNorm::Maximum, 0.3, 0.6), 0.6);
  QVERIFY(std::abs(apply(SNorm::AlgebraicSum, 0.3, 0.6) - 0.72) < 1e-15);
  QCOMPARE(parseTNorm("AlgebraicProduct"), std::optional<TNorm>(TNorm::AlgebraicProduct));
  QCOMPARE(parseSNorm("EinsteinSum"), std::optional<SNorm>(SNorm::EinsteinSum));
  QCOMPARE(parseSNorm("Einstein"), std::optional<SNorm>());
  // The rest, by hand (tst_fuzzylite_parts checks every norm against fuzzylite itself).
  QVERIFY(std::abs(apply(TNorm::BoundedDifference, 0.7, 0.6) - 0.3) < 1e-15);
  QCOMPARE(apply(TNorm::DrasticProduct, 1.0, 0.4), 0.4);
  QCOMPARE(apply(TNorm::DrasticProduct, 0.9, 0.4), 0.0);
  QCOMPARE(apply(TNorm::NilpotentMinimum, 0.3, 0.6), 0.0);
  QCOMPARE(apply(TNorm::NilpotentMinimum, 0.5, 0.6), 0.5);
  QCOMPARE(apply(SNorm::BoundedSum, 0.7, 0.6), 1.0);
  QCOMPARE(apply(SNorm::DrasticSum, 0.0, 0.4), 0.4);
  QCOMPARE(apply(SNorm::DrasticSum, 0.1, 0.4), 1.0);
  QCOMPARE(apply(SNorm::NilpotentMaximum, 0.3, 0.6), 0.6);
  QCOMPARE(apply(SNorm::NilpotentMaximum, 0.5, 0.6), 1.0);
  QCOMPARE(apply(SNorm::UnboundedSum, 0.7, 0.6), 1.3);
}

QTEST_APPLESS_MAIN(TstFuzzyTerms)
#include "tst_fuzzy_terms.moc"
