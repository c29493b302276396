#pragma once
// Gated distance matrices for MotAccumulator::update: row-major, objects × hypotheses, with
// NaN where a pair is farther than the gate and so may not be matched. Pure functions.
#include <vector>

#include <opencv2/core/types.hpp>

namespace heed::core {

// Axis-aligned image box: top-left corner and size (px).
struct MotBox {
  double x = 0, y = 0, width = 0, height = 0;
};

// 1 − IoU of two boxes (1 when they do not overlap), as py-motmetrics' boxiou.
double iouDistance(const MotBox& a, const MotBox& b);

// d = 1 − IoU; NaN where d > max_distance (py-motmetrics iou_matrix(max_iou = 0.5):
// a match needs IoU ≥ 0.5).
std::vector<double> iouDistanceMatrix(const std::vector<MotBox>& objects,
                                      const std::vector<MotBox>& hypotheses,
                                      double max_distance = 0.5);

// Euclidean distance of floor positions (m); NaN where d > max_distance. MOTP is then the
// mean position error of the matches in metres.
std::vector<double> euclideanDistanceMatrix(const std::vector<cv::Point2d>& objects,
                                            const std::vector<cv::Point2d>& hypotheses,
                                            double max_distance = 0.5);

}  // namespace heed::core
