#pragma once
// Face verification in a candidate's head ROI (core/README.md §5): a Viola–Jones cascade from
// Debian's opencv-data run on the grey ROI only, with the face size bounded by the distance (a real
// face is 0.12–0.22 m wide → fx·w/Z px) and small ROIs upscaled so the expected face is at
// least min_face_px wide (the paper's detector misses faces under 15 px, i.e. beyond 2 m at
// 320×240; upscaling ×2–4 lets alt2 find a 10–12 px face). Large near faces are scanned on a
// shrunk ROI (smallest expected face 2 × min_face_px), so the cost per ROI stays about
// constant (measured 3.5–5 ms of CPU per head ROI, Release, one thread). Its own scratch
// images grow to the largest ROI seen and are reused, so verify() allocates only inside
// OpenCV's detectMultiScale (marked with an ExternalCallScope, see core/common/external_call.h).
// Threading: verify() is const but uses the cascade's and its own scratch state: use one
// FaceVerifier per thread (copies share the loaded cascade; make one per thread with create()).
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/common/system_files.h"

namespace cv {
class CascadeClassifier;
}

namespace heed::core {

struct FaceVerifierOptions {
  // Haar (default) or LBP (kLbpFaceCascade), both from the Debian package opencv-data.
  std::string cascade_path = kHaarFaceCascade.path;
  double face_width_min = 0.12;  // m, smallest real face (detector box) width
  double face_width_max = 0.22;  // m, largest
  // Upscale target: the smallest expected face (face_width_min at the distance) is brought to
  // at least this many px (within max_upscale). core/README.md §5 asks for ≥ 24. At 24 the 12-px
  // faces of the test photos are found at only 0–25 % of ±2 px ROI offsets, at 32 at all of
  // them. 40 gives the 16–20 px faces of 2–3 m more cascade scales: Table II at 2.5 m 92.4 →
  // 96.9 %, 3 m 87.6 → 92.6 % (held-out seeds 1001 / 2002: 2.5 m 92.3 / 92.2 → 96.8 / 97.1 %),
  // the same false faces on the texture tiles, the face stage +4 % mean CPU (heed-bench).
  int min_face_px = 40;
  double max_upscale = 4.0;      // never upscale more than this
  double size_tolerance = 0.15;  // relative slack on the distance-derived size bounds
  // Fine pyramid + strict grouping: a real face gathers many neighbours over the fine scales,
  // a texture rarely does (measured false-positive rate on head-ROI-sized tiles of skimage's
  // textures and cat: ~0.06 % at the 12-px face scale, 0 at 24 px and above).
  double scale_factor = 1.05;  // cascade pyramid step
  int min_neighbors = 8;       // cascade grouping threshold
  bool equalize = false;       // histogram-equalise the (scaled) ROI first (more false hits)
  Status validate() const;
};

class FaceVerifier {
 public:
  // Loads the cascade. A missing or unreadable file is an error naming the path and the
  // Debian package that provides it.
  static Result<FaceVerifier> create(const FaceVerifierOptions& options = {});

  // Runs the cascade on grey(head_roi ∩ image) and returns the best face (the largest one)
  // in full-image coordinates, or nothing. `grey` is CV_8UC1 (CV_8UC3 BGR is converted).
  // distance_m / fx bound the face size; if either is not positive and finite the size is
  // unbounded (only min_face_px applies).
  std::optional<cv::Rect> verify(const cv::Mat& grey, const cv::Rect& head_roi, double distance_m,
                                 double fx) const;

  // Expected face width range (px) at a distance, before upscaling.
  std::pair<double, double> expectedFacePx(double distance_m, double fx) const;

  const FaceVerifierOptions& options() const { return options_; }

 private:
  FaceVerifier(const FaceVerifierOptions& o, std::shared_ptr<cv::CascadeClassifier> c);
  FaceVerifierOptions options_;
  std::shared_ptr<cv::CascadeClassifier> cascade_;
  struct Scratch;
  std::shared_ptr<Scratch> scratch_;
};

}  // namespace heed::core
