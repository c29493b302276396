#include "app/eval/experiments/distance_runs.h"

#include <cmath>
#include <fstream>
#include <mutex>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/eval/experiments/experiments.h"

namespace heed::app::eval {

void DistanceTally::add(const DistanceTally& o) {
  frames += o.frames;
  success += o.success;
  candidate += o.candidate;
  excluded += o.excluded;
  false_candidates += o.false_candidates;
  processed += o.processed;
  errors.insert(errors.end(), o.errors.begin(), o.errors.end());
  face_px_sum += o.face_px_sum;
  ms_sum += o.ms_sum;
}

long countFalseCandidates(const core::PerceptionResult& r, const robot::sim::FrameTruth& t) {
  long n = 0;
  for (const auto& c : r.candidates) {
    bool near = false;
    for (const auto& p : t.world.people)
      if (p.present && (c.base - p.pos_base).norm() <= kCandidateGate) near = true;
    n += !near;
  }
  return n;
}

namespace {
// The likelihood map's best cell within the candidate gate of the truth, with the occupancy
// and height there: why no candidate came (L under θ_min, or no occupancy at all).
void logLikelihoodNearTruth(std::ostream& log, const core::PlanViewMaps& maps,
                            const Eigen::Vector2d& truth) {
  if (maps.likelihood.empty()) return;
  const int reach = static_cast<int>(std::ceil(kCandidateGate / maps.grid.cell));
  int row = 0, col = 0;
  if (!maps.grid.toCell(truth, row, col)) return;
  float best = -1, occ_sum = 0;
  int best_r = row, best_c = col;
  for (int r = std::max(0, row - reach); r <= std::min(maps.likelihood.rows - 1, row + reach); ++r)
    for (int c = std::max(0, col - reach); c <= std::min(maps.likelihood.cols - 1, col + reach);
         ++c) {
      if ((maps.grid.cellCentre(r, c) - truth).norm() > kCandidateGate) continue;
      occ_sum += maps.occupancy.ptr<float>(r)[c];
      if (maps.likelihood.ptr<float>(r)[c] > best) {
        best = maps.likelihood.ptr<float>(r)[c];
        best_r = r;
        best_c = c;
      }
    }
  log << "near truth: best L " << best << " at " << maps.grid.cellCentre(best_r, best_c).transpose()
      << " H " << maps.height.ptr<float>(best_r)[best_c] << " raw O within gate " << occ_sum
      << "\n";
}

// --dump DIR: the left image of a missed frame with the candidates (green), head ROIs and
// rectangles and the truth (red, face magenta), and a line of numbers per candidate.
void dumpMissedFrame(const std::string& dir, const std::string& scenario,
                     const robot::sim::ScenarioParams& params, const FrameContext& f,
                     const robot::sim::PersonTruth& p, const robot::sim::PersonView& view) {
  std::string tag = scenario;
  for (const auto& [pk, pv] : params) tag += "_" + pk + pv;
  tag += "_f" + std::to_string(f.index);
  cv::Mat img = f.frame.image().clone();
  for (const auto& c : f.result.candidates) {
    cv::rectangle(img, c.bbox, {0, 255, 0});
    if (!c.head_roi.empty()) cv::rectangle(img, c.head_roi, {255, 255, 0});
    if (!c.head_rect.empty()) cv::rectangle(img, c.head_rect, {0, 160, 255});
  }
  cv::rectangle(img, view.bbox, {0, 0, 255});
  if (!view.face_box.empty()) cv::rectangle(img, view.face_box, {255, 0, 255});
  cv::imwrite(dir + "/" + tag + ".png", img);
  std::ofstream log(dir + "/" + tag + ".txt");
  log << "truth pos " << p.pos_base.transpose() << " height " << p.height << " d " << p.distance
      << " visible " << view.visible_fraction << " face_px " << view.face_size_px << " ptu "
      << f.frame.ptu.pan << " " << f.frame.ptu.tilt << "\n";
  logLikelihoodNearTruth(log, f.result.maps, p.pos_base.head<2>());
  for (const auto& c : f.result.candidates)
    log << "cand " << c.base.transpose() << " OR " << c.occupancy_region << " HR "
        << c.height_region << " L " << c.likelihood << " head_sized " << c.head_sized << " head_w "
        << c.head_width << " face " << c.face << "\n";
}

}  // namespace

DistanceSweepResult runDistanceSweep(const std::string& path, const robot::sim::Scenario& sc,
                                     const RunSettings& settings, const PersonScorer& scorer,
                                     int stride) {
  const auto runs = plannedRuns(sc, settings);
  struct RunSlot {
    DistanceTally tally;
    double d = 0;
    std::string subject;
    std::string error;
    long frames = 0;
  };
  std::vector<RunSlot> slots(runs.size());
  std::vector<std::function<void()>> tasks;
  std::mutex log_mutex;
  for (size_t i = 0; i < runs.size(); ++i) {
    tasks.push_back([&, i] {
      RunSlot& slot = slots[i];
      const auto& params = runs[i];
      slot.d = paramNumber(params, "d");
      if (!std::isfinite(slot.d)) slot.d = paramNumber(sc.params, "d");
      slot.subject = paramText(params, "subject");
      int dumped = 0;
      RunHooks hooks = ptuHooks(ptuPolicyFor(sc, settings), sc, settings);
      hooks.after = [&](const FrameContext& f) {
        slot.tally.processed++;
        slot.tally.ms_sum += f.process_cpu_ms;
        slot.tally.false_candidates += countFalseCandidates(f.result, f.truth);
        for (size_t k = 0; k < f.truth.world.people.size() && k < f.truth.views.size(); ++k) {
          const auto& p = f.truth.world.people[k];
          if (!p.present) continue;
          const PersonFrameScore s = scorer(f, p, f.truth.views[k]);
          if (!s.counted) {
            slot.tally.excluded++;
            continue;
          }
          slot.tally.frames++;
          slot.tally.success += s.success;
          if (!s.success && !settings.dump_dir.empty() && dumped < 10) {
            ++dumped;
            dumpMissedFrame(settings.dump_dir, sc.name, params, f, p, f.truth.views[k]);
          }
          slot.tally.candidate += s.candidate;
          if (s.error >= 0) slot.tally.errors.push_back(s.error);
          slot.tally.face_px_sum += s.face_px;
        }
        return true;
      };
      auto out = simulateRun(path, params, settings, hooks, stride);
      if (!out) {
        slot.error = out.message();
        return;
      }
      slot.frames = out->frames;
      if (settings.verbose) {
        std::lock_guard lock(log_mutex);
        std::fprintf(stderr, "  %s d=%s subject=%s: %ld frames, %ld/%ld\n", sc.name.c_str(),
                     paramText(params, "d").c_str(), slot.subject.c_str(), out->frames,
                     slot.tally.success, slot.tally.frames);
      }
    });
  }
  const auto thrown = runParallel(settings.jobs, tasks);
  DistanceSweepResult r;
  for (size_t i = 0; i < slots.size(); ++i) {
    std::string err = !thrown[i].empty() ? thrown[i] : slots[i].error;
    if (!err.empty()) {
      std::string where;
      for (const auto& [k, v] : runs[i]) where += (where.empty() ? "" : " ") + k + "=" + v;
      r.errors.push_back("run " + where + ": " + err);
      continue;
    }
    r.runs++;
    r.frames += slots[i].frames;
    r.by_distance[slots[i].d].add(slots[i].tally);
    r.by_subject[slots[i].subject][slots[i].d].add(slots[i].tally);
  }
  return r;
}

void finishDistanceReport(ExperimentReport& rep, const DistanceSweepResult& res,
                          const std::string& what, double wall_seconds) {
  ReportTable s;
  s.name = "by_subject";
  s.title = what + " % by subject and distance";
  s.columns = {"subject"};
  for (const auto& [d, tally] : res.by_distance) s.columns.push_back(formatNumber(d, 1) + " m");
  for (const auto& [subject, by_d] : res.by_subject) {
    std::vector<Cell> row{Cell::str(subject.empty() ? "-" : subject)};
    for (const auto& [d, unused] : res.by_distance) {
      auto it = by_d.find(d);
      row.push_back(Cell::num(it != by_d.end() && it->second.frames
                                  ? 100.0 * it->second.success / it->second.frames
                                  : std::nan(""),
                              1));
    }
    s.rows.push_back(std::move(row));
  }
  rep.tables.push_back(std::move(s));
  if (!res.errors.empty()) {
    rep.status = res.runs ? "ok" : "error";
    rep.message =
        res.errors.front() +
        (res.errors.size() > 1 ? " (+" + std::to_string(res.errors.size() - 1) + " more)" : "");
    rep.tables.front().notes.push_back("failed runs: " + rep.message);
  }
  rep.wall_seconds = wall_seconds;
}

}  // namespace heed::app::eval
