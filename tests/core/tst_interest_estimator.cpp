// InterestEstimator on interest.fll: the fuzzy paper's qualitative behaviour (§V-B), the
// no-attention-evidence rule, which tracks are evaluated, and refused rule bases (issue 3).
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>

#include "app/common/allocation_counter.h"
#include "core/interest/interest_estimator.h"
#include "support/resources.h"

using namespace heed::core;

namespace {

InterestEstimator make() {
  auto e = InterestEstimator::fromFile(heed::test::interestFll());
  if (!e) qFatal("%s", e.message().c_str());
  return std::move(*e);
}

// A person at distance d, angle a (deg, + = left) in base_link.
double interest(const InterestEstimator& est, double d, double a_deg, double attention) {
  const double a = a_deg * std::numbers::pi / 180.0;
  return est.evaluateOne(d * std::cos(a), d * std::sin(a), attention).interest;
}

Track confirmed(int id, double x, double y, double attention) {
  Track t;
  t.id = id;
  t.state = TrackState::Confirmed;
  t.base = {x, y};
  t.attention = attention;
  return t;
}

}  // namespace

class TstInterestEstimator : public QObject {
  Q_OBJECT
 private slots:
  void approach_lookingPerson_interestRises();
  void turnAway_atOneMetre_interestDropsSharply();
  void walkOff_lookingPerson_interestFalls();
  void equalDistance_centredOutranksSide();
  void evaluate_confirmedTracksOnly_reportsAndSetsInterest();
  void evaluateFrame_sameTracks_allocatesNothingAfterFirst();
  void evaluateFrame_fewerThenMoreTracks_reusesSpareReports();
  void noAttentionEvidence_neutralAttentionFlagged();
  void inputs_distanceAndAngleFromBaseLink();
  void fromText_missingVariable_refused();
  void approachRuleBase_walkingUp_outranksAStandingOnlooker();
  void approachRuleBase_standing_ratesAsThePaper();
  void systemEdit_removingRequiredVariable_refused();
};

void TstInterestEstimator::approach_lookingPerson_interestRises() {
  const auto est = make();
  double prev = interest(est, 4.0, 0, 0.9);
  const double far = prev;
  for (double d = 3.9; d >= 0.8 - 1e-9; d -= 0.1) {
    const double i = interest(est, d, 0, 0.9);
    QVERIFY2(i >= prev - 1e-12,
             qPrintable(QString("interest fell from %1 to %2 at %3 m").arg(prev).arg(i).arg(d)));
    prev = i;
  }
  qInfo("looking person in front: interest %.3f at 4 m → %.3f at 0.8 m", far, prev);
  QVERIFY(prev - far >= 0.4);
  QVERIFY(prev >= 0.85);
}

void TstInterestEstimator::turnAway_atOneMetre_interestDropsSharply() {
  const auto est = make();
  const double looking = interest(est, 1.0, 0, 0.9), away = interest(est, 1.0, 0, 0.1);
  qInfo("at 1 m: attention 0.9 → %.3f, attention 0.1 → %.3f", looking, away);
  QVERIFY(looking - away >= 0.5);
  QVERIFY(away <= 0.4);
}

void TstInterestEstimator::walkOff_lookingPerson_interestFalls() {
  const auto est = make();
  double prev = interest(est, 0.8, 0, 0.9);
  const double near = prev;
  for (double d = 0.9; d <= 6.0; d += 0.1) {
    const double i = interest(est, d, 0, 0.9);
    QVERIFY(i <= prev + 1e-12);
    prev = i;
  }
  QVERIFY(near - prev >= 0.4);
}

void TstInterestEstimator::equalDistance_centredOutranksSide() {
  const auto est = make();
  for (double d : {0.8, 1.5, 2.5, 4.0}) {
    for (double att : {0.5, 0.9}) {
      const double c = interest(est, d, 0, att);
      for (double side : {-60.0, -40.0, 40.0, 60.0}) {
        const double s = interest(est, d, side, att);
        QVERIFY2(c > s, qPrintable(QString("d=%1 att=%2 side=%3: centre %4 ≤ side %5")
                                       .arg(d)
                                       .arg(att)
                                       .arg(side)
                                       .arg(c)
                                       .arg(s)));
      }
    }
  }
}

void TstInterestEstimator::evaluate_confirmedTracksOnly_reportsAndSetsInterest() {
  const auto est = make();
  std::vector<Track> tracks = {confirmed(1, 1.0, 0.0, 0.9), confirmed(2, 3.0, 1.0, 0.2),
                               confirmed(3, 0.5, 0.5, -1)};
  tracks.push_back(confirmed(4, 1.0, 0.0, 0.9));
  tracks.back().state = TrackState::Tentative;
  std::vector<InterestReport> reports;
  est.evaluate(tracks, reports);
  QCOMPARE(reports.size(), size_t(3));
  QCOMPARE(reports[0].track_id, 1);
  QCOMPARE(reports[2].track_id, 3);
  QCOMPARE(tracks[0].interest, reports[0].interest);
  QCOMPARE(tracks[3].interest, -1.0);  // Tentative: not evaluated
  QVERIFY(tracks[0].interest > tracks[1].interest);
  QCOMPARE(reports[0].trace.rules.size(), size_t(27));
  QCOMPARE(reports[0].trace.outputs[0].aggregated.size(), size_t(101));
  QCOMPARE(reports[0].trace.outputs[0].crisp, reports[0].interest);
  est.evaluate(tracks, reports);  // appends
  QCOMPARE(reports.size(), size_t(6));
}

void TstInterestEstimator::evaluateFrame_sameTracks_allocatesNothingAfterFirst() {
  const auto est = make();
  std::vector<Track> tracks = {confirmed(1, 1.0, 0.0, 0.9), confirmed(2, 3.0, 1.0, 0.2),
                               confirmed(3, 0.5, 0.5, -1)};
  tracks.push_back(confirmed(4, 1.0, 0.0, 0.9));
  tracks.back().state = TrackState::Tentative;
  std::vector<InterestReport> reports, spare;
  est.evaluateFrame(tracks, reports, &spare);  // first frame: the reports get their buffers
  const heed::app::AllocationScope allocations;
  for (int frame = 0; frame < 200; ++frame) {
    for (Track& t : tracks) t.base.x() += 0.01;  // people move; their number stays
    tracks[0].attention = (frame % 10) / 10.0;
    est.evaluateFrame(tracks, reports, &spare);
  }
  QCOMPARE(allocations.count().allocations, std::uint64_t{0});
  // Replaced, not appended: one full report per confirmed track, as a fresh evaluation gives.
  QCOMPARE(reports.size(), size_t(3));
  QCOMPARE(reports[1].track_id, 2);
  QCOMPARE(tracks[1].interest, reports[1].interest);
  const InterestReport fresh = est.evaluateOne(tracks[1].base.x(), tracks[1].base.y(), 0.2);
  QCOMPARE(reports[1].interest, fresh.interest);
  QCOMPARE(reports[1].trace.rules.size(), fresh.trace.rules.size());
  QCOMPARE(reports[1].trace.rules[5].text, fresh.trace.rules[5].text);
  QCOMPARE(reports[1].trace.rules[5].firing, fresh.trace.rules[5].firing);
  QCOMPARE(reports[1].trace.inputs[1].terms[0].term, fresh.trace.inputs[1].terms[0].term);
  QCOMPARE(reports[2].attention_known, false);
}

void TstInterestEstimator::evaluateFrame_fewerThenMoreTracks_reusesSpareReports() {
  const auto est = make();
  std::vector<Track> three = {confirmed(1, 1.0, 0.0, 0.9), confirmed(2, 3.0, 1.0, 0.2),
                              confirmed(3, 0.5, 0.5, 0.5)};
  std::vector<Track> one = {confirmed(2, 2.0, 0.0, 0.4)};
  std::vector<InterestReport> reports, spare;
  est.evaluateFrame(three, reports, &spare);
  est.evaluateFrame(one, reports, &spare);  // the two surplus reports go to spare
  QCOMPARE(reports.size(), size_t(1));
  QCOMPARE(spare.size(), size_t(2));
  const heed::app::AllocationScope allocations;
  for (int frame = 0; frame < 50; ++frame) {
    est.evaluateFrame(frame % 2 ? one : three, reports, &spare);  // people come and go
  }
  QCOMPARE(allocations.count().allocations, std::uint64_t{0});
  QCOMPARE(reports.size(), size_t(1));  // the last frame (49) had one person
  QCOMPARE(reports[0].track_id, 2);
  QCOMPARE(reports[0].interest, est.evaluateOne(2.0, 0.0, 0.4).interest);
  est.evaluateFrame(three, reports, &spare);
  QCOMPARE(reports.size(), size_t(3));
  QCOMPARE(reports[2].track_id, 3);
  QCOMPARE(reports[2].interest, est.evaluateOne(0.5, 0.5, 0.5).interest);
}

void TstInterestEstimator::noAttentionEvidence_neutralAttentionFlagged() {
  const auto est = make();
  std::vector<Track> tracks = {confirmed(7, 1.2, 0.1, -1)};
  std::vector<InterestReport> reports;
  est.evaluate(tracks, reports);
  QCOMPARE(reports[0].attention_known, false);
  QCOMPARE(reports[0].attention, 0.5);  // the Medium attention term's peak
  QCOMPARE(reports[0].interest, est.evaluateOne(1.2, 0.1, 0.5).interest);
  QVERIFY(reports[0].interest > est.evaluateOne(1.2, 0.1, 0.1).interest);
  QVERIFY(reports[0].interest < est.evaluateOne(1.2, 0.1, 0.9).interest);
  std::vector<Track> seen = {confirmed(8, 1.2, 0.1, 0.5)};
  est.evaluate(seen, reports);
  QCOMPARE(reports[1].attention_known, true);
}

void TstInterestEstimator::inputs_distanceAndAngleFromBaseLink() {
  const auto est = make();
  const InterestReport r = est.evaluateOne(1.0, 1.0, 0.7);
  QVERIFY(std::abs(r.distance - std::sqrt(2.0)) < 1e-12);
  QVERIFY(std::abs(r.angle_deg - 45.0) < 1e-12);  // + = left
  QCOMPARE(r.trace.inputs[0].value, r.distance);
  QCOMPARE(r.trace.inputs[1].value, r.angle_deg);
  QCOMPARE(r.trace.inputs[2].value, 0.7);
  const InterestReport behind = est.evaluateOne(-2.0, 0.1, 0.9);  // clamped to the side, flagged
  QCOMPARE(behind.trace.inputs[1].in_range, false);
  QCOMPARE(behind.trace.inputs[1].used, 90.0);
}

void TstInterestEstimator::fromText_missingVariable_refused() {
  const std::string fll = R"(Engine: x
InputVariable: Distance
  range: 0 6
  term: Low Triangle 0 1 2
OutputVariable: Interest
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  term: High Triangle 0 1 1
RuleBlock:
  implication: Minimum
  rule: if Distance is Low then Interest is High
)";
  auto e = InterestEstimator::fromText(fll);
  QVERIFY(!e);
  QCOMPARE(QString::fromStdString(e.message()),
           QString("the interest rule base needs an input variable 'Angle'"));
  auto f = InterestEstimator::fromFile("no/such/interest.fll");
  QVERIFY(!f);
  QCOMPARE(QString::fromStdString(f.message()),
           QString("cannot open FLL file 'no/such/interest.fll': No such file or directory"));
}

void TstInterestEstimator::systemEdit_removingRequiredVariable_refused() {
  auto est = make();
  const double before = interest(est, 1.0, 0, 0.9);
  std::string text = est.system().exportFll();
  for (size_t p; (p = text.find("Attention")) != std::string::npos;) text.replace(p, 9, "Gaze");
  const Status s = est.system().loadFll(text);
  QVERIFY(!s.ok());
  QCOMPARE(QString::fromStdString(s.message()),
           QString("the interest rule base needs an input variable 'Attention'"));
  QCOMPARE(interest(est, 1.0, 0, 0.9), before);
}

// interest_approach.fll: a person walking up from 4 m (no face attention yet) against one
// standing 2.4 m away 25° to the side looking at the robot — the paper's rules rate the first
// lower, the approach puts them above; a person who walks up with their back turned is not
// raised.
void TstInterestEstimator::approachRuleBase_walkingUp_outranksAStandingOnlooker() {
  auto a = InterestEstimator::fromFile(heed::test::interestApproachFll());
  QVERIFY2(a, a ? "" : a.message().c_str());
  const auto paper = make();
  const auto rate = [](const InterestEstimator& e, double d, double deg, double att, double v) {
    const double r = deg * std::numbers::pi / 180.0;
    return e.evaluateOne(d * std::cos(r), d * std::sin(r), att, v).interest;
  };
  const double onlooker = rate(*a, 2.4, -25, 0.9, 0.0);
  const double walker = rate(*a, 4.0, 5, -1, 0.45);
  const double walker_paper = rate(paper, 4.0, 5, -1, 0.45);
  qInfo("walking up from 4 m: %.3f (paper %.3f); onlooker at 2.4 m, 25°: %.3f (paper %.3f)", walker,
        walker_paper, onlooker, rate(paper, 2.4, -25, 0.9, 0.0));
  QVERIFY(walker_paper < onlooker);
  QVERIFY(walker > onlooker + 0.05);
  QVERIFY(rate(*a, 1.5, 0, 0.1, 0.45) <= rate(paper, 1.5, 0, 0.1, 0.0) + 1e-9);
  const InterestReport r = a->evaluateOne(4.0, 0.0, -1, 0.45);
  QCOMPARE(r.approach, 0.45);
  QCOMPARE(int(r.trace.inputs.size()), 4);
}

// Not approaching (standing or leaving), the approach rule base gives the paper's ratings.
void TstInterestEstimator::approachRuleBase_standing_ratesAsThePaper() {
  auto a = InterestEstimator::fromFile(heed::test::interestApproachFll());
  QVERIFY(a);
  const auto paper = make();
  double worst = 0;
  for (double d : {0.8, 1.5, 2.5, 3.5, 5.0})
    for (double deg : {-60.0, -15.0, 0.0, 20.0, 45.0})
      for (double att : {0.1, 0.5, 0.9})
        for (double v : {0.0, -0.4}) {
          const double r = deg * std::numbers::pi / 180.0;
          const double x = d * std::cos(r), y = d * std::sin(r);
          worst = std::max(worst, std::abs(a->evaluateOne(x, y, att, v).interest -
                                           paper.evaluateOne(x, y, att).interest));
        }
  QVERIFY2(worst < 1e-9, qPrintable(QString("largest difference %1").arg(worst)));
}

QTEST_APPLESS_MAIN(TstInterestEstimator)
#include "tst_interest_estimator.moc"
