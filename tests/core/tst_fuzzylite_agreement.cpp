// heed's engine against fuzzylite 6 (Debian libfuzzylite-dev) on the same FLL files: the
// same crisp outputs within 1e-3 over ≥ 2,000 inputs spread over the ranges, with fuzzylite's
// centroid at a fine resolution (issue 3, core/README.md §9). Also: fuzzylite reads heed's export.
#include <QtTest>

#include <fl/Headers.h>

#include <cmath>
#include <memory>
#include <random>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_exporter.h"
#include "core/fuzzy/fll/fll_importer.h"

using namespace heed::core::fuzzy;

namespace {

std::string resource(const char* name) {
  return std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/" + name;
}

std::unique_ptr<fl::Engine> fuzzylite(const std::string& fll, int resolution) {
  std::unique_ptr<fl::Engine> e(fl::FllImporter().fromString(fll));
  for (std::size_t i = 0; i < e->numberOfOutputVariables(); ++i) {
    auto* d = dynamic_cast<fl::IntegralDefuzzifier*>(e->getOutputVariable(i)->getDefuzzifier());
    if (d && resolution > 0) d->setResolution(resolution);
  }
  return e;
}

std::vector<std::vector<double>> spreadInputs(const Engine& e, int n, unsigned seed) {
  // Half on a regular sweep of every input together, half uniform at random.
  std::mt19937 rng(seed);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < n; ++i) {
    std::vector<double> row;
    for (size_t k = 0; k < e.inputCount(); ++k) {
      const auto& v = e.spec().inputs[k];
      static constexpr double kTurns[] = {1, 7, 31, 97};  // a Lissajous sweep of the box
      const double u = i < n / 2 ? std::fmod((i + 0.5) / (n / 2) * kTurns[k % 4], 1.0)
                                 : std::uniform_real_distribution<double>(0, 1)(rng);
      row.push_back(v.minimum + u * (v.maximum - v.minimum));
    }
    rows.push_back(row);
  }
  return rows;
}

double maxDifference(const Engine& ours, fl::Engine& theirs,
                     const std::vector<std::vector<double>>& rows,
                     std::vector<double>* worst_input = nullptr) {
  Workspace ws(ours);
  std::vector<double> out(ours.outputCount());
  double worst = 0;
  for (const auto& row : rows) {
    ours.evaluate(row, out, ws);
    for (size_t k = 0; k < row.size(); ++k) theirs.getInputVariable(k)->setValue(row[k]);
    theirs.process();
    for (size_t o = 0; o < out.size(); ++o) {
      const double d = std::abs(out[o] - theirs.getOutputVariable(o)->getValue());
      if (!(d <= worst)) {  // NaN counts as worst
        worst = std::isnan(d) ? INFINITY : d;
        if (worst_input) *worst_input = row;
      }
    }
  }
  return worst;
}

}  // namespace

class TstFuzzyliteAgreement : public QObject {
  Q_OBJECT
 private slots:
  void agreement_fineResolution_within1e3_data() { files(); }
  void agreement_fineResolution_within1e3();
  void agreement_sameMidpointMethod_sameResolution_within1e5_data() { files(); }
  void agreement_sameMidpointMethod_sameResolution_within1e5();
  void allFeatures_sameMethod_matchFuzzylite();
  void outOfRange_lockRange_clampedLikeFuzzylite_data() { files(); }
  void outOfRange_lockRange_clampedLikeFuzzylite();
  void heed_readsFuzzyliteExport_sameResults_data() { files(); }
  void heed_readsFuzzyliteExport_sameResults();
  void fuzzylite_readsHeedExport_sameResults_data() { files(); }
  void fuzzylite_readsHeedExport_sameResults();

 private:
  void files();
};

void TstFuzzyliteAgreement::files() {
  QTest::addColumn<QString>("file");
  QTest::newRow("interest") << "interest.fll";
  QTest::newRow("interest_approach") << "interest_approach.fll";
  QTest::newRow("align_robot_to_ptu") << "align_robot_to_ptu.fll";
}

void TstFuzzyliteAgreement::agreement_fineResolution_within1e3() {
  QFETCH(QString, file);
  const std::string text = *readTextFile(resource(file.toStdString().c_str()));
  auto ours = importFll(text);  // exact centroid
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  auto theirs = fuzzylite(text, 20000);
  const auto rows = spreadInputs(*ours, 2400, 7);
  std::vector<double> at;
  const double worst = maxDifference(*ours, *theirs, rows, &at);
  qInfo("%s: %zu inputs, max |heed − fuzzylite(resolution 20000)| = %.3g", qPrintable(file),
        rows.size(), worst);
  QVERIFY2(worst <= 1e-3, qPrintable(QString("max diff %1").arg(worst)));
}

void TstFuzzyliteAgreement::agreement_sameMidpointMethod_sameResolution_within1e5() {
  QFETCH(QString, file);
  const std::string text = *readTextFile(resource(file.toStdString().c_str()));
  BuildOptions mid;
  mid.exact_integration = false;  // the file's resolution, fuzzylite's midpoint samples
  auto ours = importFll(text, mid);
  QVERIFY(ours.ok());
  auto theirs = fuzzylite(text, 0);
  const auto rows = spreadInputs(*ours, 2400, 11);
  const double worst = maxDifference(*ours, *theirs, rows);
  qInfo("%s: same method and resolution, max |diff| = %.3g", qPrintable(file), worst);
  QVERIFY(worst <= 1e-5);  // fuzzylite compares with a 1e-6 tolerance inside its terms
}

namespace {

// Every supported term, norm, hedge and defuzzifier in one engine.
constexpr const char* kAllFeaturesFll = R"(Engine: all
InputVariable: a
  range: -1.000 1.000
  term: G Gaussian 0.000 0.300
  term: B Bell -0.500 0.250 2.000 0.900
  term: S Sigmoid 0.400 12.000
InputVariable: b
  range: 0.000 10.000
  term: R Rectangle 2.000 6.000
  term: U Ramp 3.000 9.000
  term: D Ramp 7.000 1.000 0.700
  term: T Triangle 1.000 5.000 9.000 0.800
  term: Z Trapezoid 0.000 1.000 4.000 8.000
OutputVariable: sum
  range: 0.000 1.000
  aggregation: AlgebraicSum
  defuzzifier: Centroid 500
  default: nan
  term: L Triangle 0.000 0.250 0.500
  term: M Gaussian 0.500 0.150
  term: H Bell 0.800 0.150 3.000
OutputVariable: bis
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Bisector 500
  default: nan
  term: L Trapezoid 0.000 0.100 0.300 0.500
  term: H Sigmoid 0.600 20.000
OutputVariable: mom
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: MeanOfMaximum 500
  default: nan
  term: L Triangle 0.000 0.200 0.600
  term: H Triangle 0.400 0.800 1.000
OutputVariable: som
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: SmallestOfMaximum 500
  default: nan
  term: L Triangle 0.000 0.200 0.600
  term: H Triangle 0.400 0.800 1.000
OutputVariable: lom
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: LargestOfMaximum 500
  default: nan
  term: L Triangle 0.000 0.200 0.600
  term: H Triangle 0.400 0.800 1.000
RuleBlock: product
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: AlgebraicProduct
  activation: General
  rule: if a is G and b is very R then sum is M and bis is L
  rule: if a is somewhat S or b is U then sum is H and bis is H and mom is H
  rule: if (a is B or a is not S) and b is seldom D then sum is L and som is L with 0.6
  rule: if a is extremely G or b is any then lom is L with 0.3
RuleBlock: minimum
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if a is not very G and b is T or b is Z then mom is L and som is H and lom is H
  rule: if a is B and (b is T or b is D) then sum is very L
  rule: if a is S then bis is somewhat H
)";

// The largest |heed - fuzzylite| of each output over `rows` (both NaN counts as equal).
std::vector<double> worstPerOutput(const Engine& ours, fl::Engine& theirs,
                                   const std::vector<std::vector<double>>& rows) {
  Workspace ws(ours);
  std::vector<double> out(ours.outputCount());
  std::vector<double> worst(ours.outputCount());  // zeros
  for (const auto& row : rows) {
    ours.evaluate(row, out, ws);
    for (size_t k = 0; k < row.size(); ++k) theirs.getInputVariable(k)->setValue(row[k]);
    theirs.process();
    for (size_t o = 0; o < out.size(); ++o) {
      const double f = theirs.getOutputVariable(o)->getValue();
      const double d = (std::isnan(f) && std::isnan(out[o])) ? 0 : std::abs(out[o] - f);
      worst[o] = std::max(worst[o], std::isnan(d) ? INFINITY : d);
    }
  }
  return worst;
}

}  // namespace

void TstFuzzyliteAgreement::allFeatures_sameMethod_matchFuzzylite() {
  // Every supported term, norm, hedge and defuzzifier in one engine, against fuzzylite with
  // the same midpoint resolution.
  const std::string text = kAllFeaturesFll;
  BuildOptions mid;
  mid.exact_integration = false;
  auto ours = importFll(text, mid);
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  auto theirs = fuzzylite(text, 0);
  auto rows = spreadInputs(*ours, 2000, 23);
  const std::vector<double> worst = worstPerOutput(*ours, *theirs, rows);
  const std::size_t outputs = worst.size();
  for (size_t o = 0; o < outputs; ++o) {
    qInfo("output %s: max |heed − fuzzylite| = %.3g", ours->spec().outputs[o].name.c_str(),
          worst[o]);
    QVERIFY2(worst[o] <= 1e-6, ours->spec().outputs[o].name.c_str());
  }
}

void TstFuzzyliteAgreement::outOfRange_lockRange_clampedLikeFuzzylite() {
  // Both shipped files lock their inputs' ranges: values past an end are clamped to it.
  QFETCH(QString, file);
  const std::string text = *readTextFile(resource(file.toStdString().c_str()));
  auto ours = importFll(text);
  QVERIFY(ours.ok());
  auto theirs = fuzzylite(text, 20000);
  auto rows = spreadInputs(*ours, 600, 13);
  for (auto& row : rows) {
    for (size_t k = 0; k < row.size(); ++k) {
      const auto& v = ours->spec().inputs[k];
      const double span = v.maximum - v.minimum;
      row[k] =
          v.minimum - span + 3 * span * (row[k] - v.minimum) / span;  // [min − span, max + span]
    }
  }
  const double worst = maxDifference(*ours, *theirs, rows);
  qInfo("%s: 600 inputs up to one range beyond each end, max |diff| = %.3g", qPrintable(file),
        worst);
  QVERIFY(worst <= 1e-3);
}

void TstFuzzyliteAgreement::heed_readsFuzzyliteExport_sameResults() {
  // An FLL written by fuzzylite's own FllExporter loads unchanged and evaluates the same.
  QFETCH(QString, file);
  const std::string text = *readTextFile(resource(file.toStdString().c_str()));
  auto theirs = fuzzylite(text, 20000);
  const std::string exported = fl::FllExporter().toString(theirs.get());
  auto ours = importFll(exported);
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  QCOMPARE(ours->spec().outputs[0].defuzzifier.resolution, 20000);
  const double worst = maxDifference(*ours, *theirs, spreadInputs(*ours, 500, 17));
  QVERIFY(worst <= 1e-3);
}

void TstFuzzyliteAgreement::fuzzylite_readsHeedExport_sameResults() {
  QFETCH(QString, file);
  const std::string text = *readTextFile(resource(file.toStdString().c_str()));
  auto ours = importFll(text);
  QVERIFY(ours.ok());
  auto original = fuzzylite(text, 0);
  auto exported = fuzzylite(exportFll(ours->spec()), 0);
  QCOMPARE(exported->numberOfRuleBlocks(), original->numberOfRuleBlocks());
  QCOMPARE(exported->getRuleBlock(0)->numberOfRules(), original->getRuleBlock(0)->numberOfRules());
  for (const auto& row : spreadInputs(*ours, 500, 5)) {
    for (size_t k = 0; k < row.size(); ++k) {
      original->getInputVariable(k)->setValue(row[k]);
      exported->getInputVariable(k)->setValue(row[k]);
    }
    original->process();
    exported->process();
    QCOMPARE(exported->getOutputVariable(0)->getValue(),
             original->getOutputVariable(0)->getValue());
  }
}

QTEST_APPLESS_MAIN(TstFuzzyliteAgreement)
#include "tst_fuzzylite_agreement.moc"
