#include "widgets/track_palette.h"

#include <array>

namespace heed::widgets {

QColor trackColor(int track_id) {
  // Tableau 10 without its grey: readable on viridis' purple and yellow alike.
  static constexpr std::array<QRgb, 9> kPalette = {0xff4e79a7, 0xfff28e2b, 0xffe15759,
                                                   0xff76b7b2, 0xff59a14f, 0xffedc948,
                                                   0xffb07aa1, 0xffff9da7, 0xff9c755f};
  const auto n = static_cast<int>(kPalette.size());
  return QColor::fromRgb(kPalette[static_cast<size_t>(((track_id % n) + n) % n)]);
}

}  // namespace heed::widgets
