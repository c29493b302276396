#include "core/maps/candidate_detector.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>
#include <string>

#include "core/common/reuse.h"
#include "core/maps/mat_fill.h"

namespace heed::core {

// How candidates are found
// ------------------------
// core/README.md §4's greedy loop: take the cell c* of maximum L; stop below θ_min; record a candidate;
// suppress L over R(c*); repeat. On its own, the suppression region (ζ_R = 0.6 m) merges two
// people standing closer than ~0.4 m, and a single region straddling two people puts one
// candidate between them.
//
// The rule added here: people are told apart by their heads. A *head peak* is a local
// maximum of the height map H over a square of half-side head_peak_radius, between
// min_head_height and max_head_height high (a maximum at the top of the height band h_max
// is something cut off by the band, e.g. a wall, not a head), and solid: the cells around
// it as high as it, less saddle_drop, hold at least min_head_occupancy (near a camera tilted
// up, stereo smears a near person's disparity over the textureless wall above them, and
// those stray points make isolated maxima at head height). Taking peaks from the highest
// down, a lower peak q is the same person as a higher head when they are closer than
// min_head_separation (two heads cannot be closer than a head's width) or when q's
// "mountain" is joined to a higher
// head without dropping more than saddle_drop below q: an 8-connected path of cells of
// H ≥ H(q) − saddle_drop from q reaches the higher head within ζ_R (a prominence test).
// Within one person, heights fall gradually from the crown to the shoulders, whereas
// between two heads they drop to shoulder height or to the floor. The path follows the
// visible surface (a person's plan view is an arc), so it does not cross the empty inside
// of the arc as a straight chord would. The surviving peaks are the distinct
// heads (a flat top counts as one head at its centre); each map cell belongs to its
// nearest distinct head within ζ_R/2 + head_peak_radius, or to none.
//
// Each greedy step then anchors c* to the head that owns it and keeps only the region's
// cells that belong to that head (or to no head): the candidate's position is the
// O-weighted centroid of those cells, re-centred refine_iterations times (mean shift, so a
// maximum at a person's edge still yields the person's centre), its OR and HR are summed /
// maximised over them, and only those cells (and those of persons handled already) are
// suppressed — the neighbour's cells stay available to the next step. A cell counts for one
// candidate at most. A maximum inside the territory of a head handled already is skipped
// at once. A maximum owned by no head (e.g. a person shorter than min_head_height) behaves
// exactly as in core/README.md §4, on the cells of no head.
// A single person has one distinct head, so the rule never splits one person.

namespace {
constexpr int kNone = -1;
constexpr int kRejected = -2;  // a head whose cells did not make a candidate
constexpr float kPlateau = 0.02f;  // m: maxima this close to a head's top are its plateau
}

Status CandidateOptions::validate() const {
  if (auto s = likelihood.validate(); !s) return makeError("candidates: " + s.message());
  if (!std::isfinite(theta_min) || theta_min < 0 || theta_min > 1)
    return makeError("candidates: theta_min must be in [0, 1] (got " + std::to_string(theta_min) +
                     ")");
  if (max_candidates < 1 || max_candidates > 250)
    return makeError("candidates: max_candidates must be in [1, 250] (got " +
                     std::to_string(max_candidates) + ")");
  for (double v : {head_peak_radius, min_head_height, max_head_height, saddle_drop, surface_offset, min_head_separation,
                   head_box_width, head_box_height, head_roi_scale, head_band, head_width_min,
                   head_width_max, head_reach, head_column_fraction, min_head_occupancy})
    if (!std::isfinite(v) || v < 0)
      return makeError("candidates: head parameters must be finite and >= 0");
  if (head_peak_radius <= 0) return makeError("candidates: head_peak_radius must be > 0 m");
  if (max_head_height <= min_head_height)
    return makeError("candidates: max_head_height must exceed min_head_height");
  if (refine_iterations < 0 || refine_iterations > 20)
    return makeError("candidates: refine_iterations must be in [0, 20]");
  if (head_box_width <= 0 || head_box_height <= 0)
    return makeError("candidates: the head box must have a positive width and height");
  if (head_roi_scale < 1) return makeError("candidates: head_roi_scale must be >= 1");
  if (head_reach <= 0) return makeError("candidates: head_reach must be > 0 m");
  if (head_column_fraction > 1)
    return makeError("candidates: head_column_fraction must be in [0, 1]");
  if (head_width_min > head_width_max)
    return makeError("candidates: head_width_min must not exceed head_width_max");
  if (auto s = color.validate(); !s) return makeError("candidates: " + s.message());
  return {};
}

Result<CandidateDetector> CandidateDetector::create(const CandidateOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  auto l = LikelihoodMap::create(options.likelihood);
  if (!l) return l.error();
  return CandidateDetector(options, std::move(*l));
}

bool CandidateDetector::joinsHead(const cv::Mat& h, cv::Point q, float level, int radius) {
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

void CandidateDetector::findHeads(const cv::Mat& height, const cv::Mat& occupancy,
                                  double cell) {
  // Sized once per map size for the most a map can hold (peaks are local maxima, at most a
  // quarter of the cells), so that a frame with more of them than before does not allocate.
  const size_t bound = height.total() / 4 + 16;
  if (peaks_.capacity() < bound) {
    peaks_.reserve(bound);
    heads_.reserve(bound);
    head_height_.reserve(bound);
    plateau_.reserve(bound);
    head_owner_.reserve(bound);
  }
  peaks_.clear();
  heads_.clear();
  head_height_.clear();
  const int rh = std::max(1, static_cast<int>(std::lround(options_.head_peak_radius / cell)));
  ops_.regionMax(height, 2 * rh + 1, peak_max_);
  const float hmin = static_cast<float>(options_.min_head_height);
  const float hmax = static_cast<float>(options_.max_head_height);
  // A head is solid: the cells around a maximum q (within head_peak_radius) that reach
  // within saddle_drop of its height hold at least min_head_occupancy of O (a head's cells
  // carry the body's column below them, ≳ 0.05 m²). Stray stereo points (a textureless wall
  // smeared with a near person's disparity, a speck) make maxima of ≲ 0.001 m².
  const float drop = static_cast<float>(options_.saddle_drop);
  const double need = options_.min_head_occupancy;
  auto solid = [&](int x, int y) {
    if (need <= 0) return true;
    const float level = height.at<float>(y, x) - drop;
    double sum = 0;
    for (int yy = std::max(0, y - rh); yy <= std::min(height.rows - 1, y + rh); ++yy) {
      const float* h = height.ptr<float>(yy);
      const float* o = occupancy.ptr<float>(yy);
      for (int xx = std::max(0, x - rh); xx <= std::min(height.cols - 1, x + rh); ++xx)
        if (h[xx] >= level) sum += o[xx];
    }
    return sum >= need;
  };
  for (int y = 0; y < height.rows; ++y) {
    const float* h = height.ptr<float>(y);
    const float* m = peak_max_.ptr<float>(y);
    for (int x = 0; x < height.cols; ++x)
      if (h[x] >= hmin && h[x] <= hmax && h[x] >= m[x] && solid(x, y)) peaks_.emplace_back(x, y);
  }
  // Highest first, ties in scan order (std::sort with a total order: no allocation).
  std::sort(peaks_.begin(), peaks_.end(), [&](const cv::Point& a, const cv::Point& b) {
    const float ha = height.at<float>(a), hb = height.at<float>(b);
    if (ha != hb) return ha > hb;
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  const double sep2 = std::pow(options_.min_head_separation / cell, 2);
  const int reach = static_cast<int>(std::lround(options_.likelihood.zeta_r / cell));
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
    if (joinsHead(height, q, hq - static_cast<float>(options_.saddle_drop), reach)) continue;
    heads_.push_back(q);
    head_height_.push_back(hq);
    plateau_.push_back({static_cast<double>(q.x), static_cast<double>(q.y), 1});
  }
  for (size_t i = 0; i < heads_.size(); ++i)
    heads_[i] = cv::Point(static_cast<int>(std::lround(plateau_[i][0] / plateau_[i][2])),
                          static_cast<int>(std::lround(plateau_[i][1] / plateau_[i][2])));
}

void CandidateDetector::detect(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
                               std::vector<PersonCandidate>& out) {
  likelihood_.compute(maps);
  const cv::Mat& occ = likelihood_.occupancy();  // O as the likelihood used it
  const cv::Mat& hgt = maps.height;
  const int rows = occ.rows, cols = occ.cols;
  const double cell = maps.grid.cell;
  cell_size_ = cell;
  const int r = likelihood_.windowCells(cell) / 2;
  maps.likelihood.copyTo(work_l_);
  if (options_.separate_heads)
    findHeads(hgt, maps.occupancy, cell);
  else
    heads_.clear(), head_height_.clear();
  head_owner_.assign(heads_.size(), kNone);
  cell_label_.create(rows, cols, CV_16SC1);
  fillMat(cell_label_, static_cast<short>(kNone));
  // A cell belongs to its nearest head within ζ_R/2 + head_peak_radius: a body extends
  // ζ_R/2 around its axis and the crown lies within head_peak_radius of that axis.
  const double own = r + options_.head_peak_radius / cell;
  const double own2 = own * own;

  // Which head each cell belongs to: its nearest head within `own` (painted once per frame).
  owner_map_.create(rows, cols, CV_16SC1);
  fillMat(owner_map_, static_cast<short>(kNone));
  owner_d2_.create(rows, cols, CV_32FC1);
  fillMat(owner_d2_, std::numeric_limits<float>::infinity());
  const int own_cells = static_cast<int>(std::ceil(own));
  for (int i = 0; i < static_cast<int>(heads_.size()); ++i) {
    const cv::Point h = heads_[i];
    for (int y = std::max(0, h.y - own_cells); y <= std::min(rows - 1, h.y + own_cells); ++y)
      for (int x = std::max(0, h.x - own_cells); x <= std::min(cols - 1, h.x + own_cells); ++x) {
        const float d2 = static_cast<float>((h.x - x) * (h.x - x) + (h.y - y) * (h.y - y));
        if (d2 <= own2 && d2 < owner_d2_.at<float>(y, x)) {
          owner_d2_.at<float>(y, x) = d2;
          owner_map_.at<short>(y, x) = static_cast<short>(i);
        }
      }
  }
  auto owner = [&](int y, int x) { return static_cast<int>(owner_map_.at<short>(y, x)); };

  // Visiting the cells with L ≥ θ_min from the highest L down, skipping suppressed ones, is
  // the greedy "take the maximum, suppress, repeat" without rescanning the map each time.
  if (order_.capacity() < static_cast<size_t>(rows) * static_cast<size_t>(cols))
    order_.reserve(static_cast<size_t>(rows) * static_cast<size_t>(cols));  // once per map size
  order_.clear();
  for (int y = 0; y < rows; ++y) {
    const float* l = work_l_.ptr<float>(y);
    for (int x = 0; x < cols; ++x)
      if (l[x] >= options_.theta_min && l[x] > 0) order_.push_back(y * cols + x);
  }
  const float* lbase = work_l_.ptr<float>();
  std::sort(order_.begin(), order_.end(), [lbase](int a, int b) {
    return lbase[a] != lbase[b] ? lbase[a] > lbase[b] : a < b;  // ties in scan order
  });
  constexpr float kSuppressed = -1.0f;

  int n = 0;
  for (size_t next = 0; next < order_.size() && n < options_.max_candidates; ++next) {
    const int idx = order_[next];
    if (work_l_.ptr<float>()[idx] == kSuppressed) continue;
    const cv::Point c(idx % cols, idx / cols);
    // c* belongs to the person of the head that owns it; a person handled already is done.
    const int anchor = owner(c.y, c.x);
    if (anchor != kNone && head_owner_[anchor] != kNone) {
      work_l_.ptr<float>()[idx] = kSuppressed;
      continue;
    }
    // Cells of a window that this step owns: those of the anchor head or of no head.
    // Cells already given to a candidate are never counted twice.
    auto mine = [&](int y, int x) {
      if (cell_label_.at<short>(y, x) != kNone) return false;
      const int o = owner(y, x);
      return o == kNone || o == anchor;
    };
    auto suppress = [&](cv::Point centre) {
      for (int y = std::max(0, centre.y - r); y <= std::min(rows - 1, centre.y + r); ++y)
        for (int x = std::max(0, centre.x - r); x <= std::min(cols - 1, centre.x + r); ++x) {
          const int o = owner(y, x);
          if (o == kNone || o == anchor || head_owner_[o] != kNone)
            work_l_.at<float>(y, x) = kSuppressed;
        }
      work_l_.at<float>(c) = kSuppressed;  // always progress
    };
    // O-weighted centroid over the owned cells of R(centre), re-centred (mean shift).
    cv::Point centre = c;
    double mr = c.y, mc = c.x, sum_o = 0;
    for (int it = 0; it <= options_.refine_iterations; ++it) {
      double sr = 0, sc = 0, so = 0;
      for (int y = std::max(0, centre.y - r); y <= std::min(rows - 1, centre.y + r); ++y) {
        const float* o = occ.ptr<float>(y);
        for (int x = std::max(0, centre.x - r); x <= std::min(cols - 1, centre.x + r); ++x)
          if (o[x] > 0 && mine(y, x)) {
            sr += o[x] * y;
            sc += o[x] * x;
            so += o[x];
          }
      }
      if (so <= 0) break;
      mr = sr / so;
      mc = sc / so;
      sum_o = so;
      const cv::Point next(static_cast<int>(std::lround(mc)), static_cast<int>(std::lround(mr)));
      if (next == centre) break;
      centre = next;
    }
    // OR, HR over the final owned region; label its cells for the image pass.
    double orv = 0;
    float hrv = static_cast<float>(hgt.at<float>(centre));
    cv::Point top = centre;  // the cell of HR: where the head is
    for (int y = std::max(0, centre.y - r); y <= std::min(rows - 1, centre.y + r); ++y)
      for (int x = std::max(0, centre.x - r); x <= std::min(cols - 1, centre.x + r); ++x)
        if (mine(y, x)) {
          orv += occ.at<float>(y, x);
          if (hgt.at<float>(y, x) > hrv) hrv = hgt.at<float>(y, x), top = {x, y};
        }
    const double lv = likelihood_.likelihood(orv, hrv);
    suppress(c);
    suppress(centre);
    const bool accepted = sum_o > 0 && lv >= options_.theta_min;
    if (anchor != kNone) head_owner_[anchor] = accepted ? n : kRejected;
    if (!accepted) continue;  // its own cells are not a person
    for (int y = std::max(0, centre.y - r); y <= std::min(rows - 1, centre.y + r); ++y)
      for (int x = std::max(0, centre.x - r); x <= std::min(cols - 1, centre.x + r); ++x)
        if (cell_label_.at<short>(y, x) == kNone && mine(y, x))
          cell_label_.at<short>(y, x) = static_cast<short>(n);
    // Candidates dropped on an earlier frame come back with their colour bins' buffers.
    if (static_cast<int>(out.size()) <= n) resizeReusing(out, static_cast<size_t>(n) + 1, spare_);
    if (top_cell_.empty()) top_cell_.reserve(static_cast<size_t>(options_.max_candidates));
    if (static_cast<int>(top_cell_.size()) <= n) top_cell_.emplace_back();
    // The head is measured around its head peak (a solid maximum), else around HR's cell.
    top_cell_[static_cast<size_t>(n)] = anchor != kNone ? heads_[anchor] : top;
    PersonCandidate& cand = out[static_cast<size_t>(n)];
    cand.base = maps.grid.cellCentre(mr, mc);
    if (options_.surface_offset > 0) {
      const Eigen::Vector2d ray = cand.base - camera_xy;
      if (ray.norm() > 1e-6) cand.base += options_.surface_offset * ray.normalized();
    }
    cand.odom = cand.base;
    cand.occupancy_region = orv;
    cand.height_region = hrv;
    cand.likelihood = lv;
    cand.distance = (cand.base - camera_xy).norm();
    cand.bbox = cv::Rect();
    cand.head_roi = cv::Rect();
    cand.face = false;
    cand.face_rect = cv::Rect();
    cand.head_width = 0;
    cand.head_rect = cv::Rect();
    cand.head_sized = false;
    cand.color.bins.assign(cand.color.bins.size(), 0.0f);
    ++n;
  }
  if (spare_.capacity() < static_cast<size_t>(options_.max_candidates))
    spare_.reserve(static_cast<size_t>(options_.max_candidates));
  resizeReusing(out, static_cast<size_t>(n), spare_);
}

cv::Rect CandidateDetector::headRoi(const Eigen::Vector2d& base, double top,
                                    const PinholeIntrinsics& k,
                                    const Eigen::Isometry3d& camera_to_base) const {
  const Eigen::Vector3d cam = camera_to_base.translation();
  Eigen::Vector2d dir = base - cam.head<2>();
  if (dir.norm() < 1e-6) return {};
  dir.normalize();
  const Eigen::Vector2d perp(-dir.y(), dir.x());
  const Eigen::Isometry3d to_cam = camera_to_base.inverse();
  const double hw = 0.5 * options_.head_box_width;
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (double side : {-hw, hw})
    for (double z : {top, top - options_.head_box_height}) {
      const Eigen::Vector2d xy = base + side * perp;
      const Eigen::Vector3d p = to_cam * Eigen::Vector3d(xy.x(), xy.y(), z);
      if (p.z() < 0.05) return {};  // behind or at the camera
      const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  const double cu = 0.5 * (u0 + u1), cv_ = 0.5 * (v0 + v1);
  const double w = (u1 - u0) * options_.head_roi_scale, h = (v1 - v0) * options_.head_roi_scale;
  const double x0 = std::max(0.0, cu - 0.5 * w), y0 = std::max(0.0, cv_ - 0.5 * h);
  const double x1 = std::min<double>(k.width, cu + 0.5 * w);
  const double y1 = std::min<double>(k.height, cv_ + 0.5 * h);
  if (x1 - x0 < 1 || y1 - y0 < 1) return {};
  const int ix0 = static_cast<int>(std::floor(x0)), iy0 = static_cast<int>(std::floor(y0));
  return {ix0, iy0, static_cast<int>(std::ceil(x1)) - ix0, static_cast<int>(std::ceil(y1)) - iy0};
}

bool CandidateDetector::headColumns(int i, int width, PixelStats& s) const {
  // The head is the dense run of columns at the top: starting from the column holding the
  // most head points, extend left and right while columns hold at least
  // head_column_fraction of that count (gaps of up to kGap columns bridged). Stray points
  // (stereo mismatches on a textureless wall, flying pixels at depth edges) sit in sparse
  // columns and do not widen it. Fills hu0, hu1, hz (summed depth) and hn of `s`.
  constexpr int kGap = 2;
  const int* cnt = col_count_.data() + static_cast<size_t>(i) * width;
  const float* dep = col_depth_.data() + static_cast<size_t>(i) * width;
  const int peak = static_cast<int>(std::max_element(cnt, cnt + width) - cnt);
  if (cnt[peak] <= 0) return false;
  const int need =
      std::max(1, static_cast<int>(std::ceil(options_.head_column_fraction * cnt[peak])));
  auto extend = [&](int step) {
    int last = peak;
    for (int u = peak + step, gap = 0; u >= 0 && u < width; u += step) {
      if (cnt[u] >= need) last = u, gap = 0;
      else if (++gap > kGap) break;
    }
    return last;
  };
  s.hu0 = extend(-1);
  s.hu1 = extend(+1);
  s.hz = 0;
  s.hn = 0;
  for (int u = s.hu0; u <= s.hu1; ++u) s.hz += dep[u], s.hn += cnt[u];
  return s.hn > 0;
}

void CandidateDetector::describe(const cv::Mat& bgr, const cv::Mat& depth, double depth_scale,
                                 const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                                 const PinholeIntrinsics& k,
                                 const Eigen::Isometry3d& camera_to_base,
                                 std::vector<PersonCandidate>& cands) {
  const int n = static_cast<int>(cands.size());
  if (n == 0 || pixel_cells.empty() || cell_label_.empty()) return;
  const int big = std::numeric_limits<int>::max();
  stats_.assign(static_cast<size_t>(n), PixelStats{big, big, -1, -1, big, -1, big, -1, 0, 0.0});
  pixel_label_.create(pixel_cells.size(), CV_8UC1);
  fillMat(pixel_label_, static_cast<unsigned char>(255));
  const short* lab = cell_label_.ptr<short>();
  const bool is16 = depth.type() == CV_16UC1;
  // Head points: in the top head_band of the candidate and, on the floor, within head_reach
  // of the cell of its height maximum (a head is at most head_width_max wide around it).
  // Per candidate, how many head points each image column holds and their summed depth.
  const int width = pixel_cells.cols, map_cols = cell_label_.cols;
  const int reach = static_cast<int>(std::ceil(options_.head_reach / cell_size_));
  // Sized once for max_candidates, so that a frame with more candidates than any before
  // does not allocate.
  const size_t bins = static_cast<size_t>(options_.max_candidates) * width;
  if (col_count_.capacity() < bins) col_count_.reserve(bins), col_depth_.reserve(bins);
  col_count_.assign(static_cast<size_t>(n) * width, 0);
  col_depth_.assign(static_cast<size_t>(n) * width, 0.0f);
  for (int v = 0; v < pixel_cells.rows; ++v) {
    const int* cells = pixel_cells.ptr<int>(v);
    const float* hts = pixel_heights.ptr<float>(v);
    unsigned char* pl = pixel_label_.ptr<unsigned char>(v);
    for (int u = 0; u < width; ++u) {
      if (cells[u] < 0) continue;
      const int c = lab[cells[u]];
      if (c < 0 || c >= n) continue;
      pl[u] = static_cast<unsigned char>(c);
      PixelStats& s = stats_[static_cast<size_t>(c)];
      s.u0 = std::min(s.u0, u), s.u1 = std::max(s.u1, u);
      s.v0 = std::min(s.v0, v), s.v1 = std::max(s.v1, v);
      if (hts[u] < cands[static_cast<size_t>(c)].height_region - options_.head_band) continue;
      const cv::Point t = top_cell_[static_cast<size_t>(c)];
      const int row = cells[u] / map_cols, col = cells[u] - row * map_cols;
      if (std::abs(row - t.y) > reach || std::abs(col - t.x) > reach) continue;
      const size_t b = static_cast<size_t>(c) * width + u;
      ++col_count_[b];
      col_depth_[b] += static_cast<float>(is16 ? depth.at<unsigned short>(v, u) * depth_scale
                                               : depth.at<float>(v, u));
      s.hv0 = std::min(s.hv0, v), s.hv1 = std::max(s.hv1, v);
      ++s.hn;
    }
  }
  const bool colour = !bgr.empty() && bgr.type() == CV_8UC3 && bgr.size() == pixel_cells.size();
  if (colour) mask_.create(pixel_cells.size(), CV_8UC1);
  for (int i = 0; i < n; ++i) {
    PersonCandidate& cand = cands[static_cast<size_t>(i)];
    PixelStats& s = stats_[static_cast<size_t>(i)];
    cand.head_roi = headRoi(cand.base, cand.height_region, k, camera_to_base);
    if (s.u1 < 0) continue;  // no pixel (built from points)
    cand.bbox = cv::Rect(s.u0, s.v0, s.u1 - s.u0 + 1, s.v1 - s.v0 + 1);
    if (s.hn > 0 && headColumns(i, width, s)) {
      cand.head_width = (s.hu1 - s.hu0 + 1) * (s.hz / s.hn) / k.fx;
      cand.head_rect = cv::Rect(s.hu0, s.hv0, s.hu1 - s.hu0 + 1, s.hv1 - s.hv0 + 1);
      cand.head_sized = cand.head_width >= options_.head_width_min &&
                        cand.head_width <= options_.head_width_max;
    }
    if (colour) {
      cv::Mat m = mask_(cand.bbox);
      cv::compare(pixel_label_(cand.bbox), cv::Scalar(i), m, cv::CMP_EQ);
      computeColorModel(bgr(cand.bbox), m, options_.color, cand.color);
    }
  }
}

}  // namespace heed::core
