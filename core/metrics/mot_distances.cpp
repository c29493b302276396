#include "core/metrics/mot_distances.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace heed::core {

double iouDistance(const MotBox& a, const MotBox& b) {
  const double ix0 = std::max(a.x, b.x), iy0 = std::max(a.y, b.y);
  const double ix1 = std::min(a.x + a.width, b.x + b.width);
  const double iy1 = std::min(a.y + a.height, b.y + b.height);
  const double inter = std::max(ix1 - ix0, 0.0) * std::max(iy1 - iy0, 0.0);
  if (inter == 0) return 1.0;
  const double uni = a.width * a.height + b.width * b.height - inter;
  if (uni == 0) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - inter / uni;
}

std::vector<double> iouDistanceMatrix(const std::vector<MotBox>& objects,
                                      const std::vector<MotBox>& hypotheses, double max_distance) {
  std::vector<double> d(objects.size() * hypotheses.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < objects.size(); ++i)
    for (std::size_t j = 0; j < hypotheses.size(); ++j) {
      const double v = iouDistance(objects[i], hypotheses[j]);
      d[i * hypotheses.size() + j] = v > max_distance ? nan : v;
    }
  return d;
}

std::vector<double> euclideanDistanceMatrix(const std::vector<cv::Point2d>& objects,
                                            const std::vector<cv::Point2d>& hypotheses,
                                            double max_distance) {
  std::vector<double> d(objects.size() * hypotheses.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < objects.size(); ++i)
    for (std::size_t j = 0; j < hypotheses.size(); ++j) {
      const double v = std::hypot(objects[i].x - hypotheses[j].x, objects[i].y - hypotheses[j].y);
      d[i * hypotheses.size() + j] = v > max_distance ? nan : v;
    }
  return d;
}

}  // namespace heed::core
