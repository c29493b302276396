#pragma once
// A small picture of a person's clothes colour model: its strongest HSV bins as vertical
// stripes, each as wide as its share. Pure; any thread (QImage only).
#include <QImage>

#include "core/color/color_model.h"

namespace heed::widgets {

// `layout` must be the ColorModelOptions the model was computed with (bin counts and the
// saturation / value thresholds); a model of another size gives a null image.
QImage clothesSwatch(const core::ColorModel& model, const core::ColorModelOptions& layout = {},
                     QSize size = {36, 18}, int stripes = 4);
// The colour a bin stands for (chromatic bins at a typical value of 75 %; grey bins grey).
QColor binColor(int bin, const core::ColorModelOptions& layout);

}  // namespace heed::widgets
