#pragma once
// Face attention of every tracked person (core/README.md §8, fuzzy paper §V-A): a skin model per
// track, built from its verified face when nearer than build_max_distance and refreshed whenever
// the face is seen again; each frame the skin pixels in the person's head ROI are counted and
// compared with the frontal skin area expected at that distance,
//   attention = min(1, N_skin / (A_f · fx · fy / Z²)),
// then smoothed over time with an exponential moving average of time constant `smoothing`.
// Track::attention < 0 means no evidence yet (no skin model). A predicted (unmatched) track
// keeps its last value: its head was not seen this frame.
// Not thread-safe: one FaceAttention per pipeline, called from one thread.
#include <vector>

#include <opencv2/core.hpp>

#include "core/attention/skin_model.h"
#include "core/candidates/person_candidate.h"
#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/tracking/track.h"

namespace heed::core {

struct FaceAttentionOptions {
  double build_max_distance = 2.5;  // m: skin models only from faces nearer than this
  double tau = 0.15;                // H–S distance (see SkinModel) counted as skin
  // A_f: frontal skin area of a face (+ neck where visible) in m². Calibrated on Debian's
  // public-domain portraits with a 0.16 m detector face box: the visible frontal skin measured
  // 0.014 m² (Grace Hopper: glasses, cap, collar) and 0.019 m² (astronaut: neck covered), so
  // 0.018 m² makes a fully visible frontal face ≈ 1 and the harder portrait ≈ 0.77. core/README.md
  // §8's 0.025 m² would assume a bare neck, which indoor clothing rarely shows.
  double face_area = 0.018;
  double dark_limit = 50;     // V below: too dark (model and count)
  double bright_limit = 250;  // channel at or above: clipped (model and count)
  double smoothing = 0.5;     // s, EMA time constant; 0 = no smoothing
  // m: with a depth image and the head's points (PersonCandidate::head_rect), only pixels at
  // a known depth within this of the head's (the median over its points) are counted — a
  // beige wall or a colleague behind the head is not its face, nor is a pixel stereo could
  // not place. 0 = no depth test.
  double depth_band = 0.4;
  Status validate() const;
  SkinModelOptions skinOptions() const;
};

class FaceAttention {
 public:
  explicit FaceAttention(const FaceAttentionOptions& options = {});
  static Result<FaceAttention> create(const FaceAttentionOptions& options);

  // `tracks` are this frame's tracks (Track::candidate_index into `candidates`); sets
  // Track::attention. Distances Z from the candidate (PersonCandidate::distance).
  // `depth` (optional): the frame's depth on the image grid (CV_32FC1 m, or CV_16UC1 ×
  // depth_scale m), which keeps the background out of the skin count (depth_band).
  void update(const cv::Mat& bgr, std::vector<Track>& tracks,
              const std::vector<PersonCandidate>& candidates, const PinholeIntrinsics& K,
              double stamp, const cv::Mat& depth = cv::Mat(), double depth_scale = 1.0);
  void forget(int track_id);
  void reset() { people_.clear(); }

  // The last reason a skin model could not be built for a track ("" if none).
  const std::string& lastRefusal(int track_id) const;
  bool hasSkinModel(int track_id) const;

 private:
  struct Person {
    int id = 0;
    bool has_model = false;
    SkinModel model;
    double attention = -1;  // smoothed
    double stamp = 0;
    std::string refusal;
  };
  Person* find(int id);
  const Person* find(int id) const;
  int countSkin(const Person& p, const cv::Mat& bgr, const cv::Rect& roi, const PersonCandidate& c,
                const cv::Mat& depth, double depth_scale);
  // Median depth (m) of the valid pixels of `rect`; 0 if it has none.
  double medianDepth(const cv::Mat& depth, double depth_scale, const cv::Rect& rect);

  FaceAttentionOptions options_;
  std::vector<Person> people_;
  std::vector<float> depths_;  // scratch of medianDepth, reused
};

}  // namespace heed::core
