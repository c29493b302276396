#include "core/candidates/background_options.h"

#include <cmath>
#include <string>

namespace heed::core {

namespace {
Status backgroundError(const std::string& what) { return makeError("background: " + what); }
}  // namespace

int BackgroundOptions::cellsPerSide() const {
  return static_cast<int>(std::ceil(2 * extent / cell));
}

Status BackgroundOptions::validate() const {
  for (double v : {cell, h_min, h_max, extent, tolerance, margin, closing, min_area, min_height})
    if (!std::isfinite(v) || v < 0)
      return backgroundError("every length, height and area must be finite and >= 0");
  if (cell < 0.002 || cell > 0.2)
    return backgroundError("cell must be in [0.002, 0.2] m (got " + std::to_string(cell) + ")");
  if (h_max <= h_min) return backgroundError("h_max must exceed h_min");
  if (extent < 0.5 || extent > 50) return backgroundError("extent must be in [0.5, 50] m");
  if (cellsPerSide() > 8000)
    return backgroundError("extent / cell gives " + std::to_string(cellsPerSide()) +
                           " cells per side (at most 8000): use a larger cell or a smaller extent");
  if (registration_frames < 1 || registration_frames > 100000)
    return backgroundError("registration_frames must be in [1, 100000]");
  if (!(persistence >= 0 && persistence <= 1))
    return backgroundError("persistence must be in [0, 1]");
  if (tolerance > 1) return backgroundError("tolerance must be at most 1 m");
  if (closing > 1) return backgroundError("closing must be at most 1 m");
  return {};
}

}  // namespace heed::core
