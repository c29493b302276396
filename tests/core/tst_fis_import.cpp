// The .fis importer against fuzzylite 6's FisImporter (Debian libfuzzylite-dev): every .fis
// example fuzzylite ships loads in heed and evaluates as fuzzylite's import of the same text
// does (1,000 uniform inputs, the same midpoint integration at fuzzylite's resolution, within
// 1e-6, with fuzzylite 6.0's inherited consequent hedges where they matter); where fuzzylite's
// FIS and FLL versions of an example agree, heed's do too; the chained rules fuzzylite's FIS
// export cannot express are skipped with a warning, as fuzzylite skips them; hedge codes and
// MATLAB's parameter orders read as fuzzylite reads them. Diagnostics: tst_fis_diagnostics.
#include <QtTest>

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fis/fis_importer.h"
#include "core/fuzzy/fll/fll_importer.h"
#include "support/fuzzylite_quirks.h"
#include "support/test_data.h"

using namespace heed::core::fuzzy;
using heed::core::makeError;
using heed::core::Result;
namespace fs = std::filesystem;

namespace {

constexpr const char* kExamples = "/usr/share/doc/fuzzylite/examples";
constexpr int kRows = 1000;
constexpr double kTolerance = 1e-6;
constexpr int kExampleCount = 29;  // the .fis files fuzzylite 6.0 ships

// The examples whose rules on output variables fuzzylite's FIS export wrote with every input
// code 0 (FIS cannot express them): the lines of those rules.
const std::map<QString, std::vector<int>> kChainedRules = {
    {"mamdani/Laundry.fis", {50, 51}},
    {"mamdani/SimpleDimmerChained.fis", {44, 45, 46}},
    {"mamdani/SimpleDimmerInverse.fis", {44, 45, 46}}};

std::vector<std::string> exampleFiles(const char* extension) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(kExamples, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(kExamples, ec)) {
    if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::vector<double>> randomInputs(const EngineSpec& spec, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<double>> rows(static_cast<size_t>(n));
  for (auto& row : rows) {
    for (const auto& v : spec.inputs) {
      row.push_back(std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng));
    }
  }
  return rows;
}

// The resolution of fuzzylite's integral defuzzifier of output o (0 for a weighted one).
int resolutionOf(fl::Engine& e, size_t o) {
  auto* d = dynamic_cast<fl::IntegralDefuzzifier*>(e.getOutputVariable(o)->getDefuzzifier());
  return d ? d->getResolution() : 0;
}

void setResolution(fl::Engine& e, size_t o, int resolution) {
  auto* d = dynamic_cast<fl::IntegralDefuzzifier*>(e.getOutputVariable(o)->getDefuzzifier());
  if (d && resolution > 0) d->setResolution(resolution);
}

using Table = std::vector<std::vector<double>>;  // per input row, every output

Table evaluate(const Engine& e, const Table& rows) {
  Workspace ws(e);
  Table out;
  for (const auto& row : rows) {
    out.emplace_back(e.outputCount());
    e.evaluate(row, out.back(), ws);
  }
  return out;
}

Table evaluate(fl::Engine& e, const Table& rows) {
  Table out;
  for (const auto& row : rows) {
    for (size_t k = 0; k < row.size(); ++k) e.getInputVariable(k)->setValue(row[k]);
    e.process();
    auto& o = out.emplace_back();
    for (size_t i = 0; i < e.numberOfOutputVariables(); ++i) {
      o.push_back(e.getOutputVariable(i)->getValue());
    }
  }
  return out;
}

double difference(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  if (std::isnan(a) || std::isnan(b)) return INFINITY;
  if (a == b) return 0;  // equal infinities
  return std::abs(a - b);
}

struct Worst {
  double difference = 0;
  size_t row = 0, output = 0;
};

Worst compare(const Table& a, const Table& b) {
  Worst w;
  for (size_t r = 0; r < a.size() && r < b.size(); ++r) {
    for (size_t o = 0; o < a[r].size() && o < b[r].size(); ++o) {
      const double d = difference(a[r][o], b[r][o]);
      if (d > w.difference) w = {d, r, o};
    }
  }
  return w;
}

QString describe(const std::vector<double>& row) {
  QStringList s;
  for (double v : row) s << QString::number(v, 'g', 10);
  return s.join(", ");
}

// heed's engine for a spec read from FIS, with the resolutions of fuzzylite's import of it.
Result<Engine> heedEngine(EngineSpec spec, fl::Engine& theirs) {
  for (size_t o = 0; o < spec.outputs.size(); ++o) {
    if (const int r = resolutionOf(theirs, o); r > 0) spec.outputs[o].defuzzifier.resolution = r;
  }
  return Engine::build(std::move(spec), BuildOptions{.exact_integration = false});
}

Result<Engine> heedEngine(const std::string& fis, fl::Engine& theirs) {
  FisParse p = parseFis(fis);
  if (!p.problems.empty()) return makeError(joinDiagnostics(p.problems));
  return heedEngine(std::move(p.spec), theirs);
}

std::unique_ptr<fl::Engine> fuzzyliteFis(const std::string& fis) {
  return std::unique_ptr<fl::Engine>(fl::FisImporter().fromString(fis));
}

bool mentions(const std::vector<Diagnostic>& problems, int line, const std::string& words) {
  for (const auto& p : problems) {
    if (p.line == line && p.column > 0 && p.message.find(words) != std::string::npos) return true;
  }
  return false;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

class TstFisImport : public QObject {
  Q_OBJECT
 private slots:
  void theExamples_areAllThere();
  void example_loads_agreesWithFuzzyliteFisImporter_within1e6_data();
  void example_loads_agreesWithFuzzyliteFisImporter_within1e6();
  void theExamples_allLoadAndAgree();
  void example_agreesWithItsFllTwin_whereFuzzyliteDoes_data() {
    example_loads_agreesWithFuzzyliteFisImporter_within1e6_data();
  }
  void example_agreesWithItsFllTwin_whereFuzzyliteDoes();
  void hedgeCodes_notAndWeights_readAsFuzzyliteReadsThem();
  void matlabParameterOrder_becomesFllOrder();
  void cleanupTestCase();

 private:
  int attempted_ = 0, loaded_ = 0, agreed_ = 0, quirks_ = 0, twins_compared_ = 0, twins_agreed_ = 0;
  double worst_ = 0;
  QStringList failures_, twins_skipped_;
};

void TstFisImport::theExamples_areAllThere() {
  const auto files = exampleFiles(".fis");
  if (files.empty()) HEED_MISSING_DATA("fuzzylite's examples are missing (apt install fuzzylite)");
  QCOMPARE(static_cast<int>(files.size()), kExampleCount);
}

void TstFisImport::example_loads_agreesWithFuzzyliteFisImporter_within1e6_data() {
  QTest::addColumn<QString>("path");
  const auto files = exampleFiles(".fis");
  if (files.empty()) HEED_MISSING_DATA("fuzzylite's examples are missing (apt install fuzzylite)");
  for (const auto& f : files) {
    QTest::newRow(f.substr(std::string(kExamples).size() + 1).c_str()) << QString::fromStdString(f);
  }
}

void TstFisImport::example_loads_agreesWithFuzzyliteFisImporter_within1e6() {
  QFETCH(QString, path);
  const QString name = path.mid(static_cast<int>(std::strlen(kExamples)) + 1);
  ++attempted_;
  auto text = readTextFile(path.toStdString());
  QVERIFY2(text.ok(), text.ok() ? "" : text.message().c_str());
  FisParse p = parseFis(*text);
  if (!p.problems.empty()) failures_ << name + ": " + joinDiagnostics(p.problems).c_str();
  QVERIFY2(p.problems.empty(), joinDiagnostics(p.problems).c_str());
  const auto chained = kChainedRules.find(name);
  if (chained == kChainedRules.end()) {
    QVERIFY2(p.warnings.empty(), joinDiagnostics(p.warnings).c_str());
  } else {
    QCOMPARE(p.warnings.size(), chained->second.size());
    for (int line : chained->second) {
      QVERIFY2(mentions(p.warnings, line, "has no premise"), joinDiagnostics(p.warnings).c_str());
    }
  }
  EngineSpec as_fuzzylite_reads_it = p.spec;
  const bool quirk = heed::test::inheritConsequentHedges(as_fuzzylite_reads_it);
  auto theirs = fuzzyliteFis(*text);
  auto heed = heedEngine(p.spec, *theirs);
  auto ours = heedEngine(as_fuzzylite_reads_it, *theirs);
  QVERIFY2(heed.ok(), heed.ok() ? "" : heed.message().c_str());
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  QVERIFY(importFis(*text).ok());  // warnings alone do not fail the import
  ++loaded_;
  const auto rows = randomInputs(ours->spec(), kRows, static_cast<unsigned>(qHash(name)));
  const Table fuzzylite = evaluate(*theirs, rows);
  const Worst w = compare(evaluate(*ours, rows), fuzzylite);
  worst_ = std::max(worst_, w.difference);
  qInfo("%-55s %zu in, %zu out, %3zu rules: max |heed - fuzzylite| = %.3g%s", qPrintable(name),
        ours->inputCount(), ours->outputCount(), ours->ruleCount(), w.difference,
        quirk ? " (with fuzzylite 6.0's inherited consequent hedges)" : "");
  if (w.difference > kTolerance) failures_ << name + QString(": differs by %1").arg(w.difference);
  QVERIFY2(w.difference <= kTolerance,
           qPrintable(QString("output %1 differs by %2 at (%3)")
                          .arg(QString::fromStdString(ours->spec().outputs[w.output].name))
                          .arg(w.difference)
                          .arg(describe(rows[w.row]))));
  if (quirk) {
    // The difference is that quirk and nothing else: heed's own reading differs from it.
    const double own = compare(evaluate(*heed, rows), fuzzylite).difference;
    qInfo("%-55s heed's own reading differs from fuzzylite by %.3g", qPrintable(name), own);
    QVERIFY(own > 1e-2);
    ++quirks_;
  }
  ++agreed_;
}

void TstFisImport::theExamples_allLoadAndAgree() {
  // The rows above each assert their file; this asserts that every file was one of them.
  if (attempted_ == 0) QSKIP("the example rows did not run");
  QCOMPARE(loaded_, kExampleCount);
  QCOMPARE(agreed_, kExampleCount);
}

void TstFisImport::example_agreesWithItsFllTwin_whereFuzzyliteDoes() {
  // The .fll beside each .fis may say more than FIS can (per-output defuzzifiers, locked
  // ranges, several rule blocks). Where fuzzylite's own imports of the two agree, heed's must.
  QFETCH(QString, path);
  const QString name = path.mid(static_cast<int>(std::strlen(kExamples)) + 1);
  const std::string twin = fs::path(path.toStdString()).replace_extension(".fll").string();
  auto fis = readTextFile(path.toStdString());
  auto fll = readTextFile(twin);
  QVERIFY2(fis.ok() && fll.ok(), qPrintable("no FLL twin " + QString::fromStdString(twin)));
  auto theirs_fis = fuzzyliteFis(*fis);
  std::unique_ptr<fl::Engine> theirs_fll(fl::FllImporter().fromString(*fll));
  if (theirs_fll->numberOfInputVariables() != theirs_fis->numberOfInputVariables() ||
      theirs_fll->numberOfOutputVariables() != theirs_fis->numberOfOutputVariables()) {
    twins_skipped_ << name + " (other variables)";
    qInfo("%-55s the FLL twin has other variables than the FIS: not compared", qPrintable(name));
    return;
  }
  FllParse fll_parse = parseFll(*fll);
  QVERIFY2(fll_parse.problems.empty(), joinDiagnostics(fll_parse.problems).c_str());
  for (size_t o = 0; o < theirs_fis->numberOfOutputVariables(); ++o) {
    // Compare what the files say, not their resolutions: the twins use FIS's.
    const int r = resolutionOf(*theirs_fis, o);
    setResolution(*theirs_fll, o, r);
    if (r > 0) fll_parse.spec.outputs[o].defuzzifier.resolution = r;
  }
  auto ours_fis = heedEngine(*fis, *theirs_fis);
  auto ours_fll =
      Engine::build(std::move(fll_parse.spec), BuildOptions{.exact_integration = false});
  QVERIFY2(ours_fis.ok(), ours_fis.ok() ? "" : ours_fis.message().c_str());
  QVERIFY2(ours_fll.ok(), ours_fll.ok() ? "" : ours_fll.message().c_str());
  const auto rows = randomInputs(ours_fis->spec(), kRows, static_cast<unsigned>(qHash(name)) + 1u);
  const Worst theirs = compare(evaluate(*theirs_fis, rows), evaluate(*theirs_fll, rows));
  if (theirs.difference > kTolerance) {
    twins_skipped_ << name + QString(" (by %1)").arg(theirs.difference);
    qInfo("%-55s fuzzylite's FIS and FLL imports differ by %.3g: not compared", qPrintable(name),
          theirs.difference);
    return;
  }
  ++twins_compared_;
  const Worst ours = compare(evaluate(*ours_fis, rows), evaluate(*ours_fll, rows));
  qInfo("%-55s max |heed FIS - heed FLL| = %.3g", qPrintable(name), ours.difference);
  QVERIFY2(ours.difference <= kTolerance,
           qPrintable(QString("output %1 differs by %2 at (%3)")
                          .arg(QString::fromStdString(ours_fis->spec().outputs[ours.output].name))
                          .arg(ours.difference)
                          .arg(describe(rows[ours.row]))));
  ++twins_agreed_;
}

void TstFisImport::hedgeCodes_notAndWeights_readAsFuzzyliteReadsThem() {
  // Every hedge fraction fuzzylite knows, negated and not, in premises and conclusions; names
  // with characters fuzzylite drops; a weight with more decimals than fuzzylite keeps.
  const std::string fis = R"(% hedges
[System]
Name='hedges'
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='centroid'
[Input1]
Name='in-put a'
Range=[0 1]
MF1='lo w':'trimf',[-0.5 0 0.7]
MF2='hi':'gaussmf',[0.2 0.8]
[Input2]
Name='b'
Range=[-1 1]
MF1='n':'sigmf',[-6 0]
MF2='p':'gbellmf',[0.5 2 0.3]
[Output1]
Name='y'
Range=[0 10]
MF1='s':'trapmf',[0 1 3 5]
MF2='m':'gauss2mf',[1 4 1.5 6]
MF3='l':'psigmf',[3 6 -3 9.5]
[Rules]
1.01 -2, 1 (1) : 1
-1.05 2.2, 2.3 (0.87654) : 2
2.3 0.99, -3.4 (1) : 1
-2.4 -0.99, 3.2 (0.3) : 2
-1 1.4, -2.05 (1) : 1
2.99 1, 1 (1) : 1
)";
  FisParse p = parseFis(fis);
  // 2.99 is 'any' with an MF: fuzzylite's rule text fails to load and it drops the rule; heed
  // says why.
  QCOMPARE(p.problems.size(), size_t(1));
  QCOMPARE(p.problems[0].line, 31);
  QCOMPARE(p.problems[0].column, 1);
  p = parseFis(replaced(fis, "2.99 1, 1 (1) : 1\n", ""));
  QVERIFY2(p.problems.empty(), joinDiagnostics(p.problems).c_str());
  QCOMPARE(QString::fromStdString(p.spec.inputs[0].name), QString("inputa"));
  QCOMPARE(QString::fromStdString(p.spec.inputs[0].terms[0].name), QString("low"));
  const auto& r = p.spec.blocks[0].rules;
  QCOMPARE(QString::fromStdString(r[0].text),
           QString("if inputa is seldom low and b is not p then y is s"));
  QCOMPARE(QString::fromStdString(r[1].text),
           QString("if inputa is not somewhat low or b is very p "
                   "then y is extremely m with 0.877"));
  QCOMPARE(QString::fromStdString(r[2].text),
           QString("if inputa is extremely hi and b is any then y is not very very l"));
  QCOMPARE(QString::fromStdString(r[3].text),
           QString("if inputa is not very very hi or b is not any then y is very l with 0.300"));
  QCOMPARE(QString::fromStdString(r[4].text),
           QString("if inputa is not low and b is very very n then y is not somewhat m"));
  const std::string clean = replaced(fis, "2.99 1, 1 (1) : 1\n", "");
  auto theirs = fuzzyliteFis(clean);
  auto ours = heedEngine(clean, *theirs);
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  const auto rows = randomInputs(ours->spec(), kRows, 5);
  const Worst w = compare(evaluate(*ours, rows), evaluate(*theirs, rows));
  qInfo("hedges: max |heed - fuzzylite| = %.3g", w.difference);
  QVERIFY(w.difference <= kTolerance);
}

void TstFisImport::matlabParameterOrder_becomesFllOrder() {
  const std::string fis = R"([System]
Name='order'
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='wtaver'
[Input1]
Name='x'
Range=[0 10]
MF1='g':'gaussmf',[1.5 4]
MF2='b':'gbellmf',[2 3 6 0.5]
MF3='s':'sigmf',[2 5]
MF4='g2':'gauss2mf',[1 3 2 7]
MF5='d':'dsigmf',[5 2 5 7]
[Output1]
Name='y'
Range=[0 1]
MF1='c':'constant',[0.25]
MF2='l':'linear',[0.1 0.3]
[Rules]
1 , 1 (1) : 1
2 , 2 (1) : 1
)";
  FisParse p = parseFis(fis);
  QVERIFY2(p.problems.empty(), joinDiagnostics(p.problems).c_str());
  const auto& t = p.spec.inputs[0].terms;
  auto params = [&](size_t i) { return t[i].parameters(); };
  QCOMPARE(QString(t[0].typeName()), QString("Gaussian"));
  QCOMPARE(params(0), (std::vector<double>{4, 1.5}));
  QCOMPARE(QString(t[1].typeName()), QString("Bell"));
  QCOMPARE(params(1), (std::vector<double>{6, 2, 3, 0.5}));  // centre, width, slope, height
  QCOMPARE(params(2), (std::vector<double>{5, 2}));
  QCOMPARE(params(3), (std::vector<double>{3, 1, 7, 2}));
  QCOMPARE(params(4), (std::vector<double>{2, 5, 5, 7}));
  QVERIFY(p.spec.outputs[0].defuzzifier.type == DefuzzifierType::WeightedAverage);
  QVERIFY(p.spec.outputs[0].defuzzifier.weighted == WeightedType::Automatic);
}

void TstFisImport::cleanupTestCase() {
  if (attempted_ == 0) return;
  qInfo(
      "FIS examples: %d loaded in heed, %d agree with fuzzylite within %.0e (max difference "
      "%.3g; %d with fuzzylite 6.0's inherited consequent hedges); FLL twins: %d compared, %d "
      "agree; not compared (fuzzylite's own FIS and FLL differ): %s",
      loaded_, agreed_, kTolerance, worst_, quirks_, twins_compared_, twins_agreed_,
      qPrintable(twins_skipped_.join("; ")));
  for (const auto& f : failures_) qInfo("failed: %s", qPrintable(f));
}

QTEST_GUILESS_MAIN(TstFisImport)
#include "tst_fis_import.moc"
