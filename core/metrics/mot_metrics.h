#pragma once
// CLEAR-MOT (Bernardin & Stiefelhagen 2008) and identity (Ristani et al. 2016) metrics of a
// multi-object tracker, with the same definitions as py-motmetrics 1.2 so that our figures
// can be compared with published ones. Plain value; safe to copy between threads.
#include <string>
#include <vector>

namespace heed::core {

struct MotMetrics {
  long num_frames = 0;
  long num_objects = 0;      // ground-truth object appearances (sum over frames)
  long num_predictions = 0;  // hypothesis appearances
  long num_unique_objects = 0;
  long num_unique_predictions = 0;
  long num_matches = 0;     // pairs that kept (or first got) their identity
  long num_switches = 0;    // IDSW: object matched to another hypothesis than last time
  long num_detections = 0;  // num_matches + num_switches
  long num_false_positives = 0;
  long num_misses = 0;          // false negatives
  long num_fragmentations = 0;  // tracked → missed transitions inside each object's span
  long num_transfer = 0;        // hypothesis matched to another object than last time
  long num_ascend = 0;          // switch to a hypothesis never matched before
  long num_migrate = 0;         // transfer of an object never matched before
  long mostly_tracked = 0;      // objects tracked in > 80% of their frames
  long partially_tracked = 0;   // 20% … 80%
  long mostly_lost = 0;         // < 20%
  double distance_sum = 0;      // sum of the distances of all detections (for pooling MOTP)

  double mota = 0;       // 1 − (misses + switches + false positives) / objects
  double motp = 0;       // mean distance of the detections (1 − IoU for boxes): lower is better
  double precision = 0;  // detections / (detections + false positives)
  double recall = 0;     // detections / objects

  // Identity metrics after the global min-cost object-track ↔ hypothesis-track assignment.
  long idtp = 0, idfp = 0, idfn = 0;
  double idp = 0, idr = 0, idf1 = 0;

  // Recomputes the ratios (mota, motp, precision, recall, idp, idr, idf1) from the counts;
  // a ratio whose denominator is 0 becomes NaN, as in py-motmetrics.
  void computeRatios();
};

// Pools several sequences as py-motmetrics' OVERALL row: counts add up, ratios are recomputed
// from the summed counts (MOTP weighted by detections).
MotMetrics combineMotMetrics(const std::vector<MotMetrics>& parts);

// name → value of every field (ints as doubles), in a fixed order; for printing and tests.
std::vector<std::pair<std::string, double>> motMetricsFields(const MotMetrics& m);

}  // namespace heed::core
