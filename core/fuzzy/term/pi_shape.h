#pragma once
// Pi-shaped term (fuzzylite 6 `PiShape bottomLeft topLeft topRight bottomRight [height]`):
// an S-shape rising from bottomLeft to topLeft times a Z-shape falling from topRight to
// bottomRight.
#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct PiShape {
  static constexpr const char* kName = "PiShape";
  static constexpr int kParameters = 4;
  double bottom_left = 0, top_left = 0, top_right = 1, bottom_right = 1, height = 1;

  double membership(double x) const {
    double s = 1.0, z = 1.0;
    const double l = top_left - bottom_left, r = bottom_right - top_right;
    if (tol::le(x, bottom_left))
      s = 0.0;
    else if (tol::le(x, 0.5 * (bottom_left + top_left)))
      s = 2.0 * ((x - bottom_left) / l) * ((x - bottom_left) / l);
    else if (tol::lt(x, top_left))
      s = 1.0 - 2.0 * ((x - top_left) / l) * ((x - top_left) / l);
    if (tol::le(x, top_right))
      z = 1.0;
    else if (tol::le(x, 0.5 * (top_right + bottom_right)))
      z = 1.0 - 2.0 * ((x - top_right) / r) * ((x - top_right) / r);
    else if (tol::lt(x, bottom_right))
      z = 2.0 * ((x - bottom_right) / r) * ((x - bottom_right) / r);
    else
      z = 0.0;
    return height * s * z;
  }
};

}  // namespace heed::core::fuzzy
