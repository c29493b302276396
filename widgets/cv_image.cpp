#include "widgets/cv_image.h"

namespace heed::widgets {

QImage toQImage(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) return {};
  const auto step = static_cast<qsizetype>(image.step);
  switch (image.channels()) {
    case 3:
      return QImage(image.data, image.cols, image.rows, step, QImage::Format_BGR888).copy();
    case 1:
      return QImage(image.data, image.cols, image.rows, step, QImage::Format_Grayscale8).copy();
    case 4:  // BGRA in memory is Qt's ARGB32 on little-endian machines
      return QImage(image.data, image.cols, image.rows, step, QImage::Format_ARGB32).copy();
    default:
      return {};
  }
}

}  // namespace heed::widgets
