// heed-eval calibrate SCENARIO… : fits the likelihood's μo, σo (core/README.md §4) and the face
// attention area A_f (core/README.md §8) from the simulator's ground truth — the papers tuned them
// by hand — and prints them with the option fields they go into.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/eval/experiments/experiments.h"
#include "core/attention/skin_model.h"
#include "core/candidates/candidate_detector.h"
#include "core/maps/likelihood_map.h"
#include "core/maps/region_ops.h"

namespace {

using namespace heed::app::eval;
using heed::app::formatNumber;
using heed::app::Json;
using heed::app::mean;
using heed::app::median;
using heed::app::stddev;
namespace sim = heed::robot::sim;
namespace core = heed::core;

constexpr double kGate = 0.5;
constexpr double kNearRadius = 0.2;  // m, OR is taken as its maximum this close to the true centre
constexpr double kClear = 0.8;       // m, a non-person region is this far from every person

struct StoredFrame {
  core::PlanViewMaps maps;  // occupancy, height and visible_low (owned copies)
  Eigen::Vector2d camera_xy{0, 0};
  std::vector<Eigen::Vector2d> counted, others;  // true positions (base_link)
};

struct Samples {
  std::vector<double> or_person, hr_person, or_clear, hr_clear, face_area;
  std::vector<StoredFrame> frames;
  std::map<double, std::vector<double>> or_by_distance;  // swept distance d → OR at the person
  long runs = 0, processed = 0;
  std::vector<std::string> errors;
  void add(Samples&& o) {
    auto cat = [](std::vector<double>& a, const std::vector<double>& b) {
      a.insert(a.end(), b.begin(), b.end());
    };
    cat(or_person, o.or_person);
    cat(hr_person, o.hr_person);
    cat(or_clear, o.or_clear);
    cat(hr_clear, o.hr_clear);
    cat(face_area, o.face_area);
    for (auto& f : o.frames) frames.push_back(std::move(f));
    for (auto& [d, v] : o.or_by_distance) cat(or_by_distance[d], v);
    runs += o.runs;
    processed += o.processed;
    errors.insert(errors.end(), o.errors.begin(), o.errors.end());
  }
};

double quantile(const std::vector<double>& v, double q) {
  return heed::app::percentile(v, 100 * q);
}

// core/README.md §8 skin count with the pipeline's own skin model: built from the verified face,
// counted over the head ROI (FaceAttention's options: dark/bright limits, τ).
int skinPixels(const cv::Mat& bgr, const cv::Rect& face, const cv::Rect& roi,
               const core::FaceAttentionOptions& o) {
  const cv::Rect img(0, 0, bgr.cols, bgr.rows);
  const cv::Rect f = face & img, r = roi & img;
  if (f.area() < 16 || r.empty()) return -1;
  auto model = core::SkinModel::fromFace(bgr(f), o.skinOptions());
  if (!model) return -1;
  return model->countSkin(bgr(r), o.tau);
}

// The strongest OR (and its HR) within `rad` cells of (row, col): the person's region.
std::pair<double, double> strongestNear(const cv::Mat& or_map, const cv::Mat& hr_map, int row,
                                        int col, int rad) {
  double best = 0, best_h = 0;
  for (int r = std::max(0, row - rad); r <= std::min(or_map.rows - 1, row + rad); ++r)
    for (int c = std::max(0, col - rad); c <= std::min(or_map.cols - 1, col + rad); ++c) {
      if ((r - row) * (r - row) + (c - col) * (c - col) > rad * rad) continue;
      if (or_map.at<float>(r, c) > best) {
        best = or_map.at<float>(r, c);
        best_h = hr_map.at<float>(r, c);
      }
    }
  return {best, best_h};
}

// The strongest region away from everyone (OR, HR).
std::pair<double, double> strongestClear(const cv::Mat& or_map, const cv::Mat& hr_map,
                                         const core::PlanViewGeometry& g,
                                         const std::vector<Eigen::Vector2d>& present) {
  double clear_or = 0, clear_hr = 0;
  for (int r = 0; r < or_map.rows; ++r)
    for (int c = 0; c < or_map.cols; ++c) {
      const float v = or_map.at<float>(r, c);
      if (v <= clear_or) continue;
      const Eigen::Vector2d pos = g.cellCentre(r, c);
      bool near = false;
      for (const auto& p : present) near |= (p - pos).norm() < kClear;
      if (near) continue;
      clear_or = v;
      clear_hr = hr_map.at<float>(r, c);
    }
  return {clear_or, clear_hr};
}

// Attention area: a frontal face verified on this person, nearer than the attention's build
// distance.
void sampleFaceArea(const FrameContext& f, const sim::PersonTruth& p, const sim::PersonView& v,
                    const core::PerceptionOptions& opts, Samples& out) {
  if (!v.face_visible || !p.looking_at_robot ||
      v.camera_distance >= opts.attention.build_max_distance || f.frame.image().type() != CV_8UC3)
    return;
  for (const auto& c : f.result.candidates) {
    if (!c.face || (c.base - p.pos_base).norm() > kGate) continue;
    const int skin = skinPixels(f.frame.image(), c.face_rect, c.head_roi, opts.attention);
    const auto& kk = f.frame.intrinsics();
    if (skin > 0)
      out.face_area.push_back(skin * v.camera_distance * v.camera_distance / (kk.fx * kk.fy));
    break;
  }
}

// One processed frame: the regions at the people, the strongest clear region, face areas,
// and the maps kept for the F1 grid. OR is the region sum the likelihood itself uses (the
// visibility-corrected occupancy when the options correct it), so μo is fitted on it.
struct FrameSampler {
  const core::PerceptionOptions& opts;
  double d_param;
  Samples& out;
  std::optional<core::LikelihoodMap> likelihood;
  cv::Mat or_map, hr_map;

  void operator()(const FrameContext& f) {
    ++out.processed;
    const auto& maps = f.result.maps;
    if (!likelihood) {
      auto lm = core::LikelihoodMap::create(opts.candidates.likelihood);
      if (!lm) return out.errors.push_back(lm.message());
      likelihood = std::move(*lm);
    }
    core::PlanViewMaps view;  // the frame's maps, with a likelihood of our own
    view.grid = maps.grid;
    view.h_min = maps.h_min;
    view.occupancy = maps.occupancy;
    view.height = maps.height;
    view.visible_low = maps.visible_low;
    likelihood->compute(view);
    or_map = likelihood->regionOccupancy();
    hr_map = likelihood->regionHeight();
    const auto& g = maps.grid;
    const int rad = std::max(1, static_cast<int>(std::round(kNearRadius / g.cell)));
    StoredFrame sf;
    std::vector<Eigen::Vector2d> present;
    for (size_t i = 0; i < f.truth.world.people.size(); ++i) {
      const auto& p = f.truth.world.people[i];
      if (!p.present) continue;
      present.push_back(p.pos_base);
      const auto& v = f.truth.views[i];
      int row = 0, col = 0;
      const bool counted = v.in_view && v.visible_fraction >= 0.5 && g.toCell(p.pos_base, row, col);
      (counted ? sf.counted : sf.others).push_back(p.pos_base);
      if (!counted) continue;
      const auto [best, best_h] = strongestNear(or_map, hr_map, row, col, rad);
      out.or_person.push_back(best);
      out.hr_person.push_back(best_h);
      if (std::isfinite(d_param)) out.or_by_distance[d_param].push_back(best);
      sampleFaceArea(f, p, v, opts, out);
    }
    const auto [clear_or, clear_hr] = strongestClear(or_map, hr_map, g, present);
    out.or_clear.push_back(clear_or);
    out.hr_clear.push_back(clear_hr);
    sf.maps.grid = g;
    sf.maps.occupancy = maps.occupancy.clone();
    sf.maps.height = maps.height.clone();
    sf.maps.visible_low = maps.visible_low.clone();
    sf.maps.h_min = maps.h_min;
    sf.camera_xy = heed::core::cameraToBase(opts.mount, f.frame.ptu).translation().head<2>();
    out.frames.push_back(std::move(sf));
  }
};

Samples sampleRun(const std::string& path, const sim::Scenario& sc,
                  const sim::ScenarioParams& params, const RunSettings& settings, int stride) {
  Samples out;
  const core::PerceptionOptions opts = perceptionOptionsFor(sc, settings);
  auto sampler = std::make_shared<FrameSampler>(
      FrameSampler{opts, paramNumber(params, "d"), out, std::nullopt, {}, {}});
  RunHooks hooks = ptuHooks(ptuPolicyFor(sc, settings), sc, settings);
  hooks.after = [sampler](const FrameContext& f) {
    (*sampler)(f);
    return true;
  };
  auto r = simulateRun(path, params, settings, hooks, stride, 3.0, nullptr, &opts);
  if (!r)
    out.errors.push_back(r.message());
  else
    out.runs = 1;
  return out;
}

struct F1 {
  double mu = 0, sigma = 0, f1 = 0, precision = 0, recall = 0, margin = -1;
};

F1 scoreDetector(const std::vector<StoredFrame>& frames, core::CandidateOptions o, double mu,
                 double sigma) {
  o.likelihood.mu_o = mu;
  o.likelihood.sigma_o = sigma;
  F1 s{mu, sigma};
  auto det = core::CandidateDetector::create(o);
  if (!det) return s;
  long tp = 0, fp = 0, fn = 0;
  std::vector<core::PersonCandidate> cands;
  for (const auto& f : frames) {
    core::PlanViewMaps m;
    m.grid = f.maps.grid;
    m.occupancy = f.maps.occupancy;
    m.height = f.maps.height;
    m.visible_low = f.maps.visible_low;
    m.h_min = f.maps.h_min;
    det->detect(m, f.camera_xy, cands);
    std::vector<char> used(cands.size(), 0);
    for (const auto& p : f.counted) {
      int best = -1;
      double bd = kGate;
      for (size_t i = 0; i < cands.size(); ++i)
        if (!used[i] && (cands[i].base - p).norm() <= bd) {
          bd = (cands[i].base - p).norm();
          best = static_cast<int>(i);
        }
      if (best >= 0) {
        used[best] = 1;
        ++tp;
      } else {
        ++fn;
      }
    }
    for (size_t i = 0; i < cands.size(); ++i) {
      if (used[i]) continue;
      bool near_other = false;
      for (const auto& p : f.others) near_other |= (cands[i].base - p).norm() <= kGate;
      for (const auto& p : f.counted)
        near_other |= (cands[i].base - p).norm() <= kGate;  // duplicate
      fp += !near_other;
    }
  }
  s.precision = tp + fp ? double(tp) / (tp + fp) : NAN;
  s.recall = tp + fn ? double(tp) / (tp + fn) : NAN;
  s.f1 = tp ? 2.0 * tp / (2.0 * tp + fp + fn) : 0;
  return s;
}

double likelihood(double or_v, double hr, const core::LikelihoodOptions& l) {
  const double a = (or_v - l.mu_o) / l.sigma_o, b = (hr - l.mu_h) / l.sigma_h;
  return std::exp(-0.5 * (a * a + b * b));
}

struct CalibrateCommand {
  RunSettings settings;
  std::vector<std::string> names;
  bool json = false;
  int stride = 3, max_frames = 240;
};

using LoadedScenarios = std::vector<std::pair<std::string, sim::Scenario>>;

// Every run of every scenario, in parallel, merged.
Samples collectSamples(const LoadedScenarios& loaded, const RunSettings& settings, int stride) {
  std::vector<std::function<void()>> tasks;
  std::vector<Samples> parts;
  size_t total_runs = 0;
  for (const auto& [path, sc] : loaded) total_runs += plannedRuns(sc, settings).size();
  parts.resize(total_runs);
  size_t slot = 0;
  for (const auto& [path, sc] : loaded)
    for (const auto& params : plannedRuns(sc, settings)) {
      const size_t s = slot++;
      tasks.push_back([&, s, params, p = &path, scp = &sc] {
        parts[s] = sampleRun(*p, *scp, params, settings, stride);
      });
    }
  const auto thrown = runParallel(settings.jobs, tasks);
  Samples all;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!thrown[i].empty()) all.errors.push_back(thrown[i]);
    all.add(std::move(parts[i]));
  }
  return all;
}

// Keeps at most max_frames frames for the grid, evenly spread.
void keepEvenly(std::vector<StoredFrame>& frames, int max_frames) {
  if (static_cast<int>(frames.size()) <= max_frames) return;
  std::vector<StoredFrame> kept;
  const double step = double(frames.size()) / max_frames;
  for (int i = 0; i < max_frames; ++i)
    kept.push_back(std::move(frames[static_cast<size_t>(i * step)]));
  frames = std::move(kept);
}

struct Fit {
  double mu_m = 0, sigma_m = 0;  // moments of OR at the people
  F1 current, moments, best;
  double face_area_median = 0;
};

std::vector<F1> searchGrid(const Samples& all, const core::CandidateOptions& o,
                           const std::vector<std::pair<double, double>>& grid, int jobs) {
  std::vector<F1> scores(grid.size());
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < grid.size(); ++i)
    tasks.push_back(
        [&, i] { scores[i] = scoreDetector(all.frames, o, grid[i].first, grid[i].second); });
  runParallel(jobs, tasks);
  return scores;
}

// Coarse grid, then a finer one around its best.
std::vector<F1> gridScores(const Samples& all, const core::CandidateOptions& o, int jobs) {
  std::vector<std::pair<double, double>> coarse;
  for (double mu = 0.15; mu <= 0.751; mu += 0.1)
    for (double sg = 0.08; sg <= 0.401; sg += 0.08) coarse.emplace_back(mu, sg);
  std::vector<F1> scores = searchGrid(all, o, coarse, jobs);
  const F1 coarse_best = *std::max_element(scores.begin(), scores.end(),
                                           [](const F1& a, const F1& b) { return a.f1 < b.f1; });
  std::vector<std::pair<double, double>> fine;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      const double mu = coarse_best.mu + 0.025 * i, sg = coarse_best.sigma + 0.02 * j;
      if (mu > 0.02 && sg > 0.02 && (i || j)) fine.emplace_back(mu, sg);
    }
  for (const F1& f : searchGrid(all, o, fine, jobs)) scores.push_back(f);
  return scores;
}

// Best F1; among (near-)ties the largest margin between the 5th percentile of L at people
// and the 95th percentile of the strongest clear region's L.
F1 bestByMargin(std::vector<F1> scores, const Samples& all,
                const core::LikelihoodOptions& defaults) {
  double best_f1 = 0;
  for (const auto& s : scores) best_f1 = std::max(best_f1, s.f1);
  F1 best;
  for (auto& s : scores) {
    if (s.f1 < best_f1 - 0.002) continue;
    core::LikelihoodOptions l = defaults;
    l.mu_o = s.mu;
    l.sigma_o = s.sigma;
    std::vector<double> lp, lc;
    for (size_t i = 0; i < all.or_person.size(); ++i)
      lp.push_back(likelihood(all.or_person[i], all.hr_person[i], l));
    for (size_t i = 0; i < all.or_clear.size(); ++i)
      lc.push_back(likelihood(all.or_clear[i], all.hr_clear[i], l));
    s.margin = quantile(lp, 0.05) - quantile(lc, 0.95);
    if (s.margin > best.margin) best = s;
  }
  return best;
}

Fit fitLikelihood(const Samples& all, const core::PerceptionOptions& defaults, int jobs) {
  Fit fit;
  const auto& c = defaults.candidates;
  fit.mu_m = mean(all.or_person);
  fit.sigma_m = stddev(all.or_person);
  const std::vector<F1> scores = gridScores(all, c, jobs);
  fit.current = scoreDetector(all.frames, c, c.likelihood.mu_o, c.likelihood.sigma_o);
  fit.moments = scoreDetector(all.frames, c, fit.mu_m, std::max(0.02, fit.sigma_m));
  fit.best = bestByMargin(scores, all, c.likelihood);
  fit.face_area_median = median(all.face_area);
  return fit;
}

Json calibrationJson(const Samples& all, const Fit& fit, double secs) {
  auto f1 = [](const F1& s) { return Json{{"mu_o", s.mu}, {"sigma_o", s.sigma}, {"f1", s.f1}}; };
  Json best = f1(fit.best);
  best["precision"] = fit.best.precision;
  best["recall"] = fit.best.recall;
  return {{"runs", all.runs},
          {"frames", all.processed},
          {"person_frames", all.or_person.size()},
          {"grid_frames", all.frames.size()},
          {"wall_seconds", secs},
          {"or_person",
           {{"mean", fit.mu_m},
            {"std", fit.sigma_m},
            {"p5", quantile(all.or_person, 0.05)},
            {"p50", quantile(all.or_person, 0.5)},
            {"p95", quantile(all.or_person, 0.95)}}},
          {"hr_person", {{"mean", mean(all.hr_person)}, {"std", stddev(all.hr_person)}}},
          {"or_clear",
           {{"p50", quantile(all.or_clear, 0.5)},
            {"p95", quantile(all.or_clear, 0.95)},
            {"p99", quantile(all.or_clear, 0.99)}}},
          {"moments", {{"mu_o", fit.mu_m}, {"sigma_o", fit.sigma_m}, {"f1", fit.moments.f1}}},
          {"f1_fit", std::move(best)},
          {"current", f1(fit.current)},
          {"face_area",
           {{"samples", all.face_area.size()},
            {"median", fit.face_area_median},
            {"p25", quantile(all.face_area, 0.25)},
            {"p75", quantile(all.face_area, 0.75)}}},
          {"errors", all.errors}};
}

void printLikelihoodFit(std::ostream& o, const Samples& all, const Fit& fit,
                        const core::PerceptionOptions& defaults) {
  o << "likelihood (core/README.md §4), OR = occupancy of the "
    << formatNumber(defaults.candidates.likelihood.zeta_r, 1) << " m region (m²):\n";
  o << "  at the true person positions: mean " << formatNumber(fit.mu_m, 3) << ", std "
    << formatNumber(fit.sigma_m, 3) << ", p5 " << formatNumber(quantile(all.or_person, 0.05), 3)
    << ", median " << formatNumber(quantile(all.or_person, 0.5), 3) << ", p95 "
    << formatNumber(quantile(all.or_person, 0.95), 3) << "; HR mean "
    << formatNumber(mean(all.hr_person), 2) << " m, std " << formatNumber(stddev(all.hr_person), 2)
    << " m\n";
  o << "  strongest region >= " << formatNumber(kClear, 1) << " m from everyone, per frame: median "
    << formatNumber(quantile(all.or_clear, 0.5), 3) << ", p95 "
    << formatNumber(quantile(all.or_clear, 0.95), 3) << ", p99 "
    << formatNumber(quantile(all.or_clear, 0.99), 3) << "\n";
  if (all.or_by_distance.size() > 1) {
    o << "  by distance d:";
    for (const auto& [d, v] : all.or_by_distance)
      o << "  " << formatNumber(d, 1) << " m: " << formatNumber(quantile(v, 0.05), 2) << "/"
        << formatNumber(quantile(v, 0.5), 2) << "/" << formatNumber(quantile(v, 0.95), 2);
    o << "  (p5/median/p95)\n";
  }
  o << "  candidate detection F1 (CandidateDetector, θ_min "
    << formatNumber(defaults.candidates.theta_min, 2) << ", " << all.frames.size()
    << " frames, 0.5 m gate):\n";
  auto line = [&](const std::string& what, const F1& s) {
    o << "    " << what << "μo " << formatNumber(s.mu, 3) << "  σo " << formatNumber(s.sigma, 3)
      << "  F1 " << formatNumber(s.f1, 3) << "  precision " << formatNumber(s.precision, 3)
      << "  recall " << formatNumber(s.recall, 3) << "\n";
  };
  line("current defaults    ", fit.current);
  line("moment fit          ", fit.moments);
  line("best F1 (grid search) ", fit.best);
  o << "  → put into PerceptionOptions::candidates.likelihood (core/maps/likelihood_options.h):\n"
    << "      mu_o = " << formatNumber(fit.best.mu, 2)
    << ";  sigma_o = " << formatNumber(fit.best.sigma, 2) << ";\n"
    << "    try it first: heed-eval run SCENARIO --mu-o " << formatNumber(fit.best.mu, 2)
    << " --sigma-o " << formatNumber(fit.best.sigma, 2) << "\n\n";
}

void printFaceArea(std::ostream& o, const Samples& all, const Fit& fit,
                   const core::PerceptionOptions& defaults) {
  o << "face attention area A_f (core/README.md §8: A_img = A_f · fx·fy / Z²), from "
    << all.face_area.size() << " verified frontal faces nearer than "
    << formatNumber(defaults.attention.build_max_distance, 1) << " m:\n";
  o << "  N_skin · Z² / (fx·fy): median " << formatNumber(fit.face_area_median, 4) << " m², p25 "
    << formatNumber(quantile(all.face_area, 0.25), 4) << ", p75 "
    << formatNumber(quantile(all.face_area, 0.75), 4) << " (current "
    << formatNumber(defaults.attention.face_area, 3) << ", the papers' guess 0.025)\n";
  o << "  N_skin by the pipeline's SkinModel from the verified face, counted over the head ROI (τ "
    << formatNumber(defaults.attention.tau, 2) << "); Z = true depth of the head\n"
    << "  → put into PerceptionOptions::attention.face_area (core/attention/face_attention.h): "
       "face_area = "
    << formatNumber(fit.face_area_median, 3) << ";\n";
}

int fail(const std::string& m) {
  std::cerr << "heed-eval calibrate: " << m << "\n";
  return 2;
}

int calibrateCommand(CalibrateCommand& c) {
  if (c.names.empty()) return fail("no scenario given (see --help)");
  auto loaded = loadScenarios(c.names, c.settings.set);
  if (!loaded) return fail(loaded.message());
  if (c.settings.jobs > 1) cv::setNumThreads(1);
  const auto t0 = std::chrono::steady_clock::now();
  Samples all = collectSamples(*loaded, c.settings, c.stride);
  if (all.or_person.empty())
    return fail("no person was ever in view" +
                (all.errors.empty() ? std::string() : ": " + all.errors.front()));
  keepEvenly(all.frames, c.max_frames);
  const core::PerceptionOptions defaults =
      perceptionOptionsFor(loaded->front().second, RunSettings{});
  const Fit fit = fitLikelihood(all, defaults, c.settings.jobs);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (c.json) {
    heed::app::printJson(std::cout, calibrationJson(all, fit, secs), 6);
  } else {
    std::cout << "calibration from " << all.runs << " runs, " << all.processed << " frames (every "
              << c.stride << " camera periods), " << all.or_person.size()
              << " person-frames in view; " << formatNumber(secs, 1) << " s\n\n";
    printLikelihoodFit(std::cout, all, fit, defaults);
    printFaceArea(std::cout, all, fit, defaults);
    for (const auto& e : all.errors) std::cout << "  failed run: " << e << "\n";
  }
  return all.errors.empty() ? 0 : 1;
}

heed::app::CommandAction defineCalibrate(CLI::App& cmd) {
  auto c = std::make_shared<CalibrateCommand>();
  cmd.add_option("scenario", c->names, "a .scn file or the name of a shipped scenario");
  addSharedRunOptions(cmd, c->settings, c->json);
  cmd.add_option("--stride", c->stride, "camera periods between sampled frames")
      ->check(CLI::Range(1, 100));
  cmd.add_option("--max-frames", c->max_frames, "frames kept for the F1 grid")
      ->check(CLI::Range(1, 1000000));
  cmd.footer(
      "Runs the scenarios (PTU as `heed-eval run` drives it) and fits from ground truth:\n"
      "- μo, σo: OR (m²) of the region at the true person positions (mean / standard deviation),\n"
      "  and the pair that maximises candidate detection F1 (real CandidateDetector, θ_min of the\n"
      "  options, 0.5 m gate) over a grid;\n"
      "- A_f: N_skin · Z² / (fx · fy) at verified frontal faces (core/README.md §8), N_skin "
      "counted with\n"
      "  the pipeline's SkinModel.");
  return [c] { return calibrateCommand(*c); };
}

}  // namespace

HEED_COMMAND("calibrate",
             "fit the likelihood's μo, σo and the attention area A_f from simulated ground truth",
             defineCalibrate);
