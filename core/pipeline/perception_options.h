#pragma once
// All parameters of the perception pipeline: one validated options struct per stage, the
// camera mount and the PTU limits. Plain value; validate() names the offending field.
#include <string>

#include "core/attention/face_attention.h"
#include "core/candidates/background_options.h"
#include "core/candidates/candidate_options.h"
#include "core/common/result.h"
#include "core/faces/face_verifier.h"
#include "core/geometry/frames.h"
#include "core/interest/interest_estimator.h"
#include "core/maps/plan_view_maps.h"
#include "core/pipeline/face_check_schedule.h"
#include "core/stereo/stereo_options.h"
#include "core/tracking/multi_person_tracker.h"

namespace heed::core {

// Where person candidates come from (core/README.md §4, §4b): the multi-agent paper's
// likelihood map, or the fuzzy paper's objects above a registered background height map.
enum class CandidateSource { Likelihood, Background };
const char* candidateSourceName(CandidateSource s);  // "likelihood" / "background"
// Parses "likelihood" / "background"; false for anything else.
bool parseCandidateSource(const std::string& text, CandidateSource& out);

struct PerceptionOptions {
  StereoOptions stereo;
  PlanViewOptions plan_view;
  CandidateOptions candidates;
  CandidateSource detector = CandidateSource::Likelihood;
  BackgroundOptions background;  // used when detector is Background
  FaceVerifierOptions faces;
  bool verify_faces = true;     // false: no cascade is loaded, no candidate gets a face
  bool copy_face_crops = true;  // PerceptionResult::faces carries copies of the face pixels
  // When the cascade runs on which candidate (FaceCheckSchedule: re-check intervals of
  // confirmed and tentative tracks, per-frame and per-second budgets; recheck_interval 0 =
  // every head-sized candidate every frame). The pipeline's schedule starts with these.
  FaceCheckScheduleOptions face_schedule;
  TrackerOptions tracker;
  bool estimate_attention =
      true;  // FaceAttention (core/README.md §8) of every track with a face seen
  FaceAttentionOptions attention;
  bool estimate_interest = true;  // fuzzy interest (core/README.md §9) of every confirmed track
  // FLL rule base of the interest; required when estimate_interest (the tools pass their
  // installed resources/fuzzy/interest.fll).
  std::string interest_file;
  CameraMount mount;
  PtuLimits ptu_limits;
  // The map frame turns with the camera's heading (the PTU pan), so that the field of view
  // stays inside the map's extent (core/README.md §3).
  bool map_follows_camera = true;
  // Result storage (tracks, interest reports with their traces, per-candidate flags) is
  // prepared at creation for this many people, so that the first frames showing up to that
  // many allocate nothing in heed's code either (core/README.md §12); more people still work, the
  // storage then grows once.
  int reserve_people = 10;
  Status validate() const;
};

}  // namespace heed::core
