#include "app/bench/synthetic_telemetry.h"

#include <opencv2/imgproc.hpp>

namespace heed::app::bench {

cv::Mat syntheticCameraImage(int seed) {
  cv::Mat m(480, 640, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(m, m, cv::Size(0, 0), 3);  // camera-like: smooth, not white noise
  for (int i = 0; i < 8; ++i)
    cv::rectangle(m, cv::Rect(rng.uniform(0, 560), rng.uniform(0, 300), 80, 180),
                  cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)), -1);
  return m;
}

core::PerceptionResult syntheticPerception(long frame, double stamp, int seed, int map_cols,
                                           int map_rows) {
  core::PerceptionResult r;
  r.frame = frame;
  r.stamp = stamp;
  r.maps.grid.cell = 6.0 / map_cols;
  cv::RNG rng(seed);
  for (cv::Mat* m : {&r.maps.occupancy, &r.maps.height, &r.maps.likelihood}) {
    *m = cv::Mat::zeros(map_rows, map_cols, CV_32FC1);
    for (int i = 0; i < 6; ++i)
      cv::circle(*m,
                 {rng.uniform(map_cols / 10, map_cols * 9 / 10),
                  rng.uniform(map_rows / 10, map_rows * 9 / 10)},
                 rng.uniform(map_cols / 50, map_cols / 16), rng.uniform(0.2, 2.0), -1);
    cv::GaussianBlur(*m, *m, cv::Size(0, 0), 2);
  }
  for (int t = 0; t < 4; ++t) {
    core::Track k;
    k.id = t + 1;
    k.state = core::TrackState::Confirmed;
    k.x = {1.0 + t, 0.5 * t, 0.2, 0.1};
    k.color.bins.assign(72, 1.0f / 72);
    k.attention = 0.5;
    k.interest = 0.7;
    r.tracks.push_back(k);
    core::PersonCandidate c;
    c.color.bins.assign(72, 1.0f / 72);
    r.candidates.push_back(c);
    core::InterestReport ir;
    ir.track_id = k.id;
    core::fuzzy::OutputTrace o;
    o.variable = "interest";
    o.aggregated.assign(101, 0.5f);
    ir.trace.outputs.push_back(o);
    for (int q = 0; q < 9; ++q)
      ir.trace.rules.push_back(
          {"if distance is near and attention is high then interest is high", 0.3});
    r.interest.push_back(ir);
  }
  return r;
}

}  // namespace heed::app::bench
