#pragma once
// Primitive: the solids the simulated world is made of — horizontal planes (floor, ceiling),
// boxes and vertical elliptic cylinders rotated about z, ellipsoids rotated about z — with
// ray intersection. Plain values, rebuilt every frame from the world state.
#include <cmath>
#include <cstdint>

namespace heed::robot::sim {

enum class Shape : uint8_t { Plane, Box, Cylinder, Ellipsoid };

// What a primitive is, for the ground-truth id buffer and shading.
enum class Part : uint8_t { Static, Leg, Torso, Shoulders, Arm, Neck, Head };

struct Primitive {
  Shape shape = Shape::Box;
  Part part = Part::Static;
  int16_t person = -1;      // index of the person it belongs to, -1 = scenery
  int16_t material = 0;     // index into the renderer's materials
  float cx = 0, cy = 0, cz = 0;  // centre (plane: cz = height)
  float cs = 1, sn = 0;          // cos / sin of the yaw about z
  float hx = 0, hy = 0, hz = 0;  // half sizes / radii (cylinder: rx, ry, half height)
  float up = 1;                  // plane: +1 normal up (floor), −1 down (ceiling)
  float pitch = 0;               // head: face tilt (rad, + = looking up); texture only
};

struct Hit {
  float t = 0;
  float lx = 0, ly = 0, lz = 0;  // hit point in the primitive's local frame
  float nx = 0, ny = 0, nz = 0;  // local normal (not normalised for ellipsoids)
  uint8_t face = 0;              // box: 0 = ±x, 1 = ±y, 2 = ±z; cylinder: 0 side, 2 cap
};

// Ray o + t·d (world frame), t in (t_min, t_max). Returns true and the nearest hit.
inline bool intersect(const Primitive& p, const float o[3], const float d[3], float t_min,
                      float t_max, Hit& h) {
  if (p.shape == Shape::Plane) {
    if (std::abs(d[2]) < 1e-9f) return false;
    const float t = (p.cz - o[2]) / d[2];
    if (t <= t_min || t >= t_max) return false;
    h.t = t;
    h.lx = o[0] + t * d[0];
    h.ly = o[1] + t * d[1];
    h.lz = p.cz;
    h.nx = 0; h.ny = 0; h.nz = p.up;
    h.face = 2;
    return true;
  }
  // To the local frame (yaw only).
  const float ox = o[0] - p.cx, oy = o[1] - p.cy, oz = o[2] - p.cz;
  const float lox = p.cs * ox + p.sn * oy, loy = -p.sn * ox + p.cs * oy, loz = oz;
  const float ldx = p.cs * d[0] + p.sn * d[1], ldy = -p.sn * d[0] + p.cs * d[1], ldz = d[2];
  if (p.shape == Shape::Box) {
    float t0 = t_min, t1 = t_max;
    int axis = -1;
    const float os[3] = {lox, loy, loz}, ds[3] = {ldx, ldy, ldz}, hs[3] = {p.hx, p.hy, p.hz};
    for (int a = 0; a < 3; ++a) {
      if (std::abs(ds[a]) < 1e-12f) {
        if (os[a] < -hs[a] || os[a] > hs[a]) return false;
        continue;
      }
      const float inv = 1.0f / ds[a];
      float ta = (-hs[a] - os[a]) * inv, tb = (hs[a] - os[a]) * inv;
      if (ta > tb) std::swap(ta, tb);
      if (ta > t0) { t0 = ta; axis = a; }
      if (tb < t1) t1 = tb;
      if (t0 > t1) return false;
    }
    if (axis < 0) return false;  // origin inside the box
    h.t = t0;
    h.lx = lox + t0 * ldx; h.ly = loy + t0 * ldy; h.lz = loz + t0 * ldz;
    h.nx = h.ny = h.nz = 0;
    const float sgn = ds[axis] > 0 ? -1.f : 1.f;
    (axis == 0 ? h.nx : axis == 1 ? h.ny : h.nz) = sgn;
    h.face = static_cast<uint8_t>(axis);
    return true;
  }
  if (p.shape == Shape::Cylinder) {
    // Scale x, y so the cross-section is the unit circle.
    const float ax = lox / p.hx, ay = loy / p.hy, bx = ldx / p.hx, by = ldy / p.hy;
    float best = t_max;
    bool hit = false;
    const float A = bx * bx + by * by;
    if (A > 1e-12f) {
      const float B = ax * bx + ay * by, C = ax * ax + ay * ay - 1;
      const float disc = B * B - A * C;
      if (disc >= 0) {
        const float t = (-B - std::sqrt(disc)) / A;
        if (t > t_min && t < best) {
          const float z = loz + t * ldz;
          if (z >= -p.hz && z <= p.hz) {
            best = t; hit = true;
            h.face = 0;
            const float hx = ax + t * bx, hy = ay + t * by;
            h.nx = hx / p.hx; h.ny = hy / p.hy; h.nz = 0;
          }
        }
      }
    }
    if (std::abs(ldz) > 1e-12f) {  // caps
      const float zc = ldz > 0 ? -p.hz : p.hz;
      const float t = (zc - loz) / ldz;
      if (t > t_min && t < best) {
        const float x = ax + t * bx, y = ay + t * by;
        if (x * x + y * y <= 1) {
          best = t; hit = true;
          h.face = 2;
          h.nx = 0; h.ny = 0; h.nz = ldz > 0 ? -1.f : 1.f;
        }
      }
    }
    if (!hit) return false;
    h.t = best;
    h.lx = lox + best * ldx; h.ly = loy + best * ldy; h.lz = loz + best * ldz;
    return true;
  }
  // Ellipsoid.
  const float ax = lox / p.hx, ay = loy / p.hy, az = loz / p.hz;
  const float bx = ldx / p.hx, by = ldy / p.hy, bz = ldz / p.hz;
  const float A = bx * bx + by * by + bz * bz, B = ax * bx + ay * by + az * bz,
              C = ax * ax + ay * ay + az * az - 1;
  const float disc = B * B - A * C;
  if (disc < 0) return false;
  const float t = (-B - std::sqrt(disc)) / A;
  if (t <= t_min || t >= t_max) return false;
  h.t = t;
  h.lx = lox + t * ldx; h.ly = loy + t * ldy; h.lz = loz + t * ldz;
  h.nx = h.lx / (p.hx * p.hx); h.ny = h.ly / (p.hy * p.hy); h.nz = h.lz / (p.hz * p.hz);
  h.face = 0;
  return true;
}

// Local direction → world (yaw only).
inline void localToWorldDir(const Primitive& p, float lx, float ly, float lz, float out[3]) {
  out[0] = p.cs * lx - p.sn * ly;
  out[1] = p.sn * lx + p.cs * ly;
  out[2] = lz;
}

}  // namespace heed::robot::sim
