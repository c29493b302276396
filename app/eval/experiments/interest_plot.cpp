#include "app/eval/experiments/interest_plot.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace heed::app::eval {

namespace {
constexpr int kWidth = 960, kHeight = 440;
constexpr int kLeft = 60, kRight = 20, kTop = 40, kBottom = 50;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);
// Distinct colours (BGR) for up to eight people, then repeated.
const cv::Scalar kPalette[] = {{40, 110, 220}, {180, 110, 30}, {60, 160, 60},   {40, 40, 200},
                               {150, 60, 150}, {20, 160, 200}, {120, 120, 120}, {200, 160, 60}};

struct Frame {
  double duration;
  cv::Point at(double t, double v) const {
    const double x = kLeft + (kWidth - kLeft - kRight) * std::clamp(t / duration, 0.0, 1.0);
    const double y = kTop + (kHeight - kTop - kBottom) * (1.0 - std::clamp(v, 0.0, 1.0));
    return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
  }
};

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

void drawAxes(cv::Mat& img, const Frame& f, const std::string& title) {
  const double step = f.duration > 40 ? 10 : (f.duration > 12 ? 2 : 1);
  for (double t = 0; t <= f.duration + 1e-9; t += step) {
    cv::line(img, f.at(t, 0), f.at(t, 1), kGrid);
    const cv::Point p = f.at(t, 0);
    text(img, std::to_string(static_cast<int>(std::lround(t))), {p.x - 6, p.y + 18});
  }
  for (int k = 0; k <= 4; ++k) {
    const double v = 0.25 * k;
    cv::line(img, f.at(0, v), f.at(f.duration, v), kGrid);
    const cv::Point p = f.at(0, v);
    char buf[8];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    text(img, buf, {p.x - 44, p.y + 5});
  }
  cv::rectangle(img, f.at(0, 1), f.at(f.duration, 0), kInk);
  text(img, "time (s)", {kWidth / 2 - 30, kHeight - 12});
  text(img, "interest", {6, kTop - 12});
  text(img, title, {kLeft + 60, 24}, 0.55);
}
}  // namespace

core::Status writeInterestPlot(const std::string& path, const std::string& title,
                               const std::map<std::string, InterestSeries>& series, double duration,
                               double gap) {
  if (!(duration > 0)) return core::makeError("interest plot: the duration must be > 0 s");
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const Frame f{duration};
  drawAxes(img, f, title);
  int i = 0;
  for (const auto& [name, s] : series) {
    const cv::Scalar colour = kPalette[i % 8];
    const int thick = s.wants_to_interact ? 3 : 1;
    for (std::size_t k = 1; k < s.points.size(); ++k) {
      const auto& [t0, v0] = s.points[k - 1];
      const auto& [t1, v1] = s.points[k];
      if (t1 - t0 <= gap) cv::line(img, f.at(t0, v0), f.at(t1, v1), colour, thick, cv::LINE_AA);
    }
    const cv::Point key(kLeft + 12 + 150 * i, kTop + 16);
    cv::line(img, key, {key.x + 22, key.y}, colour, thick + 1, cv::LINE_AA);
    text(img, name + (s.wants_to_interact ? " (wants to)" : ""), {key.x + 28, key.y + 5});
    ++i;
  }
  try {
    if (!cv::imwrite(path, img)) return core::makeError("interest plot: cannot write " + path);
  } catch (const cv::Exception& e) {
    return core::makeError("interest plot: cannot write " + path + ": " + e.what());
  }
  return {};
}

}  // namespace heed::app::eval
