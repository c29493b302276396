#pragma once
// MOTChallenge text files (`frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z`, one box
// per line, 1-based pixels; commas or whitespace between fields) and their evaluation with
// the protocol of py-motmetrics' compare_to_groundtruth(gt, test, 'iou', distth): every frame
// that appears in either file, d = 1 − IoU, pairs with d > max_distance forbidden.
// Pure functions; thread-safe.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/metrics/mot_accumulator.h"
#include "core/metrics/mot_distances.h"

namespace heed::core {

struct MotChallengeRow {
  long frame = 0;
  long id = 0;
  MotBox box;  // bb_left − 1, bb_top − 1 (MATLAB → 0-based, as py-motmetrics)
  double confidence = 0;
};

// Parses a MOTChallenge file. Blank lines are skipped; rows with confidence below
// min_confidence are dropped (py-motmetrics' default −1 keeps everything). A line with fewer
// than 6 fields or a non-number is an error naming the file and line.
Result<std::vector<MotChallengeRow>> readMotChallenge(const std::string& path,
                                                      double min_confidence = -1.0);
Result<std::vector<MotChallengeRow>> parseMotChallenge(const std::string& text,
                                                       const std::string& source_name,
                                                       double min_confidence = -1.0);

// Feeds one sequence to an accumulator (frames in increasing order, boxes in file order).
Result<MotAccumulator> evaluateMotChallenge(const std::vector<MotChallengeRow>& ground_truth,
                                            const std::vector<MotChallengeRow>& hypotheses,
                                            double max_iou_distance = 0.5);

}  // namespace heed::core
