// `heed-bench perception` as text: one table per sweep beside the papers' figures, the goals
// and what still allocates.
#include <algorithm>
#include <filesystem>
#include <ostream>

#include "app/bench/perception_report.h"
#include "app/common/host_info.h"
#include "app/common/report_table.h"
#include "app/common/statistics.h"

namespace heed::app::bench {
namespace {

using app::formatNumber;
using app::ReportTable;

std::string med(const std::vector<double>& v) { return formatNumber(app::median(v), 3); }
std::string p95(const std::vector<double>& v) { return formatNumber(app::percentile(v, 95), 3); }
double maxOf(const std::vector<double>& v) { return app::summarize(v).max; }

void printHeader(std::ostream& os, const PerceptionReport& r) {
  os << "heed-bench perception: one core (cv::setNumThreads(1)), " << r.options.frames
     << " frames per run after " << kWarmupFrames << " warm-up frames; median / p95 in ms.\n"
     << "Synthetic scene: ray-cast people (legs, torso, head"
     << (r.face_photo.empty() ? "" : " with a face photo")
     << ") walking 1.8-5.2 m away on a textured "
     << "floor between textured walls; SGBM 64 disparities, cell 0.03 m, zeta_R 0.6 m.\n";
  const double load = std::max(r.load_start, app::loadAverage());
  os << "Load average " << formatNumber(load, 1) << " on " << app::onlineCpus() << " CPUs";
  if (load > app::onlineCpus() - 0.5)
    os << ": the machine is busy, so wall times include waiting for a core; thread CPU "
          "times are given beside them";
  os << ".\n\n";
}

void addStageRows(ReportTable& t, const Samples& r320, const Samples& r640) {
  using CpuField = std::vector<double> Samples::Cpu::*;
  using Field = std::vector<double> Samples::*;
  auto row = [&](const char* name, Field member, CpuField cpu, const std::string& paper) {
    t.addRow({name, med(r320.*member), p95(r320.*member), cpu ? med(r320.cpu.*cpu) : "",
              med(r640.*member), p95(r640.*member), cpu ? med(r640.cpu.*cpu) : "", paper});
  };
  using C = Samples::Cpu;
  row("stereo (SGBM + depth)", &Samples::stereo, &C::stereo, "120");
  row("projection + maps", &Samples::projection, &C::projection, "");
  row("likelihood + candidates", &Samples::candidates, &C::candidates, "");
  row("face verification", &Samples::faces, &C::faces, "");
  row("tracking", &Samples::tracking, &C::tracking, "");
  row("face attention + fuzzy interest", &Samples::interest, &C::interest, "");
  t.addSeparator();
  row("everything but stereo", &Samples::non_stereo, &C::non_stereo, "100");
  row("everything but stereo and faces", &Samples::non_stereo_faces, &C::non_stereo_faces, "");
  row("total", &Samples::total, &C::total, "220");
  row("total, thread CPU time", &Samples::cpu_total, nullptr, "");
}

void addCountRows(ReportTable& t, const Samples& r320, const Samples& r640) {
  t.addRow({"rate (1 / median total, Hz)", formatNumber(1000.0 / app::median(r320.total), 1), "",
            "", formatNumber(1000.0 / app::median(r640.total), 1), "", "", "4"});
  auto allocRow = [&](const char* name, std::vector<double> Samples::*member) {
    auto cell = [&](const Samples& s) {
      return formatNumber(app::mean(s.*member), 1) + ", " + formatNumber(maxOf(s.*member), 0);
    };
    t.addRow({name, cell(r320), "", "", cell(r640), "", "", ""});
  };
  allocRow("allocations / frame, heed's code (mean, max)", &Samples::own_allocations);
  allocRow("allocations / frame, inside OpenCV", &Samples::opencv_allocations);
  allocRow("allocations / frame, all (mean, max)", &Samples::allocations);
  auto perFrame = [](const Samples& s) {
    return formatNumber(s.candidates_per_frame, 1) + " / " + formatNumber(s.faces_per_frame, 1);
  };
  t.addRow({"candidates / faces per frame", perFrame(r320), "", "", perFrame(r640), "", "", ""});
  auto found = [](const Samples& s) { return formatNumber(100 * s.detected_fraction, 1) + "%"; };
  t.addRow({"people found (candidate < 0.3 m)", found(r320), "", "", found(r640), "", "", ""});
}

void printStageAllocations(std::ostream& os, const StageCosts& costs) {
  const StageAllocations& all = costs.all;
  const StageAllocations& in_cv = costs.opencv;
  auto split = [](double a, double c) {
    const double own = a - c;
    return formatNumber(own, own > 0 && own < 0.1 ? 2 : 1) +
           (c > 0 ? " (+" + formatNumber(c, 1) + " in OpenCV)" : "");
  };
  os << "allocations per frame by stage (320x240, stages called one by one, the cascade on "
        "every head-sized candidate; heed's code, + inside OpenCV): stereo "
     << split(all.stereo, in_cv.stereo) << ", projection "
     << split(all.projection, in_cv.projection) << ", likelihood + candidates "
     << split(all.detect, in_cv.detect) << ", candidate bbox/colour "
     << split(all.describe, in_cv.describe) << ", faces " << split(all.faces, in_cv.faces)
     << ", tracking " << split(all.tracking, in_cv.tracking) << ", attention "
     << split(all.attention, in_cv.attention) << ", interest "
     << split(all.interest, in_cv.interest) << "\n";
  os << "allocations inside OpenCV are those of cv::StereoSGBM::compute (cost buffers, "
        "medianBlur copy) and cv::CascadeClassifier::detectMultiScale (pyramid, candidate "
        "lists), the calls core/README.md §2 and §5 mandate; they take no buffers from the "
        "caller.\n";
}

void printStages(std::ostream& os, const PerceptionReport& r) {
  ReportTable t({"stage (stereo, 3 people)", "320x240 med", "p95", "CPU", "640x480 med", "p95",
                 "CPU", "paper 320x240"},
                "Per stage (the pipeline's own timings: wall time, and CPU = its thread CPU time "
                "per stage, median; faces as the pipeline schedules them)");
  addStageRows(t, r.resolution[0].second, r.resolution[1].second);
  addCountRows(t, r.resolution[0].second, r.resolution[1].second);
  t.print(os);
  printStageAllocations(os, r.stage_allocs);
}

void printPeople(std::ostream& os, const PerceptionReport& r) {
  ReportTable t({"people (RGB-D 320x240)", "no face detection", "p95", "CPU", "with faces",
                 "faces stage", "candidates/frame", "found"},
                "Cost against people in view");
  for (std::size_t i = 0; i < r.people.size(); ++i) {
    const Samples& s = r.people_nofaces[i].second;
    const Samples& f = r.people[i].second;
    t.addRow({std::to_string(r.people[i].first), med(s.non_stereo), p95(s.non_stereo),
              med(s.cpu_total), med(f.non_stereo), med(f.faces),
              formatNumber(s.candidates_per_frame, 1),
              formatNumber(100 * s.detected_fraction, 1) + "%"});
  }
  t.addRow({"per extra person (1 -> 10)", formatNumber(extraPersonMs(r, false), 3), "",
            formatNumber(extraPersonMs(r, true), 3), "", "", "", ""});
  t.print(os);
}

void printCellsAndZetas(std::ostream& os, const PerceptionReport& r) {
  ReportTable cells({"cell (RGB-D 320x240, 3 people)", "map cells", "projection", "candidates",
                     "no stereo", "p95"},
                    "Cost against cell size (no face verification)");
  for (const auto& [c, s] : r.cells) {
    core::PlanViewGeometry g;
    g.cell = c;
    cells.addRow({formatNumber(c, 2) + " m", std::to_string(g.rows() * g.cols()), med(s.projection),
                  med(s.candidates), med(s.non_stereo), p95(s.non_stereo)});
  }
  cells.print(os);
  os << "\n";
  ReportTable zetas({"zeta_R (RGB-D 320x240, 3 people)", "window", "likelihood only", "p95", "CPU",
                     "candidates stage", "no stereo"},
                    "Cost against region size (no face verification)");
  for (const auto& z : r.zetas)
    zetas.addRow({formatNumber(z.zeta, 1) + " m", std::to_string(z.window) + " cells",
                  med(z.likelihood), p95(z.likelihood), med(z.likelihood_cpu),
                  med(z.run.candidates), med(z.run.non_stereo)});
  zetas.print(os);
}

void printRealFrames(std::ostream& os, const PerceptionReport& r) {
  if (r.options.data_dir.empty()) return;
  os << "\n";
  ReportTable t({"real frame", "frames", "stereo", "projection", "candidates", "faces", "tracking",
                 "interest", "total", "p95 total", "CPU total", "cands"},
                "Real frames (" + r.options.data_dir + ")");
  for (const auto& [name, s] : r.real)
    t.addRow({name, std::to_string(s.frames), med(s.stereo), med(s.projection), med(s.candidates),
              med(s.faces), med(s.tracking), med(s.interest), med(s.total), p95(s.total),
              med(s.cpu_total), formatNumber(s.candidates_per_frame, 1)});
  t.print(os);
  for (const auto& n : r.real_notes) os << "  skipped: " << n << "\n";
}

void printSimulator(std::ostream& os, const PerceptionReport& r) {
  if (r.sim.empty() && r.sim_note.empty()) return;
  os << "\n";
  ReportTable t({"simulator (stereo)", "frames", "stereo", "projection", "candidates", "faces",
                 "tracking", "no stereo", "total", "p95 total", "CPU total", "found"},
                "Simulator frames (" +
                    std::filesystem::path(r.options.scenario_path).filename().string() + ")");
  for (const auto& [name, s] : r.sim)
    t.addRow({name, std::to_string(s.frames), med(s.stereo), med(s.projection), med(s.candidates),
              med(s.faces), med(s.tracking), med(s.non_stereo), med(s.total), p95(s.total),
              med(s.cpu_total),
              s.detected_fraction >= 0 ? formatNumber(100 * s.detected_fraction, 1) + "%" : "-"});
  t.print(os);
  for (std::size_t i = 0; i < r.sim.size(); ++i)
    os << "  " << r.sim[i].first << ": simulator rendering " << formatNumber(r.sim_render_ms[i], 1)
       << " ms per frame (not timed); found = visible people (> 50 %) with a candidate "
          "within 0.3 m\n";
  if (!r.sim_note.empty()) os << "  skipped: " << r.sim_note << "\n";
}

// Which runs and which stages of heed's code still allocate after warm-up.
void printAllocatingParts(std::ostream& os, const PerceptionReport& r) {
  std::string runs;
  for (const auto& o : otherRuns(r)) {
    const auto& own = o.samples->own_allocations;
    const double m = maxOf(own);
    if (m <= 0) continue;
    const auto frames = std::count_if(own.begin(), own.end(), [](double v) { return v > 0; });
    runs += (runs.empty() ? "" : "; ") + o.name + " (" + formatNumber(m, 0) + " in " +
            std::to_string(frames) + " of " + std::to_string(o.samples->frames) + " frames)";
  }
  if (!runs.empty()) os << "heed's code allocated after warm-up in: " << runs << ".\n";
  const StageAllocations& all = r.stage_allocs.all;
  const StageAllocations& in_cv = r.stage_allocs.opencv;
  const std::pair<const char*, double> stages[] = {
      {"projection + maps (core/maps)", all.projection - in_cv.projection},
      {"likelihood + candidates (core/maps)", all.detect - in_cv.detect},
      {"candidate bbox/colour (core/maps, core/color)", all.describe - in_cv.describe},
      {"faces", all.faces - in_cv.faces},
      {"tracking (core/tracking)", all.tracking - in_cv.tracking},
      {"face attention (core/attention)", all.attention - in_cv.attention},
      {"interest", all.interest - in_cv.interest},
      {"stereo", all.stereo - in_cv.stereo}};
  std::string list;
  for (const auto& [name, n] : stages)
    if (n > 0)
      list +=
          (list.empty() ? "" : ", ") + std::string(name) + " " + formatNumber(n, n < 0.1 ? 2 : 1);
  if (!list.empty())
    os << "stages of heed's code that still allocate (per frame, 320x240, one by one): " << list
       << ".\n";
}

void printGoalsAndMemory(std::ostream& os, const PerceptionReport& r,
                         const std::vector<app::Goal>& goals) {
  app::printGoals(os, goals, "Goals (issue 2; core/README.md §12; synthetic frames)");
  os << "allocations: heed's own code only (the pipeline's process() minus what OpenCV's "
        "StereoSGBM::compute and detectMultiScale allocate inside; those: 320x240 "
     << formatNumber(app::mean(r.resolution[0].second.opencv_allocations), 1)
     << " per frame, 640x480 "
     << formatNumber(app::mean(r.resolution[1].second.opencv_allocations), 1) << ").\n";
  printAllocatingParts(os, r);
  os << "the pipeline's own result storage (tracks, interest reports with their traces, face "
        "crops) is prepared for "
     << core::PerceptionOptions().reserve_people
     << " people (PerceptionOptions::reserve_people) and reused; more people, or a larger face "
        "crop than seen before, grow it once.\n";
  os << "\npeak RSS " << formatNumber(r.rss, 1) << " MiB (whole process, including the "
     << "rendered synthetic frames); wall time " << formatNumber(r.wall.elapsedMs() / 1000.0, 1)
     << " s\n";
}

}  // namespace

void printPerceptionText(std::ostream& os, const PerceptionReport& r,
                         const std::vector<app::Goal>& goals) {
  printHeader(os, r);
  printStages(os, r);
  os << "\n";
  printPeople(os, r);
  os << "\n";
  printCellsAndZetas(os, r);
  printRealFrames(os, r);
  printSimulator(os, r);
  os << "\n";
  printGoalsAndMemory(os, r, goals);
}

}  // namespace heed::app::bench
