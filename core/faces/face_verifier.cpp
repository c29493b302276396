#include "core/faces/face_verifier.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "core/common/external_call.h"
#include "core/faces/roi_resampler.h"

namespace heed::core {

struct FaceVerifier::Scratch {
  cv::Mat grey, scaled;              // views of the stores below (or of the caller's image)
  cv::Mat grey_store, scaled_store;  // grown to the largest ROI seen, never shrunk
  RoiResampler resampler;            // cv::resize without its per-call allocations
  std::vector<cv::Rect> faces;
};

namespace {
// A size x CV_8UC1 view of `store`, grown when too small: head ROIs change size every frame,
// and writing into a view of the right size reuses the memory instead of reallocating.
// The store starts at kMinSide square and grows with a quarter of headroom, so an ROI
// growing a pixel at a time does not reallocate each frame.
constexpr int kMinSide = 160;  // px: an upscaled head ROI of a distant face
cv::Mat viewOf(cv::Mat& store, cv::Size size) {
  if (store.empty() || store.cols < size.width || store.rows < size.height)
    store.create(std::max({store.rows, size.height + size.height / 4, kMinSide}),
                 std::max({store.cols, size.width + size.width / 4, kMinSide}), CV_8UC1);
  return store(cv::Rect(cv::Point(0, 0), size));
}
}  // namespace

Status FaceVerifierOptions::validate() const {
  auto bad = [](const std::string& w) { return Status(makeError("FaceVerifierOptions: " + w)); };
  if (cascade_path.empty()) return bad("cascade_path is empty");
  if (!(face_width_min > 0) || !std::isfinite(face_width_min))
    return bad("face_width_min must be > 0 m, got " + std::to_string(face_width_min));
  if (!(face_width_max > face_width_min) || !std::isfinite(face_width_max))
    return bad("face_width_max must be > face_width_min (" + std::to_string(face_width_min) +
               " m), got " + std::to_string(face_width_max));
  if (min_face_px < 8 || min_face_px > 256)
    return bad("min_face_px must be in [8, 256], got " + std::to_string(min_face_px));
  if (!(max_upscale >= 1) || !std::isfinite(max_upscale) || max_upscale > 16)
    return bad("max_upscale must be in [1, 16], got " + std::to_string(max_upscale));
  if (!(size_tolerance >= 0) || size_tolerance > 1)
    return bad("size_tolerance must be in [0, 1], got " + std::to_string(size_tolerance));
  if (!(scale_factor > 1.0) || scale_factor > 2.0)
    return bad("scale_factor must be in (1, 2], got " + std::to_string(scale_factor));
  if (min_neighbors < 0 || min_neighbors > 50)
    return bad("min_neighbors must be in [0, 50], got " + std::to_string(min_neighbors));
  return {};
}

FaceVerifier::FaceVerifier(const FaceVerifierOptions& o, std::shared_ptr<cv::CascadeClassifier> c)
    : options_(o), cascade_(std::move(c)), scratch_(std::make_shared<Scratch>()) {
  scratch_->grey_store.create(kMinSide, kMinSide, CV_8UC1);  // before the first frame
  scratch_->scaled_store.create(kMinSide, kMinSide, CV_8UC1);
}

Result<FaceVerifier> FaceVerifier::create(const FaceVerifierOptions& o) {
  if (auto st = o.validate(); !st) return st.error();
  const std::string pkg = kHaarFaceCascade.package;
  const std::string hint = " (the face cascades come with the Debian package " + pkg +
                           ": sudo apt-get install " + pkg +
                           "; or set FaceVerifierOptions::cascade_path)";
  if (!std::ifstream(o.cascade_path).good())
    return makeError("face cascade file not found or not readable: " + o.cascade_path + hint);
  auto cascade = std::make_shared<cv::CascadeClassifier>();
  bool loaded = false;
  try {
    loaded = cascade->load(o.cascade_path);
  } catch (const cv::Exception& e) {
    return makeError("face cascade file " + o.cascade_path + " could not be parsed: " + e.what() +
                     hint);
  }
  if (!loaded || cascade->empty())
    return makeError("face cascade file " + o.cascade_path + " is not a valid OpenCV cascade" +
                     hint);
  return FaceVerifier(o, std::move(cascade));
}

std::pair<double, double> FaceVerifier::expectedFacePx(double distance_m, double fx) const {
  if (!(distance_m > 0) || !std::isfinite(distance_m) || !(fx > 0) || !std::isfinite(fx))
    return {0.0, 0.0};
  return {fx * options_.face_width_min / distance_m, fx * options_.face_width_max / distance_m};
}

std::optional<cv::Rect> FaceVerifier::verify(const cv::Mat& image, const cv::Rect& head_roi,
                                             double distance_m, double fx) const {
  if (image.empty() || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    return std::nullopt;
  const cv::Rect roi = head_roi & cv::Rect(0, 0, image.cols, image.rows);
  if (roi.width < 8 || roi.height < 8) return std::nullopt;
  Scratch& s = *scratch_;
  if (image.channels() == 1) {
    s.grey = image(roi);
  } else {
    s.grey = viewOf(s.grey_store, roi.size());
    cv::cvtColor(image(roi), s.grey,
                 image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  }

  const auto [lo_px, hi_px] = expectedFacePx(distance_m, fx);
  const bool bounded = hi_px > 0;
  const double tol = options_.size_tolerance;
  double scale = 1.0;
  if (bounded && lo_px < options_.min_face_px)
    scale = std::min(options_.max_upscale, options_.min_face_px / std::max(lo_px, 1e-6));
  // Near faces are large: scanning them at full resolution costs much and finds nothing more,
  // so the ROI is shrunk until the smallest expected face is 2 × min_face_px.
  if (bounded && lo_px > 2.0 * options_.min_face_px) scale = 2.0 * options_.min_face_px / lo_px;
  if (!bounded && std::min(roi.width, roi.height) < 2 * options_.min_face_px)
    scale = std::min(options_.max_upscale,
                     2.0 * options_.min_face_px / std::min(roi.width, roi.height));
  const cv::Mat* src = &s.grey;
  if (scale != 1.0) {
    // Bilinear when upscaling, area average when shrinking (as cv::resize's INTER_LINEAR /
    // INTER_AREA), into the reused scratch.
    s.scaled = viewOf(s.scaled_store, RoiResampler::scaledSize(s.grey.size(), scale));
    s.resampler.resize(s.grey, s.scaled, scale);
    if (options_.equalize) cv::equalizeHist(s.scaled, s.scaled);
    src = &s.scaled;
  } else if (options_.equalize) {
    s.scaled = viewOf(s.scaled_store, s.grey.size());
    cv::equalizeHist(s.grey, s.scaled);  // never touches the caller's image
    src = &s.scaled;
  }

  const cv::Size window = cascade_->getOriginalWindowSize();
  const int wmin = std::max(window.width, 1);
  int min_side = std::max(wmin, bounded ? int(std::floor(lo_px * scale * (1.0 - tol))) : wmin);
  int max_side =
      bounded ? int(std::ceil(hi_px * scale * (1.0 + tol))) : std::max(src->cols, src->rows);
  max_side = std::min(max_side, std::min(src->cols, src->rows));
  if (max_side < wmin) return std::nullopt;  // the expected face cannot fit the cascade window
  min_side = std::min(min_side, max_side);

  s.faces.clear();
  {
    // The cascade allocates its pyramid, integral images and candidate lists on every call
    // (about 40 allocations per ROI in OpenCV 4.6); it takes no scratch memory from the caller.
    ExternalCallScope opencv;
    cascade_->detectMultiScale(*src, s.faces, options_.scale_factor, options_.min_neighbors,
                               cv::CASCADE_SCALE_IMAGE, cv::Size(min_side, min_side),
                               cv::Size(max_side, max_side));
  }
  if (s.faces.empty()) return std::nullopt;
  const cv::Rect best =
      *std::max_element(s.faces.begin(), s.faces.end(),
                        [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  const double inv = 1.0 / scale;
  cv::Rect out(roi.x + int(std::lround(best.x * inv)), roi.y + int(std::lround(best.y * inv)),
               std::max(1, int(std::lround(best.width * inv))),
               std::max(1, int(std::lround(best.height * inv))));
  return out & cv::Rect(0, 0, image.cols, image.rows);
}

}  // namespace heed::core
