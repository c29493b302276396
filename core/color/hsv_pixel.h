#pragma once
// One BGR pixel → HSV with hue in degrees [0, 360), saturation in [0, 1] and value in
// [0, 255]. Shared by the colour model and the skin model so both read colour the same way;
// inline and allocation-free so it can run per pixel. Pure, thread-safe.
#include <algorithm>
#include <cstdint>

namespace heed::core {

struct HsvPixel {
  float h = 0;  // degrees, [0, 360); 0 when the pixel has no chroma
  float s = 0;  // [0, 1]
  float v = 0;  // [0, 255]
};

inline HsvPixel bgrToHsv(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  const int mx = std::max({int(b), int(g), int(r)});
  const int mn = std::min({int(b), int(g), int(r)});
  HsvPixel p;
  p.v = float(mx);
  const int c = mx - mn;
  if (mx == 0 || c == 0) return p;
  p.s = float(c) / float(mx);
  float h;
  if (mx == r) {
    h = 60.0f * float(int(g) - int(b)) / float(c);
  } else if (mx == g) {
    h = 120.0f + 60.0f * float(int(b) - int(r)) / float(c);
  } else {
    h = 240.0f + 60.0f * float(int(r) - int(g)) / float(c);
  }
  if (h < 0) h += 360.0f;
  if (h >= 360.0f) h -= 360.0f;
  p.h = h;
  return p;
}

// Smallest absolute difference of two hues on the circle (degrees, [0, 180]).
inline float hueDistance(float a, float b) {
  float d = a - b;
  if (d < 0) d = -d;
  return d > 180.0f ? 360.0f - d : d;
}

}  // namespace heed::core
