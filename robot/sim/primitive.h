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
  int16_t person = -1;           // index of the person it belongs to, -1 = scenery
  int16_t material = 0;          // index into the renderer's materials
  float cx = 0, cy = 0, cz = 0;  // centre (plane: cz = height)
  float cs = 1, sn = 0;          // cos / sin of the yaw about z
  float hx = 0, hy = 0, hz = 0;  // half sizes / radii (cylinder: rx, ry, half height)
  float up = 1;                  // plane: +1 normal up (floor), −1 down (ceiling)
  float pitch = 0;               // head: face tilt (rad, + = looking up); texture only
  // Derived by finish(): reciprocal sizes and whether the yaw is a multiple of 90°.
  float ihx = 0, ihy = 0, ihz = 0;
  bool aligned = false, swap_xy = false;
  float sx = 1, sy = 1;  // aligned: local x = sx·world (x or y), local y = sy·world (y or x)
  void finish() {
    ihx = hx > 0 ? 1.f / hx : 0.f;
    ihy = hy > 0 ? 1.f / hy : 0.f;
    ihz = hz > 0 ? 1.f / hz : 0.f;
    aligned = std::abs(sn) < 1e-6f || std::abs(cs) < 1e-6f;
    swap_xy = std::abs(cs) < 1e-6f;
    if (!swap_xy) {
      sx = cs > 0 ? 1.f : -1.f;
      sy = sx;
    } else {
      sx = sn > 0 ? 1.f : -1.f;
      sy = -sx;
    }  // local x = sn·y, local y = −sn·x
  }
};

struct Hit {
  float t = 0;
  float lx = 0, ly = 0, lz = 0;  // hit point in the primitive's local frame
  float nx = 0, ny = 0, nz = 0;  // local normal (not normalised for ellipsoids)
  uint8_t face = 0;              // box: 0 = ±x, 1 = ±y, 2 = ±z; cylinder: 0 side, 2 cap
};

// A ray in a primitive's local frame (yaw only): origin and direction.
struct LocalRay {
  float ox, oy, oz, dx, dy, dz;
};

inline bool intersectPlane(const Primitive& p, const float o[3], const float d[3],
                           const float inv_d[3], float t_min, float t_max, Hit& h) {
  if (std::abs(d[2]) < 1e-9f) return false;
  const float t = (p.cz - o[2]) * inv_d[2];
  if (t <= t_min || t >= t_max) return false;
  h.t = t;
  h.lx = o[0] + t * d[0];
  h.ly = o[1] + t * d[1];
  h.lz = p.cz;
  h.nx = 0;
  h.ny = 0;
  h.nz = p.up;
  h.face = 2;
  return true;
}

inline bool intersectBox(const Primitive& p, const LocalRay& r, const float inv_d[3], float t_min,
                         float t_max, Hit& h) {
  float t0 = t_min, t1 = t_max;
  int axis = -1;
  const float os[3] = {r.ox, r.oy, r.oz}, ds[3] = {r.dx, r.dy, r.dz}, hs[3] = {p.hx, p.hy, p.hz};
  float invs[3];
  if (p.aligned) {  // walls and most furniture: no division per ray
    invs[0] = p.sx * (p.swap_xy ? inv_d[1] : inv_d[0]);
    invs[1] = p.sy * (p.swap_xy ? inv_d[0] : inv_d[1]);
    invs[2] = inv_d[2];
  } else {
    invs[0] = 1.0f / r.dx;
    invs[1] = 1.0f / r.dy;
    invs[2] = inv_d[2];
  }
  for (int a = 0; a < 3; ++a) {
    if (std::abs(ds[a]) < 1e-12f) {
      if (os[a] < -hs[a] || os[a] > hs[a]) return false;
      continue;
    }
    const float inv = invs[a];
    float ta = (-hs[a] - os[a]) * inv, tb = (hs[a] - os[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      axis = a;
    }
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  if (axis < 0) return false;  // origin inside the box
  h.t = t0;
  h.lx = r.ox + t0 * r.dx;
  h.ly = r.oy + t0 * r.dy;
  h.lz = r.oz + t0 * r.dz;
  h.nx = h.ny = h.nz = 0;
  const float sgn = ds[axis] > 0 ? -1.f : 1.f;
  (axis == 0 ? h.nx : axis == 1 ? h.ny : h.nz) = sgn;
  h.face = static_cast<uint8_t>(axis);
  return true;
}

inline bool intersectCylinder(const Primitive& p, const LocalRay& r, const float inv_d[3],
                              float t_min, float t_max, Hit& h) {
  // Scale x, y so the cross-section is the unit circle.
  const float ax = r.ox * p.ihx, ay = r.oy * p.ihy, bx = r.dx * p.ihx, by = r.dy * p.ihy;
  float best = t_max;
  bool hit = false;
  const float A = bx * bx + by * by;
  if (A > 1e-12f) {
    const float B = ax * bx + ay * by, C = ax * ax + ay * ay - 1;
    const float disc = B * B - A * C;
    if (disc >= 0) {
      const float t = (-B - std::sqrt(disc)) / A;
      if (t > t_min && t < best) {
        const float z = r.oz + t * r.dz;
        if (z >= -p.hz && z <= p.hz) {
          best = t;
          hit = true;
          h.face = 0;
          const float hx = ax + t * bx, hy = ay + t * by;
          h.nx = hx * p.ihx;
          h.ny = hy * p.ihy;
          h.nz = 0;
        }
      }
    }
  }
  if (std::abs(r.dz) > 1e-12f) {  // caps
    const float zc = r.dz > 0 ? -p.hz : p.hz;
    const float t = (zc - r.oz) * inv_d[2];
    if (t > t_min && t < best) {
      const float x = ax + t * bx, y = ay + t * by;
      if (x * x + y * y <= 1) {
        best = t;
        hit = true;
        h.face = 2;
        h.nx = 0;
        h.ny = 0;
        h.nz = r.dz > 0 ? -1.f : 1.f;
      }
    }
  }
  if (!hit) return false;
  h.t = best;
  h.lx = r.ox + best * r.dx;
  h.ly = r.oy + best * r.dy;
  h.lz = r.oz + best * r.dz;
  return true;
}

inline bool intersectEllipsoid(const Primitive& p, const LocalRay& r, float t_min, float t_max,
                               Hit& h) {
  const float ax = r.ox * p.ihx, ay = r.oy * p.ihy, az = r.oz * p.ihz;
  const float bx = r.dx * p.ihx, by = r.dy * p.ihy, bz = r.dz * p.ihz;
  const float A = bx * bx + by * by + bz * bz, B = ax * bx + ay * by + az * bz,
              C = ax * ax + ay * ay + az * az - 1;
  const float disc = B * B - A * C;
  if (disc < 0) return false;
  const float t = (-B - std::sqrt(disc)) / A;
  if (t <= t_min || t >= t_max) return false;
  h.t = t;
  h.lx = r.ox + t * r.dx;
  h.ly = r.oy + t * r.dy;
  h.lz = r.oz + t * r.dz;
  h.nx = h.lx * p.ihx * p.ihx;
  h.ny = h.ly * p.ihy * p.ihy;
  h.nz = h.lz * p.ihz * p.ihz;
  h.face = 0;
  return true;
}

// Ray o + t·d (world frame), t in (t_min, t_max); inv_d = 1/d per axis (may be ±inf).
// Returns true and the nearest hit.
inline bool intersect(const Primitive& p, const float o[3], const float d[3], const float inv_d[3],
                      float t_min, float t_max, Hit& h) {
  if (p.shape == Shape::Plane) return intersectPlane(p, o, d, inv_d, t_min, t_max, h);
  // To the local frame (yaw only).
  const float ox = o[0] - p.cx, oy = o[1] - p.cy, oz = o[2] - p.cz;
  const LocalRay r{p.cs * ox + p.sn * oy,     -p.sn * ox + p.cs * oy,     oz,
                   p.cs * d[0] + p.sn * d[1], -p.sn * d[0] + p.cs * d[1], d[2]};
  if (p.shape == Shape::Box) return intersectBox(p, r, inv_d, t_min, t_max, h);
  if (p.shape == Shape::Cylinder) return intersectCylinder(p, r, inv_d, t_min, t_max, h);
  return intersectEllipsoid(p, r, t_min, t_max, h);
}

// Local direction → world (yaw only).
inline void localToWorldDir(const Primitive& p, float lx, float ly, float lz, float out[3]) {
  out[0] = p.cs * lx - p.sn * ly;
  out[1] = p.sn * lx + p.cs * ly;
  out[2] = lz;
}

}  // namespace heed::robot::sim
