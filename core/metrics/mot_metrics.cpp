#include "core/metrics/mot_metrics.h"

#include <limits>

namespace heed::core {

namespace {
double quietDivide(double a, double b) {
  return b == 0 ? std::numeric_limits<double>::quiet_NaN() : a / b;
}
}  // namespace

void MotMetrics::computeRatios() {
  num_detections = num_matches + num_switches;
  mota = 1.0 - quietDivide(static_cast<double>(num_misses + num_switches + num_false_positives),
                           static_cast<double>(num_objects));
  motp = quietDivide(distance_sum, static_cast<double>(num_detections));
  precision = quietDivide(static_cast<double>(num_detections),
                          static_cast<double>(num_false_positives + num_detections));
  recall = quietDivide(static_cast<double>(num_detections), static_cast<double>(num_objects));
  idp = quietDivide(static_cast<double>(idtp), static_cast<double>(idtp + idfp));
  idr = quietDivide(static_cast<double>(idtp), static_cast<double>(idtp + idfn));
  idf1 = quietDivide(2.0 * static_cast<double>(idtp),
                     static_cast<double>(num_objects + num_predictions));
}

MotMetrics combineMotMetrics(const std::vector<MotMetrics>& parts) {
  MotMetrics sum;
  for (const MotMetrics& p : parts) {
    sum.num_frames += p.num_frames;
    sum.num_objects += p.num_objects;
    sum.num_predictions += p.num_predictions;
    sum.num_unique_objects += p.num_unique_objects;
    sum.num_unique_predictions += p.num_unique_predictions;
    sum.num_matches += p.num_matches;
    sum.num_switches += p.num_switches;
    sum.num_false_positives += p.num_false_positives;
    sum.num_misses += p.num_misses;
    sum.num_fragmentations += p.num_fragmentations;
    sum.num_transfer += p.num_transfer;
    sum.num_ascend += p.num_ascend;
    sum.num_migrate += p.num_migrate;
    sum.mostly_tracked += p.mostly_tracked;
    sum.partially_tracked += p.partially_tracked;
    sum.mostly_lost += p.mostly_lost;
    sum.distance_sum += p.distance_sum;
    sum.idtp += p.idtp;
    sum.idfp += p.idfp;
    sum.idfn += p.idfn;
  }
  sum.computeRatios();
  return sum;
}

std::vector<std::pair<std::string, double>> motMetricsFields(const MotMetrics& m) {
  auto d = [](long v) { return static_cast<double>(v); };
  return {
      {"num_frames", d(m.num_frames)},
      {"mota", m.mota},
      {"motp", m.motp},
      {"idf1", m.idf1},
      {"idp", m.idp},
      {"idr", m.idr},
      {"precision", m.precision},
      {"recall", m.recall},
      {"num_false_positives", d(m.num_false_positives)},
      {"num_misses", d(m.num_misses)},
      {"num_switches", d(m.num_switches)},
      {"num_fragmentations", d(m.num_fragmentations)},
      {"mostly_tracked", d(m.mostly_tracked)},
      {"partially_tracked", d(m.partially_tracked)},
      {"mostly_lost", d(m.mostly_lost)},
      {"num_objects", d(m.num_objects)},
      {"num_predictions", d(m.num_predictions)},
      {"num_unique_objects", d(m.num_unique_objects)},
      {"num_unique_predictions", d(m.num_unique_predictions)},
      {"num_matches", d(m.num_matches)},
      {"num_detections", d(m.num_detections)},
      {"num_transfer", d(m.num_transfer)},
      {"num_ascend", d(m.num_ascend)},
      {"num_migrate", d(m.num_migrate)},
      {"idtp", d(m.idtp)},
      {"idfp", d(m.idfp)},
      {"idfn", d(m.idfn)},
  };
}

}  // namespace heed::core
