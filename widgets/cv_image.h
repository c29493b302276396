#pragma once
// cv::Mat (BGR CV_8UC3 or grey CV_8UC1) → QImage, copying the pixels so that the image owns
// them (the Mat may be a view into a buffer the pipeline reuses). Pure; any thread.
#include <QImage>

#include <opencv2/core.hpp>

namespace heed::widgets {

QImage toQImage(const cv::Mat& image);  // null for empty or unsupported types

}  // namespace heed::widgets
