#pragma once
// The interest-over-time plot of one interest run (heed-eval run interest… --dump DIR): each
// person's crisp interest while tracked as confirmed, against time, as a PNG. Those who want
// to interact are drawn thick and marked in the legend.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"

namespace heed::app::eval {

struct InterestSeries {
  std::vector<std::pair<double, double>> points;  // (s, interest ∈ [0, 1]), in time order
  bool wants_to_interact = false;
};

// Writes `path` (PNG, 960×440): time 0…duration on x, interest 0…1 on y; a gap longer than
// `gap` seconds between two points breaks the line (the person was not tracked).
core::Status writeInterestPlot(const std::string& path, const std::string& title,
                               const std::map<std::string, InterestSeries>& series, double duration,
                               double gap = 0.25);

}  // namespace heed::app::eval
