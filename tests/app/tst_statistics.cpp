// The tool kit's statistics (app/common/statistics.h): percentiles interpolate as numpy's
// default does, and what is undefined is NaN rather than a made-up 0.
#include <QtTest/QtTest>

#include <cmath>

#include "app/common/json_output.h"
#include "app/common/statistics.h"

using namespace heed::app;

class TestStatistics : public QObject {
  Q_OBJECT

 private slots:
  void percentile_fourSamples_interpolatesLikeNumpy_data() {
    QTest::addColumn<double>("p");
    QTest::addColumn<double>("expected");
    // numpy.percentile([4, 1, 3, 2], p)
    QTest::newRow("0") << 0.0 << 1.0;
    QTest::newRow("50") << 50.0 << 2.5;
    QTest::newRow("95") << 95.0 << 3.85;
    QTest::newRow("100") << 100.0 << 4.0;
    QTest::newRow("25") << 25.0 << 1.75;
  }
  void percentile_fourSamples_interpolatesLikeNumpy() {
    QFETCH(double, p);
    QFETCH(double, expected);
    QVERIFY(std::abs(percentile({4, 1, 3, 2}, p) - expected) < 1e-12);
  }

  void summarize_samples_everyFigure() {
    const SampleStats s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
    QCOMPARE(s.count, std::size_t{8});
    QCOMPARE(s.min, 2.0);
    QCOMPARE(s.max, 9.0);
    QCOMPARE(s.mean, 5.0);
    QCOMPARE(s.median, 4.5);
    QVERIFY(std::abs(s.stddev - std::sqrt(32.0 / 7.0)) < 1e-12);  // n − 1
    QVERIFY(std::abs(s.p95 - 8.3) < 1e-12);
  }

  void summarize_noSamples_figuresUndefined() {
    const SampleStats s = summarize({});
    QCOMPARE(s.count, std::size_t{0});
    QVERIFY(std::isnan(s.median) && std::isnan(s.mean) && std::isnan(s.min) && std::isnan(s.p95));
    QVERIFY(std::isnan(stddev({3.0})));
  }

  void median_evenCount_meanOfTheMiddleTwo() {
    QCOMPARE(median({0.1, 0.7, 0.2, 0.4}), 0.5 * (0.2 + 0.4));
  }

  void auroc_separatedAndTiedScores_expectedArea() {
    QCOMPARE(auroc({0.1, 0.2, 0.8, 0.9}, {false, false, true, true}), 1.0);
    QCOMPARE(auroc({0.5, 0.5}, {false, true}), 0.5);
    QVERIFY(std::isnan(auroc({0.5, 0.6}, {true, true})));
  }

  void roundedNumbers_report_wholeAsIntegerNanAsNull() {
    const Json j = roundedNumbers(
        Json{{"a", 2.0}, {"b", 97.77777777}, {"c", std::nan("")}, {"d", Json::array({1.23456789})}},
        6);
    QVERIFY(j.at("a").is_number_integer());
    QCOMPARE(j.at("b").get<double>(), 97.7778);
    QVERIFY(j.at("c").is_null());
    QCOMPARE(j.at("d").at(0).get<double>(), 1.23457);
  }
};

QTEST_APPLESS_MAIN(TestStatistics)
#include "tst_statistics.moc"
