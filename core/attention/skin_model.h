#pragma once
// Per-person skin colour model in the H–S plane (core/README.md §8, fuzzy paper §V-A): the median
// hue (circular: the wrap at red is handled) and median saturation of a verified face's pixels,
// with too-dark and clipped pixels discarded. The H–S distance of a pixel to the model is
//   d = sqrt((Δh / 60°)² + (Δs)²),  Δh the circular hue difference, s ∈ [0, 1],
// i.e. 60° of hue weigh as much as the full saturation range. Counting also ignores pixels
// much darker than the face itself (V < relative_dark · median V): hair, beard and shadow
// share the hue of skin and differ mostly in brightness.
// Plain value; const methods are thread-safe.
#include <string>

#include <opencv2/core.hpp>

#include "core/common/result.h"

namespace heed::core {

struct SkinModelOptions {
  double dark_limit = 50;             // V (0–255) below: too dark to carry colour
  double bright_limit = 250;          // any channel at or above: clipped / saturated sensor
  double min_saturation = 0.05;       // S below: grey (glasses, teeth, specular), not skin
  double relative_dark = 0.5;         // counting: V below this × the face's median V is not skin
  int min_pixels = 30;                // usable pixels needed to build a model
  double min_usable_fraction = 0.25;  // of the face's central pixels
  Status validate() const;
};

class SkinModel {
 public:
  // Builds the model from a face crop (the detector's face box, BGR). Only its central part
  // (x 20–80 %, y 25–85 %: cheeks, nose, mouth; no hair, no background) is used. Refuses a
  // crop that is empty, too dark, saturated or without enough usable pixels, saying which.
  static Result<SkinModel> fromFace(const cv::Mat& bgr_face, const SkinModelOptions& o = {});

  // Pixels of `bgr_roi` within H–S distance tau of the model (and bright enough). No
  // allocation.
  int countSkin(const cv::Mat& bgr_roi, double tau) const;
  // The same, counting only pixels whose depth (`depth_roi`: the same grid, CV_32FC1 in m or
  // CV_16UC1 × depth_scale m) is known and inside [z_lo, z_hi]: a skin-coloured wall behind the
  // head is not its face, and neither is a pixel stereo could not place (often a wall in the
  // head's occlusion shadow).
  int countSkin(const cv::Mat& bgr_roi, double tau, const cv::Mat& depth_roi, double depth_scale,
                double z_lo, double z_hi) const;
  // H–S distance of one pixel's hue (deg) and saturation ([0, 1]) to the model.
  double distance(double hue_deg, double saturation) const;

  double hue() const { return hue_; }         // degrees [0, 360)
  double saturation() const { return sat_; }  // [0, 1]
  double value() const { return value_; }     // median V of the face (0–255)
  int pixels() const { return pixels_; }      // usable pixels the model was built from

 private:
  double hue_ = 0, sat_ = 0, value_ = 0;
  int pixels_ = 0;
  SkinModelOptions options_;
};

// FaceAttention = min(1, N_skin / A_img) with A_img = A_f · fx · fy / Z² (core/README.md §8 fix:
// the paper's inverted fraction would give full attention to someone turned away). Returns 0 when
// Z, fx, fy or A_f is not positive and finite.
double faceAttention(int n_skin, double distance_z, double fx, double fy, double face_area);

}  // namespace heed::core
