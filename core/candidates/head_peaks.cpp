#include "core/candidates/head_peaks.h"

#include <algorithm>
#include <cmath>

namespace heed::core {

// The rule
// --------
// People are told apart by their heads. A *head peak* is a local maximum of the height map H
// over a square of half-side head_peak_radius, between min_head_height and max_head_height
// high (a maximum at the top of the height band h_max is something cut off by the band,
// e.g. a wall, not a head), and solid: the cells around it as high as it, less
// saddle_drop, hold at least min_head_occupancy (near a camera tilted up, stereo smears a
// near person's disparity over the textureless wall above them, and those stray points make
// isolated maxima at head height). Taking peaks from the highest down, a lower peak q is the
// same person as a higher head when they are closer than min_head_separation (two heads
// cannot be closer than a head's width) or when q's "mountain" is joined to a higher head
// without dropping more than saddle_drop below q: an 8-connected path of cells of
// H ≥ H(q) − saddle_drop from q reaches the higher head within ζ_R (a prominence test).
// Within one person, heights fall gradually from the crown to the shoulders, whereas
// between two heads they drop to shoulder height or to the floor. The path follows the
// visible surface (a person's plan view is an arc), so it does not cross the empty inside
// of the arc as a straight chord would. The surviving peaks are the distinct heads (a flat
// top counts as one head at its centre).

namespace {
constexpr int kNone = -1;
constexpr float kPlateau = 0.02f;  // m: maxima this close to a head's top are its plateau
}  // namespace

void HeadPeaks::clear() {
  heads_.clear();
  head_height_.clear();
}

void HeadPeaks::erase(const std::vector<char>& drop) {
  size_t kept = 0;
  for (size_t i = 0; i < heads_.size(); ++i) {
    if (i < drop.size() && drop[i]) continue;
    heads_[kept] = heads_[i];
    head_height_[kept] = head_height_[i];
    ++kept;
  }
  heads_.resize(kept);
  head_height_.resize(kept);
}

// Sized once per map size for the most a map can hold (peaks are local maxima, at most a
// quarter of the cells), so that a frame with more of them than before does not allocate.
void HeadPeaks::reserveFor(size_t cells) {
  const size_t bound = cells / 4 + 16;
  if (peaks_.capacity() >= bound) return;
  peaks_.reserve(bound);
  heads_.reserve(bound);
  head_height_.reserve(bound);
  plateau_.reserve(bound);
}

// A head is solid: the cells around a maximum (within head_peak_radius) that reach within
// saddle_drop of its height hold at least min_head_occupancy of O (a head's cells carry the
// body's column below them, ≳ 0.05 m²). Stray stereo points (a textureless wall smeared with
// a near person's disparity, a speck) make maxima of ≲ 0.001 m².
bool HeadPeaks::solid(const cv::Mat& height, const cv::Mat& occupancy, int x, int y, int rh,
                      const CandidateOptions& o) const {
  const double need = o.min_head_occupancy;
  if (need <= 0) return true;
  const float level = height.at<float>(y, x) - static_cast<float>(o.saddle_drop);
  double sum = 0;
  for (int yy = std::max(0, y - rh); yy <= std::min(height.rows - 1, y + rh); ++yy) {
    const float* h = height.ptr<float>(yy);
    const float* occ = occupancy.ptr<float>(yy);
    for (int xx = std::max(0, x - rh); xx <= std::min(height.cols - 1, x + rh); ++xx)
      if (h[xx] >= level) sum += occ[xx];
  }
  return sum >= need;
}

// Every solid local maximum within the head heights, highest first (ties in scan order).
void HeadPeaks::collectPeaks(const cv::Mat& height, const cv::Mat& occupancy, int rh,
                             const CandidateOptions& o) {
  ops_.regionMax(height, 2 * rh + 1, peak_max_);
  const float hmin = static_cast<float>(o.min_head_height);
  const float hmax = static_cast<float>(o.max_head_height);
  for (int y = 0; y < height.rows; ++y) {
    const float* h = height.ptr<float>(y);
    const float* m = peak_max_.ptr<float>(y);
    for (int x = 0; x < height.cols; ++x)
      if (h[x] >= hmin && h[x] <= hmax && h[x] >= m[x] && solid(height, occupancy, x, y, rh, o))
        peaks_.emplace_back(x, y);
  }
  // std::sort with a total order: no allocation.
  std::sort(peaks_.begin(), peaks_.end(), [&](const cv::Point& a, const cv::Point& b) {
    const float ha = height.at<float>(a), hb = height.at<float>(b);
    if (ha != hb) return ha > hb;
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
}

void HeadPeaks::find(const cv::Mat& height, const cv::Mat& occupancy, double cell,
                     const CandidateOptions& o) {
  reserveFor(height.total());
  peaks_.clear();
  clear();
  const int rh = std::max(1, static_cast<int>(std::lround(o.head_peak_radius / cell)));
  collectPeaks(height, occupancy, rh, o);
  const double sep2 = std::pow(o.min_head_separation / cell, 2);
  const int reach = static_cast<int>(std::lround(o.likelihood.zeta_r / cell));
  plateau_.clear();
  for (const cv::Point& q : peaks_) {
    const float hq = height.at<float>(q);
    int near = kNone;  // an accepted head closer than min_head_separation
    for (int i = 0; i < static_cast<int>(heads_.size()) && near == kNone; ++i)
      if (std::pow(heads_[i].x - q.x, 2) + std::pow(heads_[i].y - q.y, 2) < sep2) near = i;
    if (near != kNone) {
      if (hq >= head_height_[near] - kPlateau) {  // a flat top: the head sits at its centre
        auto& pl = plateau_[static_cast<size_t>(near)];
        pl[0] += q.x, pl[1] += q.y, pl[2] += 1;
      }
      continue;
    }
    if (joinsHead(height, q, hq - static_cast<float>(o.saddle_drop), reach)) continue;
    heads_.push_back(q);
    head_height_.push_back(hq);
    plateau_.push_back({static_cast<double>(q.x), static_cast<double>(q.y), 1});
  }
  for (size_t i = 0; i < heads_.size(); ++i)
    heads_[i] = cv::Point(static_cast<int>(std::lround(plateau_[i][0] / plateau_[i][2])),
                          static_cast<int>(std::lround(plateau_[i][1] / plateau_[i][2])));
}

bool HeadPeaks::joinsHead(const cv::Mat& h, cv::Point q, float level, int radius) {
  // Flood fill (8-connected) from q over cells with H ≥ level, inside the square of side
  // 2·radius+1 around q; true if it reaches a head accepted so far.
  const int cols = h.cols;
  if (visit_.size() != h.total()) visit_.assign(h.total(), 0), stamp_ = 0;
  if (++stamp_ == 0) std::fill(visit_.begin(), visit_.end(), 0), stamp_ = 1;
  // Each cell of the square is pushed at most once: sized for that at once rather than
  // grown by doubling over the first frames with a larger blob (no allocation once warm).
  const size_t side = static_cast<size_t>(2 * radius + 1);
  if (stack_.capacity() < side * side) stack_.reserve(side * side);
  if (head_cell_.capacity() < heads_.capacity()) head_cell_.reserve(heads_.capacity());
  head_cell_.clear();
  for (const cv::Point& p : heads_)
    if (std::abs(p.x - q.x) <= radius && std::abs(p.y - q.y) <= radius) head_cell_.push_back(p);
  if (head_cell_.empty()) return false;
  const int x0 = std::max(0, q.x - radius), x1 = std::min(cols - 1, q.x + radius);
  const int y0 = std::max(0, q.y - radius), y1 = std::min(h.rows - 1, q.y + radius);
  stack_.clear();
  stack_.push_back(q.y * cols + q.x);
  visit_[static_cast<size_t>(q.y * cols + q.x)] = stamp_;
  while (!stack_.empty()) {
    const int i = stack_.back();
    stack_.pop_back();
    const int y = i / cols, x = i % cols;
    for (const cv::Point& p : head_cell_)
      if (p.x == x && p.y == y) return true;
    for (int yy = std::max(y0, y - 1); yy <= std::min(y1, y + 1); ++yy)
      for (int xx = std::max(x0, x - 1); xx <= std::min(x1, x + 1); ++xx) {
        const int j = yy * cols + xx;
        if (visit_[static_cast<size_t>(j)] == stamp_ || h.at<float>(yy, xx) < level) continue;
        visit_[static_cast<size_t>(j)] = stamp_;
        stack_.push_back(j);
      }
  }
  return false;
}

}  // namespace heed::core
