// CLEAR-MOT and identity metrics: the real TUD sequences against py-motmetrics' reference
// values, the matching rules on small hand-checked cases, floor positions with a metric
// gate, and bad input.
#include <QtTest/QtTest>

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/core/persistence.hpp>

#include "core/metrics/mot_accumulator.h"
#include "core/metrics/mot_challenge.h"
#include "core/metrics/mot_distances.h"
#include "support/test_data.h"

using namespace heed::core;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string motDir() { return std::string(HEED_SHARED_DATA) + "/mot"; }

MotMetrics evaluateSequence(const std::string& name) {
  auto gt = readMotChallenge(motDir() + "/" + name + "/gt.txt");
  auto test = readMotChallenge(motDir() + "/" + name + "/test.txt");
  if (!gt || !test) qFatal("cannot read %s", name.c_str());
  auto acc = evaluateMotChallenge(*gt, *test, 0.5);
  if (!acc) qFatal("%s", acc.message().c_str());
  return acc->computeMetrics();
}

double field(const MotMetrics& m, const std::string& key) {
  for (const auto& [k, v] : motMetricsFields(m))
    if (k == key) return v;
  qFatal("metric %s not computed", key.c_str());
  return kNaN;
}

int countType(const MotAccumulator& acc, MotEventType type) {
  int n = 0;
  for (const auto& e : acc.events()) n += e.type == type;
  return n;
}

}  // namespace

class TestMotMetrics : public QObject {
  Q_OBJECT

 private slots:
  void tudSequences_pyMotMetricsReference_reproducedTo1e6() {
    const std::string expected_path = motDir() + "/expected.yaml";
    if (!std::filesystem::exists(expected_path))
      HEED_MISSING_DATA(
          "shared data folder with mot/expected.yaml not found (set HEED_SHARED_DATA)");
    cv::FileStorage fs(expected_path, cv::FileStorage::READ);
    QVERIFY2(fs.isOpened(), "cv::FileStorage cannot read expected.yaml");

    std::map<std::string, MotMetrics> ours;
    ours["TUD-Campus"] = evaluateSequence("TUD-Campus");
    ours["TUD-Stadtmitte"] = evaluateSequence("TUD-Stadtmitte");
    ours["OVERALL"] = combineMotMetrics({ours["TUD-Campus"], ours["TUD-Stadtmitte"]});

    double max_diff = 0;
    int compared = 0;
    for (const char* section : {"sequences", "extra_counts"}) {
      for (const auto& [name, m] : ours) {
        cv::FileNode node = fs[section][name];
        QVERIFY2(
            node.isMap(),
            qPrintable(
                QString("expected.yaml has no %1/%2").arg(section, QString::fromStdString(name))));
        for (const cv::FileNode& value : node) {
          const std::string key = value.name();
          const double want = static_cast<double>(value);
          const double got = field(m, key);
          const double diff = std::fabs(got - want);
          max_diff = std::max(max_diff, diff);
          ++compared;
          QVERIFY2(diff <= 1e-6,
                   qPrintable(QString("%1 %2: ours %3, py-motmetrics %4")
                                  .arg(QString::fromStdString(name), QString::fromStdString(key))
                                  .arg(got, 0, 'g', 10)
                                  .arg(want, 0, 'g', 10)));
        }
      }
    }
    QVERIFY(compared >= 45 + 33);
    qInfo("compared %d values, max |diff| = %.3g", compared, max_diff);
  }

  void motp_devkitConvention_matchesPublishedPercentages() {
    // The devkit prints MOTP as (1 - motp) * 100: 72.3 and 65.4 on these sequences.
    if (!std::filesystem::exists(motDir() + "/TUD-Campus/gt.txt"))
      HEED_MISSING_DATA("shared data folder with mot/ not found (set HEED_SHARED_DATA)");
    QCOMPARE(std::round((1 - evaluateSequence("TUD-Campus").motp) * 1000) / 10, 72.3);
    QCOMPARE(std::round((1 - evaluateSequence("TUD-Stadtmitte").motp) * 1000) / 10, 65.4);
  }

  void update_previousMatchStillAllowed_keptOverCheaperPair() {
    MotAccumulator acc;
    QVERIFY(acc.update(0, {}, {1, 2}, {}).ok());                          // two false positives
    QVERIFY(acc.update(1, {1, 2}, {}, {}).ok());                          // two misses
    QVERIFY(acc.update(2, {1, 2}, {1, 2}, {1, 0.5, 0.3, 1}).ok());        // 1↔2, 2↔1
    QVERIFY(acc.update(3, {1, 2}, {1, 2}, {0.2, kNaN, kNaN, 0.1}).ok());  // both switch
    QVERIFY(acc.update(4, {1, 2}, {1, 2}, {5, 1, 1, 5}).ok());            // history wins
    QVERIFY(acc.update(5, {}, {}, {}).ok());                              // no events

    const auto& ev = acc.events();
    auto find = [&](long frame, long oid) {
      for (const auto& e : ev)
        if (e.frame == frame && e.object_id == oid &&
            (e.type == MotEventType::Match || e.type == MotEventType::Switch))
          return e;
      return MotEvent{};
    };
    QCOMPARE(find(2, 1).hypothesis_id, 2L);
    QCOMPARE(find(2, 2).hypothesis_id, 1L);
    QCOMPARE(find(3, 1).type, MotEventType::Switch);
    QCOMPARE(find(3, 2).type, MotEventType::Switch);
    QCOMPARE(find(4, 1).type, MotEventType::Match);
    QCOMPARE(find(4, 1).hypothesis_id, 1L);
    QCOMPARE(find(4, 1).distance, 5.0);

    const MotMetrics m = acc.computeMetrics();
    QCOMPARE(m.num_frames, 5L);
    QCOMPARE(m.num_objects, 8L);
    QCOMPARE(m.num_false_positives, 2L);
    QCOMPARE(m.num_misses, 2L);
    QCOMPARE(m.num_switches, 2L);
    QCOMPARE(m.num_matches, 4L);
    QCOMPARE(m.mota, 1.0 - 6.0 / 8.0);
    QVERIFY(std::fabs(m.motp - (0.5 + 0.3 + 0.2 + 0.1 + 5 + 5) / 6.0) < 1e-12);
  }

  void update_unmatchedPairs_maximiseMatchesBeforeCost() {
    // o1 can take h1 (0.1) or h2 (0.4); o2 only h1 (0.45). The cheapest single pair would
    // leave o2 missed; two matches are preferred.
    MotAccumulator acc;
    QVERIFY(acc.update(0, {1, 2}, {1, 2}, {0.1, 0.4, 0.45, kNaN}).ok());
    const MotMetrics m = acc.computeMetrics();
    QCOMPARE(m.num_matches, 2L);
    QCOMPARE(m.num_misses, 0L);
    QVERIFY(std::fabs(m.motp - (0.4 + 0.45) / 2) < 1e-12);
  }

  void floorPositions_trackerSwapsIdentity_oneSwitchAndHalfIdf1() {
    // One person walks along x; the tracker follows with track 7, loses the person for one
    // frame, then follows with track 9. Gate 0.5 m.
    MotAccumulator acc;
    const std::vector<cv::Point2d> gt = {{1.0, 0}, {1.2, 0}, {1.4, 0}, {1.6, 0}, {1.8, 0}};
    const std::vector<std::vector<cv::Point2d>> hyp = {
        {{1.1, 0}}, {{1.2, 0.1}}, {}, {{1.6, 0.2}}, {{1.9, 0}}};
    const std::vector<std::vector<long>> hyp_ids = {{7}, {7}, {}, {9}, {9}};
    for (int f = 0; f < 5; ++f) {
      QVERIFY(acc.update(f, {3}, hyp_ids[f], euclideanDistanceMatrix({gt[f]}, hyp[f], 0.5)).ok());
    }
    const MotMetrics m = acc.computeMetrics();
    QCOMPARE(m.num_objects, 5L);
    QCOMPARE(m.num_misses, 1L);
    QCOMPARE(m.num_switches, 1L);
    QCOMPARE(m.num_fragmentations, 1L);
    QCOMPARE(m.mostly_tracked, 0L);  // 4/5 = 80% is not more than 80%
    QCOMPARE(m.partially_tracked, 1L);
    QVERIFY(std::fabs(m.mota - (1.0 - 2.0 / 5.0)) < 1e-12);
    QVERIFY(std::fabs(m.motp - (0.1 + 0.1 + 0.2 + 0.1) / 4.0) < 1e-12);  // metres
    QCOMPARE(m.idtp, 2L);  // track 7 or track 9 covers 2 of the 5 frames
    QVERIFY(std::fabs(m.idf1 - 2.0 * 2 / (5 + 4)) < 1e-12);
    QCOMPARE(countType(acc, MotEventType::Ascend), 1);
  }

  void floorPositions_beyondGate_countAsMissAndFalsePositive() {
    MotAccumulator acc;
    QVERIFY(acc.updateWithPositions(0, {1}, {{0, 0}}, {1}, {{0.6, 0}}, 0.5).ok());
    const Status bad = acc.updateWithPositions(1, {1, 2}, {{0, 0}}, {}, {}, 0.5);
    QVERIFY(!bad);
    QVERIFY2(bad.message().find("every id needs one position") != std::string::npos,
             bad.message().c_str());
    const MotMetrics m = acc.computeMetrics();
    QCOMPARE(m.num_misses, 1L);
    QCOMPARE(m.num_false_positives, 1L);
    QCOMPARE(m.idtp, 0L);
  }

  void iouDistance_knownBoxes_matchDefinition() {
    QCOMPARE(iouDistance({0, 0, 10, 10}, {0, 0, 10, 10}), 0.0);
    QCOMPARE(iouDistance({0, 0, 10, 10}, {20, 20, 5, 5}), 1.0);
    QVERIFY(std::fabs(iouDistance({0, 0, 10, 10}, {5, 0, 10, 10}) - (1.0 - 50.0 / 150.0)) < 1e-12);
    const auto d = iouDistanceMatrix({{0, 0, 10, 10}}, {{5, 0, 10, 10}, {1, 0, 10, 10}}, 0.5);
    QVERIFY(std::isnan(d[0]));  // IoU 1/3 < 0.5: not allowed
    QVERIFY(std::fabs(d[1] - (1.0 - 90.0 / 110.0)) < 1e-12);
  }

  void update_badInput_refusedWithReason() {
    MotAccumulator acc;
    QVERIFY(acc.update(3, {1}, {1}, {0.1}).ok());
    Status s = acc.update(3, {1}, {1}, {0.1});
    QVERIFY(!s);
    QVERIFY2(s.message().find("increasing order") != std::string::npos, s.message().c_str());
    s = acc.update(4, {1, 2}, {1}, {0.1});
    QVERIFY(!s);
    QVERIFY2(s.message().find("expected 2 objects x 1 hypotheses") != std::string::npos,
             s.message().c_str());
    s = acc.update(4, {1, 1}, {}, {});
    QVERIFY(!s);
    QVERIFY2(s.message().find("object id 1 appears twice") != std::string::npos,
             s.message().c_str());
    QCOMPARE(acc.computeMetrics().num_objects, 1L);  // nothing recorded by the bad updates
    QVERIFY(acc.update(4, {1}, {1}, {0.2}).ok());    // and the next good frame works
  }

  void parseMotChallenge_badLines_errorNamesFileAndLine() {
    auto ok = parseMotChallenge("1,1,10,20,30,40,1,-1,-1,-1\n\n2 1 11 21 30 40 1\n", "a.txt");
    QVERIFY(ok.ok());
    QCOMPARE(ok->size(), std::size_t(2));
    QCOMPARE((*ok)[0].box.x, 9.0);  // MATLAB 1-based → 0-based, as py-motmetrics
    QCOMPARE((*ok)[1].frame, 2L);

    auto short_line = parseMotChallenge("1,1,10,20,30,40\n1,2,10\n", "gt.txt");
    QVERIFY(!short_line);
    QCOMPARE(QString::fromStdString(short_line.message()),
             QString("gt.txt:2: expected at least 6 fields (frame,id,bb_left,bb_top,bb_width,"
                     "bb_height), found 3"));
    auto not_number = parseMotChallenge("1,1,ten,20,30,40\n", "gt.txt");
    QVERIFY(!not_number);
    QVERIFY2(
        not_number.message().find("gt.txt:1: field 3 'ten' is not a number") != std::string::npos,
        not_number.message().c_str());
    auto missing = readMotChallenge("no/such/file.txt");
    QVERIFY(!missing);
    QVERIFY(missing.message().find("cannot open MOTChallenge file 'no/such/file.txt'") !=
            std::string::npos);
    auto dup = evaluateMotChallenge(*parseMotChallenge("1,4,0,0,5,5\n1,4,1,1,5,5\n", "g"), {});
    QVERIFY(!dup);
    QVERIFY(dup.message().find("object id 4 appears twice") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestMotMetrics)
#include "tst_mot_metrics.moc"
