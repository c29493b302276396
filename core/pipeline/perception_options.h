#pragma once
// All parameters of the perception pipeline: one validated options struct per stage, the
// camera mount and the PTU limits. Plain value; validate() names the offending field.
#include <string>

#include "core/attention/face_attention.h"
#include "core/common/result.h"
#include "core/faces/face_verifier.h"
#include "core/geometry/frames.h"
#include "core/interest/interest_estimator.h"
#include "core/maps/candidate_options.h"
#include "core/maps/plan_view_maps.h"
#include "core/stereo/stereo_options.h"
#include "core/tracking/multi_person_tracker.h"

namespace heed::core {

struct PerceptionOptions {
  StereoOptions stereo;
  PlanViewOptions plan_view;
  CandidateOptions candidates;
  FaceVerifierOptions faces;
  bool verify_faces = true;      // false: no cascade is loaded, no candidate gets a face
  bool copy_face_crops = true;   // PerceptionResult::faces carries copies of the face pixels
  // A confirmed person needs no face to stay tracked (SPEC §5): the cascade runs again on a
  // candidate at a confirmed track's predicted position only when that track's face was last
  // looked for at least this long ago (s), which refreshes its skin model. 0 = every frame
  // (what a per-frame face detection rate, the papers' Table II, measures).
  double face_recheck_interval = 0.5;
  // The same for a tentative track (no face yet), whose face is still being looked for: the
  // cascade runs on it at most this often (s). Both schedules are off when
  // face_recheck_interval is 0.
  double tentative_face_interval = 0.15;
  // Each check of a tentative track that finds no face doubles its interval, up to this (s):
  // someone whose back is turned, or a coat stand, does not cost a cascade run every few
  // frames for as long as it is tracked. A found face resets it.
  double tentative_face_max_interval = 0.6;
  double face_recheck_radius = 0.4;  // m, candidate to predicted track position
  // At most this many cascade runs per frame (0 = no limit); the candidates that waited
  // longest since their person's last check go first (an unknown one has waited forever), the
  // others are due on the next frame. Bounds a frame's face cost when several people are due
  // at once. Off, like the schedules, when face_recheck_interval is 0.
  int max_face_checks_per_frame = 1;
  // And at most this many per second on average (0 = no limit; a token bucket holding one
  // run): the papers' system verified faces at its 4 Hz cycle. At 10–15 Hz most frames then
  // run no cascade, so a frame's median cost stays that of the maps and the tracker; the
  // cascade's cost shows in the p95. Off when face_recheck_interval is 0.
  double max_face_checks_per_second = 4.0;
  TrackerOptions tracker;
  bool estimate_attention = true;  // FaceAttention (SPEC §8) of every track with a face seen
  FaceAttentionOptions attention;
  bool estimate_interest = true;  // fuzzy interest (SPEC §9) of every confirmed track
  std::string interest_file = InterestEstimator::defaultPath();  // FLL rule base
  CameraMount mount;
  PtuLimits ptu_limits;
  // The map frame turns with the camera's heading (the PTU pan), so that the field of view
  // stays inside the map's extent (SPEC §3).
  bool map_follows_camera = true;
  // Result storage (tracks, interest reports with their traces, per-candidate flags) is
  // prepared at creation for this many people, so that the first frames showing up to that
  // many allocate nothing in heed's code either (SPEC §12); more people still work, the
  // storage then grows once.
  int reserve_people = 10;
  Status validate() const;
};

}  // namespace heed::core
