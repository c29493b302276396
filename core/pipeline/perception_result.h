#pragma once
// Everything one frame of perception yields for later stages and the console. Plain values;
// safe to copy to another thread.
#include <string>
#include <vector>

#include "core/candidates/person_candidate.h"
#include "core/interest/interest_report.h"
#include "core/maps/plan_view_maps.h"
#include "core/tracking/track.h"

namespace heed::core {

struct FaceCrop {
  int track_id = -1;  // -1 if the face belongs to a candidate not yet tracked
  int candidate_index = -1;
  cv::Rect rect;  // in the image (px)
  // The crop: a copy of the pixels (not shared with the input image). The pipeline writes the
  // next frame's crop into the same memory only if no copy of this cv::Mat is held anywhere
  // else (it checks the reference count), so keeping or handing on a crop is safe. It may be
  // a view into a larger buffer (not continuous).
  cv::Mat bgr;
};

// Thread CPU time (CLOCK_THREAD_CPUTIME_ID) of the same stages, ms: unlike wall time it does
// not grow while the thread waits for a core on a loaded machine.
struct StageCpuTimings {
  double stereo = 0, projection = 0, candidates = 0, faces = 0, tracking = 0, attention = 0,
         interest = 0, total = 0;
};

struct StageTimings {  // ms, wall time (steady clock)
  double stereo = 0, projection = 0, candidates = 0, faces = 0, tracking = 0, attention = 0,
         total = 0;
  double interest = 0;    // fuzzy interest of the confirmed tracks
  StageCpuTimings cpu{};  // the same stages in thread CPU time
};

struct PerceptionResult {
  long frame = 0;
  double stamp = 0;
  PlanViewMaps maps;
  std::vector<PersonCandidate> candidates;
  std::vector<Track> tracks;
  std::vector<FaceCrop> faces;
  std::vector<TrackEvent> events;
  std::vector<InterestReport> interest;  // one per confirmed track
  int face_checks = 0;                   // cascade runs this frame (see the face schedule)
  // Background source (CandidateSource::Background): frames registered into the background
  // so far, and whether this frame was one of them (no candidates then). −1 / false with
  // the likelihood source.
  int background_frames = -1;
  bool background_registering = false;
  StageTimings timings;
};

}  // namespace heed::core
