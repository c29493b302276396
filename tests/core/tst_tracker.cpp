// Multi-person tracker (core/README.md §7) on synthetic candidates at 10 Hz: crossings keep
// identities (by colour and motion, even with identical position noise), a person hidden 1 s is
// kept and re-associated, one hidden 2.5 s is dropped with PersonLost (and re-identified by colour
// when back), a face-less column never becomes a person, ten people are tracked at once; the
// crowd's identity failures: a far person missed 3 frames with a depth jump, two people side by
// side, a person split in two blobs, a person out of view 4 s.
#include <QtTest>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "core/tracking/multi_person_tracker.h"

using namespace heed::core;

namespace {
constexpr double kDt = 0.1;

ColorModel clothes(int b, int g, int r) {
  ColorModel m;
  cv::Mat img(20, 10, CV_8UC3, cv::Scalar(b, g, r));
  // A little texture so the model is not a single bin.
  img(cv::Rect(0, 15, 10, 5)).setTo(cv::Scalar(40, 40, 40));
  computeColorModel(img, cv::Mat(), {}, m);
  return m;
}

PersonCandidate candidate(const Eigen::Vector2d& p, const ColorModel& c, bool face = true) {
  PersonCandidate k;
  k.odom = p;
  k.base = p;
  k.color = c;
  k.face = face;
  k.height_region = 1.7;
  k.distance = p.norm();
  k.bbox = cv::Rect(int(100 * p.y()) + 160, 40, 30, 150);
  k.head_roi = cv::Rect(k.bbox.x, 40, 30, 36);
  return k;
}

int trackNearest(const MultiPersonTracker& t, const Eigen::Vector2d& p) {
  int id = -1;
  double best = 1e9;
  for (const Track& tr : t.tracks())
    if ((tr.x.head<2>() - p).norm() < best) best = (tr.x.head<2>() - p).norm(), id = tr.id;
  return id;
}

int count(const std::vector<TrackEvent>& ev, TrackEventType type) {
  return int(
      std::count_if(ev.begin(), ev.end(), [&](const TrackEvent& e) { return e.type == type; }));
}

const Track* byId(const MultiPersonTracker& t, int id) {
  for (const Track& tr : t.tracks())
    if (tr.id == id) return &tr;
  return nullptr;
}
}  // namespace

class TestTracker : public QObject {
  Q_OBJECT

 private slots:
  void options_defaults_valid_andBadOnesExplained() {
    QVERIFY(TrackerOptions{}.validate().ok());
    TrackerOptions o;
    o.gate = 100;  // above the best possible S with r² = 0.01, σc = 0.3 (≈ 21.2)
    QVERIFY(o.validate().message().find("can never be passed") != std::string::npos);
    o = {};
    o.r2 = -1;
    QVERIFY(o.validate().message().find("r2") != std::string::npos);
    o = {};
    o.color_update = 2;
    QVERIFY(o.validate().message().find("color_update") != std::string::npos);
    QVERIFY(!MultiPersonTracker::create(o).ok());
  }

  void crossing_differentClothes_keepIds() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel red = clothes(30, 30, 200), blue = clothes(200, 60, 20);
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 0.03);
    int id_a = -1, id_b = -1;
    for (int k = 0; k <= 40; ++k) {  // 4 s, paths cross at (2, 0) at t = 2 s
      const double s = k / 40.0;
      const Eigen::Vector2d a(1 + 2 * s, -1.5 + 3 * s), b(1 + 2 * s, 1.5 - 3 * s);
      t.update(k * kDt,
               {candidate(a + Eigen::Vector2d(n(rng), n(rng)), red),
                candidate(b + Eigen::Vector2d(n(rng), n(rng)), blue)},
               ev);
      if (k == 0) {
        QCOMPARE(count(ev, TrackEventType::PersonDetected), 2);
        id_a = t.tracks()[0].id;
        id_b = t.tracks()[1].id;
      }
      QCOMPARE(int(t.tracks().size()), 2);
      // Each person's candidate (index 0 = A) is matched to that person's track.
      QCOMPARE(byId(t, id_a)->candidate_index, 0);
      QCOMPARE(byId(t, id_b)->candidate_index, 1);
      QCOMPARE(count(ev, TrackEventType::PersonTracked), 2);
    }
    // Well after the crossing the estimates sit on the right people.
    QCOMPARE(trackNearest(t, {3.0, 1.5}), id_a);
    QCOMPARE(trackNearest(t, {3.0, -1.5}), id_b);
    QVERIFY(id_a != id_b);
  }

  // Both people get the very same noise draw each frame, and they pass within 5 cm of each
  // other; what tells them apart is their motion and colour.
  void crossing_sameNoiseDifferentColours_keepIds() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel green = clothes(40, 180, 40), yellow = clothes(30, 200, 220);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 0.05);
    int id_a = -1, id_b = -1;
    for (int k = 0; k <= 50; ++k) {
      const double s = k / 50.0;
      const Eigen::Vector2d a(2.0 + 0.6 * s, -1.2 + 2.4 * s), b(2.6 - 0.6 * s, -1.2 + 2.4 * s);
      const Eigen::Vector2d e(n(rng), n(rng));
      // Order swapped every other frame: the tracker may not rely on candidate order.
      std::vector<PersonCandidate> c{candidate(a + e, green), candidate(b + e, yellow)};
      if (k % 2) std::swap(c[0], c[1]);
      t.update(k * kDt, c, ev);
      if (k == 0) {
        id_a = trackNearest(t, a);
        id_b = trackNearest(t, b);
      }
      QCOMPARE(int(t.tracks().size()), 2);
      const int ia = k % 2 ? 1 : 0;  // index of A's candidate this frame
      QCOMPARE(byId(t, id_a)->candidate_index, ia);
      QCOMPARE(byId(t, id_b)->candidate_index, 1 - ia);
    }
    QVERIFY(bhattacharyya(byId(t, id_a)->color, green) <
            bhattacharyya(byId(t, id_a)->color, yellow));
  }

  // They walk towards each other, stand side by side 4 cm apart for 1 s (same noise draw
  // for both: the motion model forgets where they came from), then walk on past each other.
  // Right after they part, position alone favours swapping the two; colour keeps them apart.
  // The same scene with identical clothes does swap them: colour is what decides.
  void crossing_pauseSideBySide_colourDecides() {
    for (const bool same_clothes : {false, true}) {
      MultiPersonTracker t;
      std::vector<TrackEvent> ev;
      const ColorModel green = clothes(40, 180, 40);
      const ColorModel other = same_clothes ? green : clothes(200, 60, 20);
      std::mt19937 rng(3);
      std::normal_distribution<double> n(0.0, 0.03);
      auto path = [](double t, double side) {  // side −1: from the right, +1: from the left
        double y;
        if (t < 1.5)
          y = side * (-1.5 + 0.98 * t);  // 0.98 m/s towards the middle
        else if (t < 2.5)
          y = side * -0.02;  // stand 1 s, 4 cm apart
        else
          y = side * (-0.02 + 0.98 * (t - 2.5));  // and walk on
        return Eigen::Vector2d(2.0, y);
      };
      int id_a = -1, id_b = -1;
      bool swapped = false;
      for (int k = 0; k <= 40; ++k) {
        const double tk = k * kDt;
        const Eigen::Vector2d e(n(rng), n(rng));
        t.update(tk, {candidate(path(tk, 1) + e, green), candidate(path(tk, -1) + e, other)}, ev);
        QCOMPARE(int(t.tracks().size()), 2);
        if (k == 0) {
          id_a = t.tracks()[0].id;
          id_b = t.tracks()[1].id;
        }
        if (byId(t, id_a)->candidate_index != 0) swapped = true;
      }
      if (same_clothes) {
        QVERIFY2(swapped, "with identical clothes the scene is meant to be ambiguous");
      } else {
        QVERIFY2(!swapped, "ids swapped although the clothes differ");
        QCOMPARE(trackNearest(t, path(4.0, 1)), id_a);
        QCOMPARE(trackNearest(t, path(4.0, -1)), id_b);
      }
    }
  }

  void hiddenOneSecond_keptPredicted_reassociatedSameId() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel c = clothes(120, 40, 160);
    int id = -1;
    double max_sigma = 0;
    for (int k = 0; k <= 60; ++k) {
      const Eigen::Vector2d p(1.5 + 0.05 * k, 0.5 - 0.02 * k);  // 0.54 m/s
      const bool hidden = k > 20 && k <= 30;                    // 1 s behind someone
      std::vector<PersonCandidate> cands;
      if (!hidden) cands.push_back(candidate(p, c, k == 0));  // face only at first sight
      t.update(k * kDt, cands, ev);
      QCOMPARE(int(t.tracks().size()), 1);
      if (k == 0) id = t.tracks()[0].id;
      const Track& tr = t.tracks()[0];
      QCOMPARE(tr.id, id);
      QCOMPARE(count(ev, TrackEventType::PersonLost), 0);
      QCOMPARE(count(ev, TrackEventType::PersonTracked), 1);
      const TrackEvent& e = ev.back();
      QCOMPARE(e.matched, !hidden);
      if (hidden) {
        QCOMPARE(tr.state, TrackState::Lost);
        QCOMPARE(tr.candidate_index, -1);
        QVERIFY((tr.x.head<2>() - p).norm() < 0.15);  // the prediction follows the walk
        max_sigma = std::max(max_sigma, e.sigma);
      } else {
        QCOMPARE(tr.state, TrackState::Confirmed);
      }
    }
    qInfo("largest sigma while hidden 1 s: %.3f m", max_sigma);
    QVERIFY(max_sigma > 0.1 && max_sigma < 0.65);
  }

  void hiddenTwoAndHalfSeconds_droppedWithPersonLost() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel c = clothes(120, 40, 160);
    int lost = 0, id = -1;
    double lost_at = -1;
    for (int k = 0; k <= 60; ++k) {
      const Eigen::Vector2d p(2.0, 0.3);
      const bool hidden = k > 10 && k <= 35;  // 2.5 s
      std::vector<PersonCandidate> cands;
      if (!hidden) cands.push_back(candidate(p, c, true));
      t.update(k * kDt, cands, ev);
      if (k == 0) id = t.tracks()[0].id;
      for (const TrackEvent& e : ev)
        if (e.type == TrackEventType::PersonLost) {
          ++lost;
          lost_at = e.stamp;
          QCOMPARE(e.track_id, id);
        }
    }
    QCOMPARE(lost, 1);
    QVERIFY(lost_at > 1.0 + 2.0 - 1e-9 && lost_at < 1.0 + 2.0 + 0.15);  // unseen > 2 s
    QCOMPARE(int(t.tracks().size()), 1);
    // Re-identified by its colour: the same id again (after PersonLost), not a new person.
    QCOMPARE(t.tracks()[0].id, id);
  }

  // With re-identification off, the person hidden 2.5 s comes back as a new person.
  void hiddenTwoAndHalfSeconds_reidOff_newId() {
    TrackerOptions o;
    o.reid_window = 0;
    MultiPersonTracker t(o);
    std::vector<TrackEvent> ev;
    const ColorModel c = clothes(120, 40, 160);
    int id = -1, lost = 0;
    for (int k = 0; k <= 60; ++k) {
      const bool hidden = k > 10 && k <= 35;
      std::vector<PersonCandidate> cands;
      if (!hidden) cands.push_back(candidate({2.0, 0.3}, c, true));
      t.update(k * kDt, cands, ev);
      if (k == 0) id = t.tracks()[0].id;
      lost += count(ev, TrackEventType::PersonLost);
    }
    QCOMPARE(lost, 1);
    QCOMPARE(int(t.tracks().size()), 1);
    QVERIFY(t.tracks()[0].id != id);
  }

  // Out of view 4 s (beyond drop_after): PersonLost at 2 s, then the person walks back in 1.5 m
  // away and gets the old id back, confirmed at once (PersonDetected again). Someone in other
  // clothes walking in at the same moment is a new person.
  void outOfViewFourSeconds_sameClothesReidentified_otherClothesNew() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel mine = clothes(120, 40, 160), other = clothes(40, 180, 40);
    int id = -1, lost = 0, detected_again = 0;
    for (int k = 0; k <= 80; ++k) {
      const bool away = k > 10 && k <= 50;
      std::vector<PersonCandidate> cands;
      if (k <= 10) cands.push_back(candidate({2.0, 1.0}, mine, k == 0));  // face only at first
      if (!away && k > 50) {
        cands.push_back(candidate({2.5, -0.4}, mine, false));
        cands.push_back(candidate({2.5, 0.8}, other, false));
      }
      t.update(k * kDt, cands, ev);
      if (k == 0) id = t.tracks()[0].id;
      lost += count(ev, TrackEventType::PersonLost);
      if (k == 51) detected_again = count(ev, TrackEventType::PersonDetected);
    }
    QCOMPARE(lost, 1);
    QCOMPARE(detected_again, 1);
    QCOMPARE(int(t.tracks().size()), 2);
    const int back = trackNearest(t, {2.5, -0.4}), stranger = trackNearest(t, {2.5, 0.8});
    QCOMPARE(back, id);
    QCOMPARE(byId(t, back)->state, TrackState::Confirmed);
    QVERIFY(stranger != id);
    QCOMPARE(byId(t, stranger)->state, TrackState::Tentative);
  }

  // The crowd's failure: a person 4.5 m away (stereo depth error ~0.1 m with tails to 0.4 m)
  // is missed for 3 frames at 15 Hz and comes back measured 0.4 m deeper. The paper's gate
  // alone starts a new track (a new id, and the old one coasts 2 s beside it); the second
  // pass keeps the id.
  void missedThreeFramesFarAway_depthJump_keepsId() {
    for (const bool second_pass : {false, true}) {
      TrackerOptions o;
      if (!second_pass) o.reassociate_noise = 0;
      MultiPersonTracker t(o);
      std::vector<TrackEvent> ev;
      const ColorModel c = clothes(120, 40, 160);
      const double dt = 1.0 / 15;
      int id = -1;
      for (int k = 0; k <= 40; ++k) {
        Eigen::Vector2d p(4.5, -0.6 + 0.05 * k);  // 0.75 m/s across the view
        const bool missed = k >= 20 && k < 23;
        if (k >= 23) p.x() += 0.4;  // measured 0.4 m deeper once back
        std::vector<PersonCandidate> cands;
        if (!missed) cands.push_back(candidate(p, c, false));
        t.update(k * dt, cands, ev);
        if (k == 0) id = t.tracks()[0].id;
      }
      if (second_pass) {
        QCOMPARE(int(t.tracks().size()), 1);
        QCOMPARE(t.tracks()[0].id, id);
        QVERIFY(t.tracks()[0].matched);
      } else {
        QCOMPARE(int(t.tracks().size()), 2);  // the failure: re-born under a new id
        QVERIFY(trackNearest(t, {4.9, 1.4}) != id);
      }
    }
  }

  // Two people in different clothes walk side by side 0.6 m apart for 2 s, then apart: each
  // keeps its id all along, and no third track appears.
  void sideBySide06mApart_thenApart_keepIds() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel red = clothes(30, 30, 200), blue = clothes(200, 60, 20);
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 0.05);
    int id_a = -1, id_b = -1;
    for (int k = 0; k <= 40; ++k) {
      const double tk = k * kDt, split = tk > 2.0 ? 0.8 * (tk - 2.0) : 0.0;
      const Eigen::Vector2d a(1.5 + 0.9 * tk, -0.3 - split), b(1.5 + 0.9 * tk, 0.3 + split);
      std::vector<PersonCandidate> c{candidate(a + Eigen::Vector2d(n(rng), n(rng)), red, false),
                                     candidate(b + Eigen::Vector2d(n(rng), n(rng)), blue, false)};
      if (k % 2) std::swap(c[0], c[1]);
      t.update(tk, c, ev);
      if (k == 0) {
        id_a = trackNearest(t, a);
        id_b = trackNearest(t, b);
      }
      QCOMPARE(int(t.tracks().size()), 2);
      QCOMPARE(trackNearest(t, a), id_a);
      QCOMPARE(trackNearest(t, b), id_b);
    }
    QVERIFY(id_a != id_b);
  }

  // A tracked person's body split in two blobs (a hole in the disparity): the second blob,
  // 0.35 m away in the same clothes, starts no track; a person in other clothes as close does.
  void splitBlobSameClothes_noSecondTrack_otherClothesTracked() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel coat = clothes(120, 40, 160), other = clothes(40, 180, 40);
    for (int k = 0; k < 10; ++k) t.update(k * kDt, {candidate({3.0, 0.0}, coat, false)}, ev);
    t.update(1.0, {candidate({3.0, 0.0}, coat, false), candidate({3.0, 0.35}, coat, false)}, ev);
    QCOMPARE(int(t.tracks().size()), 1);
    t.update(1.1, {candidate({3.0, 0.0}, coat, false), candidate({3.0, 0.35}, other, false)}, ev);
    QCOMPARE(int(t.tracks().size()), 2);
  }

  void options_identityKeeping_badOnesExplained() {
    TrackerOptions o;
    o.reassociate_noise = -0.1;
    QVERIFY(o.validate().message().find("reassociate_noise") != std::string::npos);
    o = {};
    o.reid_max_color = 1.5;
    QVERIFY(o.validate().message().find("reid_max_color") != std::string::npos);
    o = {};
    o.reid_window = std::nan("");
    QVERIFY(o.validate().message().find("reid_window") != std::string::npos);
    o = {};
    o.birth_exclusion = -1;
    QVERIFY(o.validate().message().find("birth_exclusion") != std::string::npos);
  }

  void facelessColumn_neverConfirmed_untilAFaceIsSeen() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    const ColorModel coat = clothes(20, 30, 60);
    for (int k = 0; k < 100; ++k) {
      t.update(k * kDt, {candidate({3.0, -1.0}, coat, false)}, ev);
      QCOMPARE(int(t.tracks().size()), 1);
      QCOMPARE(t.tracks()[0].state, TrackState::Tentative);
      QVERIFY(!t.tracks()[0].face_seen);
      QVERIFY(ev.empty());  // no PersonDetected, no PersonTracked for a non-person
    }
    const int id = t.tracks()[0].id;
    // A tentative track is kept so that a face found later confirms it (same id).
    t.update(100 * kDt, {candidate({3.0, -1.0}, coat, true)}, ev);
    QCOMPARE(t.tracks()[0].id, id);
    QCOMPARE(t.tracks()[0].state, TrackState::Confirmed);
    QVERIFY(t.tracks()[0].face_this_frame);
    QCOMPARE(count(ev, TrackEventType::PersonDetected), 1);
    t.update(101 * kDt, {candidate({3.0, -1.0}, coat, false)}, ev);
    QCOMPARE(t.tracks()[0].state, TrackState::Confirmed);  // no face needed any more
    QVERIFY(!t.tracks()[0].face_this_frame);
  }

  // The gate on the density S: a fresh track (P = r², so p² = P + r² = 0.02 m²) accepts a candidate
  // 0.2 m away in the next frame, rejects one 0.6 m away (a new track starts) and rejects a colour
  // mismatch at the same place.
  void gate_freshTrack_acceptsNearRejectsFarAndWrongColour() {
    const ColorModel red = clothes(30, 30, 200), blue = clothes(200, 60, 20);
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    t.update(0.0, {candidate({2.0, 0.0}, red)}, ev);
    // Best S of a fresh track = 1/((2π)^{3/2} p_x p_y σc) = 1/(15.75 · 0.02 · 0.3) ≈ 10.6.
    QVERIFY(std::abs(t.likelihood(t.tracks()[0], candidate({2.0, 0.0}, red)) -
                     1.0 / (std::pow(2 * std::numbers::pi, 1.5) * 0.02 * 0.3)) < 1e-9);
    t.update(0.1, {candidate({2.2, 0.0}, red)}, ev);
    QCOMPARE(int(t.tracks().size()), 1);
    QVERIFY(t.tracks()[0].matched);
    MultiPersonTracker far;
    far.update(0.0, {candidate({2.0, 0.0}, red)}, ev);
    far.update(0.1, {candidate({2.6, 0.0}, red)}, ev);
    QCOMPARE(int(far.tracks().size()), 2);
    MultiPersonTracker colour;
    colour.update(0.0, {candidate({2.0, 0.0}, red)}, ev);
    colour.update(0.1, {candidate({2.0, 0.0}, blue)}, ev);
    QCOMPARE(int(colour.tracks().size()), 2);
  }

  void requireFaceOff_confirmsAtOnce() {
    TrackerOptions o;
    o.require_face = false;
    MultiPersonTracker t(o);
    std::vector<TrackEvent> ev;
    t.update(0, {candidate({2, 0}, clothes(1, 2, 3), false)}, ev);
    QCOMPARE(t.tracks()[0].state, TrackState::Confirmed);
    QCOMPARE(count(ev, TrackEventType::PersonDetected), 1);
  }

  void tenPeople_allTrackedWithStableIds() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    std::mt19937 rng(10);
    std::normal_distribution<double> n(0.0, 0.03);
    std::uniform_real_distribution<double> v(-0.6, 0.6);
    std::vector<Eigen::Vector2d> pos, vel;
    std::vector<ColorModel> col;
    for (int i = 0; i < 10; ++i) {
      pos.emplace_back(1.5 + 0.8 * (i % 5), -2.0 + 1.2 * (i / 5) * 3.0);
      vel.emplace_back(v(rng), v(rng) * 0.3);
      col.push_back(clothes(25 * i, 255 - 20 * i, (90 * i) % 256));
    }
    std::map<int, int> id_of;  // person → track id
    for (int k = 0; k < 50; ++k) {
      std::vector<PersonCandidate> c;
      for (int i = 0; i < 10; ++i)
        c.push_back(
            candidate(pos[size_t(i)] + k * kDt * vel[size_t(i)] + Eigen::Vector2d(n(rng), n(rng)),
                      col[size_t(i)], true));
      t.update(k * kDt, c, ev);
      QCOMPARE(int(t.tracks().size()), 10);
      QCOMPARE(count(ev, TrackEventType::PersonTracked), 10);
      for (const Track& tr : t.tracks()) {
        QVERIFY(tr.matched);
        const int person = tr.candidate_index;
        if (k == 0) id_of[person] = tr.id;
        QCOMPARE(tr.id, id_of[person]);
      }
    }
  }

  void badInput_nanCandidateAndTimeGoingBack_noCrash() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    t.update(1.0, {candidate({std::nan(""), 0.0}, {}, true)}, ev);
    QVERIFY(t.tracks().empty());
    t.update(1.1, {candidate({2.0, 0.0}, {}, true)}, ev);
    QCOMPARE(int(t.tracks().size()), 1);
    t.update(0.5, {candidate({2.0, 0.0}, {}, true)}, ev);  // stamp went back: dt = 0
    QCOMPARE(int(t.tracks().size()), 1);
    QVERIFY(t.tracks()[0].matched);
    t.reset();
    QVERIFY(t.tracks().empty());
  }

  // Track::approach, the input of interest_approach.fll: the person's own speed toward the
  // robot. Walking at the robot 0.45 m/s reads about +0.45, walking away about −0.45,
  // crossing in front about 0; a robot driving toward a standing person does not make them
  // approach.
  void approach_towardAwayAcrossAndMovingRobot() {
    const ColorModel c = clothes(40, 160, 40);
    const auto walk = [&](Eigen::Vector2d start, Eigen::Vector2d v, double robot_speed) {
      MultiPersonTracker t;
      std::vector<TrackEvent> ev;
      for (int k = 0; k <= 30; ++k) {
        const Eigen::Vector3d pose(robot_speed * k * kDt, 0.0, 0.0);
        PersonCandidate cand = candidate(start + v * (k * kDt), c, true);
        cand.base = cand.odom - pose.head<2>();
        t.update(k * kDt, {cand}, ev, pose);
      }
      return t.tracks().at(0).approach;
    };
    const double toward = walk({4.0, 0.5}, {-0.45, -0.05}, 0);
    const double away = walk({1.5, 0.2}, {0.45, 0.05}, 0);
    const double across = walk({2.6, 1.0}, {0.0, -0.6}, 0);  // ends at y = −0.8
    const double robot_moves = walk({4.0, 0.0}, {0.0, 0.0}, 0.4);
    qInfo("approach: toward %.3f, away %.3f, across %.3f, robot driving %.3f m/s", toward, away,
          across, robot_moves);
    QVERIFY(std::abs(toward - 0.45) < 0.06);
    QVERIFY(std::abs(away + 0.45) < 0.06);
    QVERIFY(std::abs(across) < 0.25);  // radial part of a crossing at ±17°: ≤ 0.18 m/s
    QVERIFY(std::abs(robot_moves) < 0.05);
  }

  void predictedTrack_basePositionFromRobotPose() {
    MultiPersonTracker t;
    std::vector<TrackEvent> ev;
    t.update(0.0, {candidate({3.0, 1.0}, {}, true)}, ev);
    // Robot at (1, 1) facing +y: the person 2 m ahead (x) → base (0, −2).
    t.update(0.1, {}, ev, Eigen::Vector3d(1.0, 1.0, 1.5707963267948966));
    QVERIFY((t.tracks()[0].base - Eigen::Vector2d(0.0, -2.0)).norm() < 1e-9);
  }
};

QTEST_APPLESS_MAIN(TestTracker)
#include "tst_tracker.moc"
