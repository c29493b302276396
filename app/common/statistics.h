#pragma once
// Summary statistics of measured samples, shared by every tool. Percentiles interpolate
// linearly between order statistics (numpy's default), so the median of an even count is the
// mean of the two middle values. What is undefined (any figure of no samples, the spread of
// one) is NaN, which the printers show as "–" and JSON as null. Pure functions.
#include <cstddef>
#include <vector>

namespace heed::app {

struct SampleStats {
  std::size_t count = 0;
  double median = 0, p95 = 0, mean = 0, min = 0, max = 0, stddev = 0;
};

SampleStats summarize(std::vector<double> samples);
double percentile(std::vector<double> samples, double p);  // p in [0, 100]
double median(std::vector<double> samples);
double mean(const std::vector<double>& samples);
double stddev(const std::vector<double>& samples);  // sample standard deviation (n − 1)
// Area under the ROC curve of scores against labels (Mann–Whitney, ties count ½); NaN when a
// class is empty.
double auroc(const std::vector<double>& scores, const std::vector<bool>& labels);

}  // namespace heed::app
