#include "core/candidates/map_candidate_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/reuse.h"
#include "core/maps/mat_fill.h"

namespace heed::core {

// How candidates are found
// ------------------------
// core/README.md §4's greedy loop: take the cell c* of maximum L; stop below θ_min; record a
// candidate; suppress L over R(c*); repeat. On its own, the suppression region (ζ_R = 0.6 m)
// merges two people standing closer than ~0.4 m, and a single region straddling two people
// puts one candidate between them. The rule added here tells people apart by their heads
// (head_peaks.cpp): each map cell belongs to its nearest distinct head within
// ζ_R/2 + head_peak_radius, or to none.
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
constexpr float kSuppressed = -1.0f;
}  // namespace

Result<MapCandidateDetector> MapCandidateDetector::create(const CandidateOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  auto l = LikelihoodMap::create(options.likelihood);
  if (!l) return l.error();
  return MapCandidateDetector(options, std::move(*l));
}

// Which head each cell belongs to: its nearest head within `own` cells (painted once per
// frame). A body extends ζ_R/2 around its axis and the crown lies within head_peak_radius
// of that axis.
void MapCandidateDetector::paintOwners(double own) {
  const int rows = ws_.l.rows, cols = ws_.l.cols;
  const double own2 = own * own;
  ws_.owner.create(rows, cols, CV_16SC1);
  fillMat(ws_.owner, static_cast<short>(kNone));
  ws_.owner_d2.create(rows, cols, CV_32FC1);
  fillMat(ws_.owner_d2, std::numeric_limits<float>::infinity());
  const int own_cells = static_cast<int>(std::ceil(own));
  const auto& heads = heads_.heads();
  for (int i = 0; i < static_cast<int>(heads.size()); ++i) {
    const cv::Point h = heads[i];
    for (int y = std::max(0, h.y - own_cells); y <= std::min(rows - 1, h.y + own_cells); ++y)
      for (int x = std::max(0, h.x - own_cells); x <= std::min(cols - 1, h.x + own_cells); ++x) {
        const float d2 = static_cast<float>((h.x - x) * (h.x - x) + (h.y - y) * (h.y - y));
        if (d2 <= own2 && d2 < ws_.owner_d2.at<float>(y, x)) {
          ws_.owner_d2.at<float>(y, x) = d2;
          ws_.owner.at<short>(y, x) = static_cast<short>(i);
        }
      }
  }
}

// Visiting the cells with L ≥ θ_min from the highest L down, skipping suppressed ones, is
// the greedy "take the maximum, suppress, repeat" without rescanning the map each time.
void MapCandidateDetector::orderCells() {
  const int rows = ws_.l.rows, cols = ws_.l.cols;
  if (ws_.order.capacity() < static_cast<size_t>(rows) * static_cast<size_t>(cols))
    ws_.order.reserve(static_cast<size_t>(rows) * static_cast<size_t>(cols));  // once per size
  ws_.order.clear();
  for (int y = 0; y < rows; ++y) {
    const float* l = ws_.l.ptr<float>(y);
    for (int x = 0; x < cols; ++x)
      if (l[x] >= options_.theta_min && l[x] > 0) ws_.order.push_back(y * cols + x);
  }
  const float* lbase = ws_.l.ptr<float>();
  std::sort(ws_.order.begin(), ws_.order.end(), [lbase](int a, int b) {
    return lbase[a] != lbase[b] ? lbase[a] > lbase[b] : a < b;  // ties in scan order
  });
}

// Cells of a window that the step anchored to `anchor` owns: those of the anchor head or of
// no head. Cells already given to a candidate are never counted twice.
bool MapCandidateDetector::mine(int y, int x, int anchor) const {
  if (regions_.cell_label.at<short>(y, x) != kNone) return false;
  const int o = owner(y, x);
  return o == kNone || o == anchor;
}

// Suppresses R(centre)'s cells of the anchor head, of no head and of persons handled already.
void MapCandidateDetector::suppress(cv::Point centre, int anchor, int r) {
  const int rows = ws_.l.rows, cols = ws_.l.cols;
  for (int y = std::max(0, centre.y - r); y <= std::min(rows - 1, centre.y + r); ++y)
    for (int x = std::max(0, centre.x - r); x <= std::min(cols - 1, centre.x + r); ++x) {
      const int o = owner(y, x);
      if (o == kNone || o == anchor || ws_.head_owner[o] != kNone)
        ws_.l.at<float>(y, x) = kSuppressed;
    }
}

// O-weighted centroid over the owned cells of R(centre), re-centred (mean shift); then OR and
// HR over the final owned region.
MapCandidateDetector::Region MapCandidateDetector::grow(cv::Point c, int anchor, int r,
                                                        const cv::Mat& occ,
                                                        const cv::Mat& hgt) const {
  const int rows = occ.rows, cols = occ.cols;
  Region g;
  g.centre = c;
  g.row = c.y;
  g.col = c.x;
  for (int it = 0; it <= options_.refine_iterations; ++it) {
    double sr = 0, sc = 0, so = 0;
    for (int y = std::max(0, g.centre.y - r); y <= std::min(rows - 1, g.centre.y + r); ++y) {
      const float* o = occ.ptr<float>(y);
      for (int x = std::max(0, g.centre.x - r); x <= std::min(cols - 1, g.centre.x + r); ++x)
        if (o[x] > 0 && mine(y, x, anchor)) {
          sr += o[x] * y;
          sc += o[x] * x;
          so += o[x];
        }
    }
    if (so <= 0) break;
    g.row = sr / so;
    g.col = sc / so;
    g.sum_o = so;
    const cv::Point next(static_cast<int>(std::lround(g.col)),
                         static_cast<int>(std::lround(g.row)));
    if (next == g.centre) break;
    g.centre = next;
  }
  g.height = hgt.at<float>(g.centre);
  g.top = g.centre;
  for (int y = std::max(0, g.centre.y - r); y <= std::min(rows - 1, g.centre.y + r); ++y)
    for (int x = std::max(0, g.centre.x - r); x <= std::min(cols - 1, g.centre.x + r); ++x)
      if (mine(y, x, anchor)) {
        g.occupancy += occ.at<float>(y, x);
        if (hgt.at<float>(y, x) > g.height) g.height = hgt.at<float>(y, x), g.top = {x, y};
      }
  return g;
}

// The accepted region's owned cells become candidate n's, for the image pass.
void MapCandidateDetector::label(cv::Point centre, int anchor, int r, int n) {
  cv::Mat& lab = regions_.cell_label;
  for (int y = std::max(0, centre.y - r); y <= std::min(lab.rows - 1, centre.y + r); ++y)
    for (int x = std::max(0, centre.x - r); x <= std::min(lab.cols - 1, centre.x + r); ++x)
      if (lab.at<short>(y, x) == kNone && mine(y, x, anchor))
        lab.at<short>(y, x) = static_cast<short>(n);
}

// The map-side fields of a candidate; the image-side ones cleared for describe().
void MapCandidateDetector::fill(PersonCandidate& cand, const Region& g, double likelihood,
                                const PlanViewGeometry& grid,
                                const Eigen::Vector2d& camera_xy) const {
  cand.base = grid.cellCentre(g.row, g.col);
  if (options_.surface_offset > 0) {
    const Eigen::Vector2d ray = cand.base - camera_xy;
    if (ray.norm() > 1e-6) cand.base += options_.surface_offset * ray.normalized();
  }
  cand.odom = cand.base;
  cand.occupancy_region = g.occupancy;
  cand.height_region = g.height;
  cand.likelihood = likelihood;
  cand.distance = (cand.base - camera_xy).norm();
  cand.bbox = cv::Rect();
  cand.head_roi = cv::Rect();
  cand.face = false;
  cand.face_rect = cv::Rect();
  cand.head_width = 0;
  cand.head_rect = cv::Rect();
  cand.head_sized = false;
  cand.color.bins.assign(cand.color.bins.size(), 0.0f);
}

// A split that made no one: a head whose region failed θ_min beside a higher head whose
// region failed too (within ζ_R, the prominence test's reach) took cells the higher one
// needed — near a camera tilted up, a tall person's near shoulder or arm stands out of
// their plan view as a second maximum 0.3 m below the crown and 0.3 m in front of it, and
// the person's cells, shared between the two, make neither a candidate. Such lower heads are
// dropped and the greedy pass runs again, so the person's cells count once, whole. Splits
// where a side was accepted are kept (two people, one of them only partly in view).
bool MapCandidateDetector::dropFailedSplits(double cell) {
  const auto& heads = heads_.heads();
  const double reach2 = std::pow(options_.likelihood.zeta_r / cell, 2);
  if (ws_.drop.capacity() < heads.capacity()) ws_.drop.reserve(heads.capacity());  // once
  ws_.drop.assign(heads.size(), 0);
  bool any = false;
  // Heads come highest first, so the higher heads of head j are those before it.
  for (size_t j = 1; j < heads.size(); ++j) {
    if (ws_.head_owner[j] != kRejected) continue;
    for (size_t i = 0; i < j && !ws_.drop[j]; ++i) {
      if (ws_.head_owner[i] != kRejected || ws_.drop[i]) continue;
      const double dx = heads[i].x - heads[j].x, dy = heads[i].y - heads[j].y;
      if (dx * dx + dy * dy <= reach2) ws_.drop[j] = 1, any = true;
    }
  }
  if (any) heads_.erase(ws_.drop);
  return any;
}

int MapCandidateDetector::greedyPass(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
                                     std::vector<PersonCandidate>& out) {
  const cv::Mat& occ = likelihood_.occupancy();  // O as the likelihood used it
  const int cols = occ.cols;
  const int r = likelihood_.windowCells(maps.grid.cell) / 2;
  maps.likelihood.copyTo(ws_.l);
  const auto& heads = heads_.heads();
  if (ws_.head_owner.capacity() < heads.capacity()) ws_.head_owner.reserve(heads.capacity());
  ws_.head_owner.assign(heads.size(), kNone);
  regions_.cell_label.create(occ.rows, cols, CV_16SC1);
  fillMat(regions_.cell_label, static_cast<short>(kNone));
  paintOwners(r + options_.head_peak_radius / maps.grid.cell);
  orderCells();
  auto& top_cell = regions_.top_cell;
  if (top_cell.capacity() < static_cast<size_t>(options_.max_candidates))
    top_cell.reserve(static_cast<size_t>(options_.max_candidates));
  int n = 0;
  for (size_t next = 0; next < ws_.order.size() && n < options_.max_candidates; ++next) {
    const int idx = ws_.order[next];
    float& l = ws_.l.ptr<float>()[idx];
    if (l == kSuppressed) continue;
    const cv::Point c(idx % cols, idx / cols);
    // c* belongs to the person of the head that owns it; a person handled already is done.
    const int anchor = owner(c.y, c.x);
    if (anchor != kNone && ws_.head_owner[anchor] != kNone) {
      l = kSuppressed;
      continue;
    }
    const Region g = grow(c, anchor, r, occ, likelihood_.height());
    const double lv = likelihood_.likelihood(g.occupancy, g.height);
    suppress(c, anchor, r);
    suppress(g.centre, anchor, r);
    l = kSuppressed;  // always progress
    const bool accepted = g.sum_o > 0 && lv >= options_.theta_min;
    if (anchor != kNone) ws_.head_owner[anchor] = accepted ? n : kRejected;
    if (!accepted) continue;  // its own cells are not a person
    label(g.centre, anchor, r, n);
    // Candidates dropped on an earlier frame come back with their colour bins' buffers.
    if (static_cast<int>(out.size()) <= n)
      resizeReusing(out, static_cast<size_t>(n) + 1, ws_.spare);
    if (static_cast<int>(top_cell.size()) <= n) top_cell.emplace_back();
    // The head is measured around its head peak (a solid maximum), else around HR's cell.
    top_cell[static_cast<size_t>(n)] = anchor != kNone ? heads[anchor] : g.top;
    fill(out[static_cast<size_t>(n)], g, lv, maps.grid, camera_xy);
    ++n;
  }
  return n;
}

void MapCandidateDetector::detect(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
                                  std::vector<PersonCandidate>& out) {
  likelihood_.compute(maps);
  regions_.cell = maps.grid.cell;
  if (options_.separate_heads)
    heads_.find(likelihood_.height(), maps.occupancy, maps.grid.cell, options_);
  else
    heads_.clear();
  int n = greedyPass(maps, camera_xy, out);
  if (options_.rejoin_failed_splits && dropFailedSplits(maps.grid.cell))
    n = greedyPass(maps, camera_xy, out);
  if (ws_.spare.capacity() < static_cast<size_t>(options_.max_candidates))
    ws_.spare.reserve(static_cast<size_t>(options_.max_candidates));
  resizeReusing(out, static_cast<size_t>(n), ws_.spare);
}

}  // namespace heed::core
