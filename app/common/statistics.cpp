#include "app/common/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace heed::app {

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// p-th percentile of already sorted samples.
double sortedPercentile(const std::vector<double>& v, double p) {
  if (v.empty()) return kNan;
  p = std::clamp(p, 0.0, 100.0);
  const double rank = p / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double f = rank - static_cast<double>(lo);
  // This form gives the exact mean of the two middle values at p = 50.
  return (1 - f) * v[lo] + f * v[hi];
}
}  // namespace

double percentile(std::vector<double> samples, double p) {
  std::sort(samples.begin(), samples.end());
  return sortedPercentile(samples, p);
}

double median(std::vector<double> samples) { return percentile(std::move(samples), 50); }

double mean(const std::vector<double>& samples) {
  if (samples.empty()) return kNan;
  return std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
}

double stddev(const std::vector<double>& samples) {
  if (samples.size() < 2) return kNan;
  const double m = mean(samples);
  double ss = 0;
  for (double x : samples) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(samples.size() - 1));
}

SampleStats summarize(std::vector<double> samples) {
  SampleStats s;
  s.count = samples.size();
  std::sort(samples.begin(), samples.end());
  s.min = samples.empty() ? kNan : samples.front();
  s.max = samples.empty() ? kNan : samples.back();
  s.median = sortedPercentile(samples, 50);
  s.p95 = sortedPercentile(samples, 95);
  s.mean = mean(samples);
  s.stddev = stddev(samples);
  return s;
}

double auroc(const std::vector<double>& scores, const std::vector<bool>& labels) {
  std::vector<std::pair<double, bool>> v;
  for (std::size_t i = 0; i < scores.size() && i < labels.size(); ++i)
    v.emplace_back(scores[i], labels[i]);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double pos = 0, neg = 0, rank_sum = 0;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j < v.size() && v[j].first == v[i].first) ++j;
    const double avg_rank = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));  // 1-based
    for (std::size_t k = i; k < j; ++k)
      if (v[k].second) rank_sum += avg_rank;
    i = j;
  }
  for (const auto& e : v) (e.second ? pos : neg) += 1;
  if (pos == 0 || neg == 0) return kNan;
  return (rank_sum - pos * (pos + 1) / 2) / (pos * neg);
}

}  // namespace heed::app
