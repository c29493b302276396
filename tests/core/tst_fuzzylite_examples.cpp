// Every example engine Debian's fuzzylite package ships (Mamdani, Takagi-Sugeno, Tsukamoto,
// hybrid, chained, and the "original" fuzzylite 5 spellings) loads in heed and evaluates as
// fuzzylite 6 does: 2,000 inputs per engine, both discretising at resolution 20,000 where they
// discretise (heed integrates piecewise-linear centroids exactly), outputs within 1e-6. heed's
// FLL export of each engine read back by fuzzylite gives fuzzylite's own outputs (issue 14).
#include <QtTest>

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_exporter.h"
#include "core/fuzzy/fll/fll_importer.h"
#include "support/fuzzylite_quirks.h"
#include "support/test_data.h"

using namespace heed::core::fuzzy;
namespace fs = std::filesystem;

namespace {

constexpr const char* kExamples = "/usr/share/doc/fuzzylite/examples";
constexpr int kResolution = 20000;
constexpr int kInputs = 2000;

std::vector<std::string> exampleFiles() {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(kExamples, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(kExamples, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".fll") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::unique_ptr<fl::Engine> fuzzylite(const std::string& fll, int resolution) {
  std::unique_ptr<fl::Engine> e(fl::FllImporter().fromString(fll));
  for (std::size_t i = 0; resolution > 0 && i < e->numberOfOutputVariables(); ++i) {
    auto* d = dynamic_cast<fl::IntegralDefuzzifier*>(e->getOutputVariable(i)->getDefuzzifier());
    if (d) d->setResolution(resolution);
  }
  return e;
}

// Uniform inputs over every input's range (a fixed seed per engine).
std::vector<std::vector<double>> randomInputs(const EngineSpec& spec, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<double>> rows(n);
  for (auto& row : rows) {
    for (const auto& v : spec.inputs) {
      row.push_back(std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng));
    }
  }
  return rows;
}

double difference(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  if (std::isnan(a) || std::isnan(b)) return INFINITY;
  if (a == b) return 0;  // equal infinities
  return std::abs(a - b);
}

struct Comparison {
  double worst = 0;
  std::vector<double> at;
  size_t output = 0;
};

Comparison compare(const Engine& ours, fl::Engine& theirs,
                   const std::vector<std::vector<double>>& rows) {
  Workspace ws(ours);
  std::vector<double> out(ours.outputCount());
  Comparison c;
  for (const auto& row : rows) {
    ours.evaluate(row, out, ws);
    for (size_t k = 0; k < row.size(); ++k) theirs.getInputVariable(k)->setValue(row[k]);
    theirs.process();
    for (size_t o = 0; o < out.size(); ++o) {
      const double d = difference(out[o], theirs.getOutputVariable(o)->getValue());
      if (d > c.worst) {
        c = {d, row, o};
      }
    }
  }
  return c;
}

// Two fuzzylite engines on the same inputs: the largest difference of their outputs.
double compare(fl::Engine& a, fl::Engine& b, const std::vector<std::vector<double>>& rows) {
  double worst = 0;
  for (const auto& row : rows) {
    for (size_t k = 0; k < row.size(); ++k) {
      a.getInputVariable(k)->setValue(row[k]);
      b.getInputVariable(k)->setValue(row[k]);
    }
    a.process();
    b.process();
    for (size_t o = 0; o < a.numberOfOutputVariables(); ++o) {
      worst = std::max(worst, difference(a.getOutputVariable(o)->getValue(),
                                         b.getOutputVariable(o)->getValue()));
    }
  }
  return worst;
}

QString describe(const std::vector<double>& at) {
  QStringList s;
  for (double v : at) s << QString::number(v, 'g', 10);
  return s.join(", ");
}

}  // namespace

class TstFuzzyliteExamples : public QObject {
  Q_OBJECT
 private slots:
  void theExamples_areAllThere();
  void example_loads_agreesWithFuzzylite_within1e6_data();
  void example_loads_agreesWithFuzzylite_within1e6();
  void example_heedExport_fuzzyliteReadsTheSameEngine_data() {
    example_loads_agreesWithFuzzylite_within1e6_data();
  }
  void example_heedExport_fuzzyliteReadsTheSameEngine();
};

void TstFuzzyliteExamples::theExamples_areAllThere() {
  const auto files = exampleFiles();
  if (files.empty()) HEED_MISSING_DATA("fuzzylite's examples are missing (apt install fuzzylite)");
  // fuzzylite 6.0 ships 31: the test below must see every one of them.
  QCOMPARE(static_cast<int>(files.size()), 31);
}

void TstFuzzyliteExamples::example_loads_agreesWithFuzzylite_within1e6_data() {
  QTest::addColumn<QString>("path");
  for (const auto& f : exampleFiles()) {
    const std::string rel = f.substr(std::string(kExamples).size() + 1);
    QTest::newRow(rel.c_str()) << QString::fromStdString(f);
  }
}

void TstFuzzyliteExamples::example_loads_agreesWithFuzzylite_within1e6() {
  QFETCH(QString, path);
  auto text = readTextFile(path.toStdString());
  QVERIFY2(text.ok(), text.ok() ? "" : text.message().c_str());
  FllParse parse = parseFll(*text);
  QVERIFY2(parse.problems.empty(), joinDiagnostics(parse.problems).c_str());
  for (auto& o : parse.spec.outputs) o.defuzzifier.resolution = kResolution;
  EngineSpec as_fuzzylite_reads_it = parse.spec;
  const bool quirk = heed::test::inheritConsequentHedges(as_fuzzylite_reads_it);
  auto heed = Engine::build(parse.spec);
  QVERIFY2(heed.ok(), heed.ok() ? "" : heed.message().c_str());
  auto ours = Engine::build(as_fuzzylite_reads_it);
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  auto theirs = fuzzylite(*text, kResolution);
  const auto rows = randomInputs(ours->spec(), kInputs, static_cast<unsigned>(qHash(path)));
  const Comparison c = compare(*ours, *theirs, rows);
  qInfo("%-55s %zu in, %zu out, %3zu rules: max |heed - fuzzylite| = %.3g%s",
        qPrintable(path.mid(int(std::strlen(kExamples)) + 1)), ours->inputCount(),
        ours->outputCount(), ours->ruleCount(), c.worst,
        quirk ? " (with fuzzylite 6.0's inherited consequent hedges)" : "");
  if (quirk) {
    // The difference is that quirk and nothing else: heed's own reading differs from it.
    auto theirs_again = fuzzylite(*text, kResolution);
    QVERIFY(compare(*heed, *theirs_again, rows).worst > 1e-2);
  }
  QVERIFY2(c.worst <= 1e-6,
           qPrintable(QString("output %1 differs by %2 at (%3)")
                          .arg(QString::fromStdString(ours->spec().outputs[c.output].name))
                          .arg(c.worst)
                          .arg(describe(c.at))));
}

void TstFuzzyliteExamples::example_heedExport_fuzzyliteReadsTheSameEngine() {
  QFETCH(QString, path);
  auto text = readTextFile(path.toStdString());
  QVERIFY(text.ok());
  auto ours = importFll(*text);
  QVERIFY2(ours.ok(), ours.ok() ? "" : ours.message().c_str());
  const std::string exported = exportFll(ours->spec());
  std::unique_ptr<fl::Engine> original, reread;
  try {
    original = fuzzylite(*text, 0);
    reread = fuzzylite(exported, 0);
  } catch (const std::exception& e) {
    QFAIL(qPrintable(QString("fuzzylite refused heed's export: %1\n%2")
                         .arg(e.what(), QString::fromStdString(exported))));
  }
  const auto rows = randomInputs(ours->spec(), 300, 99);
  const double worst = compare(*original, *reread, rows);
  QVERIFY2(worst <= 1e-12,
           qPrintable(QString("fuzzylite on heed's export differs by %1").arg(worst)));
  // heed reads its own export back to the same engine too.
  auto again = importFll(exported);
  QVERIFY2(again.ok(), again.ok() ? "" : again.message().c_str());
  QCOMPARE(QString::fromStdString(exportFll(again->spec())), QString::fromStdString(exported));
}

QTEST_GUILESS_MAIN(TstFuzzyliteExamples)
#include "tst_fuzzylite_examples.moc"
