#include "robot/sim/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace heed::robot::sim {
namespace {
constexpr int kTile = 16;
constexpr float kNear = 0.02f, kFar = 100.f;
constexpr size_t kNoiseTable = 1 << 18;

// Normalised head coordinates with the face tilted by the head's pitch (x forward, z up).
inline void faceCoords(const Primitive& p, const Hit& h, float& xn, float& yn, float& zn) {
  const float x = h.lx / p.hx, z = h.lz / p.hz;
  const float c = std::cos(p.pitch), s = std::sin(p.pitch);
  xn = c * x + s * z;
  zn = -s * x + c * z;
  yn = h.ly / p.hy;
}
inline bool onFace(const Primitive& p, const Hit& h) {
  float xn, yn, zn;
  faceCoords(p, h, xn, yn, zn);
  return xn > 0.3f && zn < 0.633f && zn > -0.88f;
}
}  // namespace

int SceneRenderer::addTexture(Texture t) {
  textures_.push_back(std::move(t));
  return static_cast<int>(textures_.size()) - 1;
}

int SceneRenderer::addMaterial(const RenderMaterial& m) {
  materials_.push_back(m);
  return static_cast<int>(materials_.size()) - 1;
}

void SceneRenderer::cull(const std::vector<Primitive>& prims, const RenderView& view) {
  tiles_x_ = (view.width + kTile - 1) / kTile;
  tiles_y_ = (view.height + kTile - 1) / kTile;
  tiles_.assign(static_cast<size_t>(tiles_x_ * tiles_y_), {});
  const Eigen::Matrix3f rt = view.rotation.transpose();
  for (size_t i = 0; i < prims.size(); ++i) {
    const Primitive& p = prims[i];
    int u0 = 0, v0 = 0, u1 = view.width - 1, v1 = view.height - 1;
    if (p.shape != Shape::Plane) {
      const float ex = std::abs(p.cs) * p.hx + std::abs(p.sn) * p.hy;
      const float ey = std::abs(p.sn) * p.hx + std::abs(p.cs) * p.hy;
      // Bounds of the box clipped at the near plane: its corners in front plus the points
      // where its edges cross the near plane.
      Eigen::Vector3f q[8];
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3f w(p.cx + ((c & 1) ? ex : -ex), p.cy + ((c & 2) ? ey : -ey),
                                p.cz + ((c & 4) ? p.hz : -p.hz));
        q[c] = rt * (w - view.origin);
      }
      float umin = 1e9f, umax = -1e9f, vmin = 1e9f, vmax = -1e9f;
      int used = 0;
      auto add = [&](const Eigen::Vector3f& a) {
        const float u = view.fx * a.x() / a.z() + view.cx, v = view.fy * a.y() / a.z() + view.cy;
        umin = std::min(umin, u);
        umax = std::max(umax, u);
        vmin = std::min(vmin, v);
        vmax = std::max(vmax, v);
        ++used;
      };
      for (int c = 0; c < 8; ++c) {
        if (q[c].z() >= kNear) add(q[c]);
        for (int bit = 1; bit < 8; bit <<= 1) {
          const int e = c | bit;
          if (e == c) continue;
          const float za = q[c].z(), zb = q[e].z();
          if ((za < kNear) != (zb < kNear)) add(q[c] + (q[e] - q[c]) * ((kNear - za) / (zb - za)));
        }
      }
      if (used == 0) continue;
      if (umax < -1 || vmax < -1 || umin > view.width || vmin > view.height) continue;
      u0 = std::max(0, static_cast<int>(std::floor(std::max(umin, -2.f))) - 1);
      v0 = std::max(0, static_cast<int>(std::floor(std::max(vmin, -2.f))) - 1);
      u1 = std::min(view.width - 1,
                    static_cast<int>(std::ceil(std::min(umax, view.width + 2.f))) + 1);
      v1 = std::min(view.height - 1,
                    static_cast<int>(std::ceil(std::min(vmax, view.height + 2.f))) + 1);
    }
    for (int ty = v0 / kTile; ty <= v1 / kTile; ++ty)
      for (int tx = u0 / kTile; tx <= u1 / kTile; ++tx)
        tiles_[ty * tiles_x_ + tx].push_back(static_cast<int>(i));
  }
}

// The head's colour before lighting: the face photo (which carries its own shading: `photo`
// is set so that it is lit evenly), skin around it, or hair with the cloth weave.
void SceneRenderer::headBase(const RenderMaterial& m, const Primitive& p, const Hit& h,
                             float footprint, float base[3], bool& photo) const {
  float xn, yn, zn;
  faceCoords(p, h, xn, yn, zn);
  const float kTop = 0.633f, kChin = -0.88f;
  // Hair on the top, the sides above the ears and the back down to the nape (zn −0.7): seen
  // from behind, a head is hair with a bare nape and neck below it.
  bool hair = zn > 0.74f || (xn < -0.1f && zn > -0.7f) || (xn < 0.3f && zn > 0.35f);
  if (!hair && xn > 0.3f && m.face_texture >= 0) {
    const float v = (kTop - zn) / (kTop - kChin);
    if (v < 0) {
      hair = true;
    } else if (v <= 1) {
      const Texture& tex = textures_[m.face_texture];
      const float u = 0.5f + 0.5f * yn * (m.face_flip ? -1.f : 1.f);
      const float tpm = tex.width() / (2 * p.hy);
      tex.sampleBox(u * tex.width(), v * tex.height(), footprint * tpm, base, false);
      photo = true;
      base[0] *= m.tint.x();
      base[1] *= m.tint.y();
      base[2] *= m.tint.z();
    } else {
      base[0] = m.skin_bgr.x();
      base[1] = m.skin_bgr.y();
      base[2] = m.skin_bgr.z();
    }
  } else if (!hair) {
    base[0] = m.skin_bgr.x();
    base[1] = m.skin_bgr.y();
    base[2] = m.skin_bgr.z();
  }
  if (!hair) return;
  base[0] = m.hair_bgr.x();
  base[1] = m.hair_bgr.y();
  base[2] = m.hair_bgr.z();
  if (m.texture < 0) return;
  const Texture& tex = textures_[m.texture];
  float g[3];
  const float tpm = m.texels_per_m;
  tex.sample(std::atan2(h.ly, h.lx) * 0.1f * tpm, -h.lz * tpm, footprint * tpm, g);
  const float k = 1.f + m.contrast * (g[1] / tex.meanGrey() - 1.f);
  base[0] *= k;
  base[1] *= k;
  base[2] *= k;
}

// Any other surface's colour before lighting: band, stripes or checks, and its texture at
// the surface coordinates (m) of the hit.
void SceneRenderer::surfaceBase(const RenderMaterial& m, const Primitive& p, const Hit& h, float wz,
                                float footprint, float base[3]) const {
  float su = 0, sv = 0;
  switch (p.shape) {
    case Shape::Plane:
      su = h.lx;
      sv = h.ly;
      break;
    case Shape::Box:
      if (h.face == 0) {
        su = h.ly + p.cx + p.cy;
        sv = h.lz + p.cz;
      } else if (h.face == 1) {
        su = h.lx + p.cx - p.cy;
        sv = h.lz + p.cz;
      } else {
        su = h.lx + p.cx;
        sv = h.ly + p.cy;
      }
      break;
    default:
      su = std::atan2(h.ly / p.hy, h.lx / p.hx) * 0.5f * (p.hx + p.hy);
      sv = h.lz + p.cz;
      if (h.face == 2) {
        su = h.lx;
        sv = h.ly;
      }
      break;
  }
  if (m.band_height > 0 && h.lz < -p.hz + m.band_height) {
    base[0] = m.band_bgr.x();
    base[1] = m.band_bgr.y();
    base[2] = m.band_bgr.z();
  } else if (m.pattern == Pattern::Stripes || m.pattern == Pattern::Checks) {
    const float a = std::floor(wz / m.pattern_scale);
    float parity = std::fmod(std::abs(a), 2.f);
    if (m.pattern == Pattern::Checks)
      parity = std::fmod(std::abs(a + std::floor(su / m.pattern_scale)), 2.f);
    if (parity > 0.5f) {
      base[0] = m.bgr2.x();
      base[1] = m.bgr2.y();
      base[2] = m.bgr2.z();
    }
  }
  if (m.texture >= 0) {
    const Texture& tex = textures_[m.texture];
    float g[3];
    tex.sample(su * m.texels_per_m, -sv * m.texels_per_m, footprint * m.texels_per_m, g);
    const float mean = tex.meanGrey();
    for (int c = 0; c < 3; ++c) base[c] *= 1.f + m.contrast * (g[c] / mean - 1.f);
  }
}

void SceneRenderer::shade(const Primitive& p, const Hit& h, const float d[3], float t, float fx,
                          const RenderLight& light, float out[3]) const {
  const RenderMaterial& m = materials_[p.material];
  // World normal.
  float ln[3] = {h.nx, h.ny, h.nz};
  if (p.shape == Shape::Ellipsoid || p.shape == Shape::Cylinder) {  // gradients: normalise
    const float s = 1.0f / std::sqrt(ln[0] * ln[0] + ln[1] * ln[1] + ln[2] * ln[2] + 1e-20f);
    ln[0] *= s;
    ln[1] *= s;
    ln[2] *= s;
  }
  float n[3];
  if (p.shape == Shape::Plane) {
    n[0] = 0;
    n[1] = 0;
    n[2] = p.up;
  } else
    localToWorldDir(p, ln[0], ln[1], ln[2], n);
  const float dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const float cosv = std::abs(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / dl;
  const float footprint = t * dl / fx / std::max(0.3f, cosv);  // m of surface per pixel
  const float wz = h.lz + (p.shape == Shape::Plane ? 0.f : p.cz);

  float base[3] = {m.bgr.x(), m.bgr.y(), m.bgr.z()};
  bool photo = false;
  if (m.head)
    headBase(m, p, h, footprint, base, photo);
  else
    surfaceBase(m, p, h, wz, footprint, base);
  const float ndl = photo ? 0.5f
                          : std::max(0.f, n[0] * light.direction.x() + n[1] * light.direction.y() +
                                              n[2] * light.direction.z());
  const float l = light.brightness * (light.ambient + light.directional * ndl);
  for (int c = 0; c < 3; ++c) out[c] = base[c] * l;
}

// The noise table (once), the output images and the per-column / per-row ray directions.
void SceneRenderer::prepare(const RenderView& view, int people, bool truth, RenderOutput& out) {
  if (noise_table_.empty()) {
    std::mt19937_64 rng(12345);
    std::normal_distribution<float> g(0.f, 1.f);
    noise_table_.resize(kNoiseTable + 4096);
    for (auto& v : noise_table_) v = g(rng);
  }
  const int W = view.width, H = view.height;
  out.bgr.create(H, W, CV_8UC3);
  if (truth) {
    out.depth.create(H, W, CV_32FC1);
    out.ids.create(H, W, CV_8UC1);
  }
  out.visible.assign(people, 0);
  out.unoccluded.assign(people, 0);
  out.face_visible.assign(people, 0);
  out.face_unoccluded.assign(people, 0);
  // d(u, v) = R·((u − cx)/fx, (v − cy)/fy, 1) = col(u) + row(v); its optical z is 1, so the
  // ray parameter t is the optical-axis depth.
  col_dirs_.resize(W);
  row_dirs_.resize(H);
  for (int u = 0; u < W; ++u) col_dirs_[u] = view.rotation.col(0) * ((u - view.cx) / view.fx);
  for (int v = 0; v < H; ++v)
    row_dirs_[v] = view.rotation.col(1) * ((v - view.cy) / view.fy) + view.rotation.col(2);
}

// Small heads (under 30 px wide) are detailed at the pixel scale (face, hairline,
// silhouette): the pixel is integrated over 2×2 sub-rays as a camera pixel would.
void SceneRenderer::subsampled(const std::vector<Primitive>& prims, const std::vector<int>& list,
                               const float o[3], const Eigen::Vector3f& dv, const RenderView& view,
                               const RenderLight& light, float c[3]) const {
  c[0] = c[1] = c[2] = 0;
  for (float su : {-0.25f, 0.25f})
    for (float sv : {-0.25f, 0.25f}) {
      const Eigen::Vector3f ds =
          dv + view.rotation.col(0) * (su / view.fx) + view.rotation.col(1) * (sv / view.fy);
      const float sd[3] = {ds.x(), ds.y(), ds.z()};
      const float sinv[3] = {1.f / sd[0], 1.f / sd[1], 1.f / sd[2]};
      float sbest = kFar;
      int sbi = -1;
      Hit sh, th;
      for (int idx : list)
        if (intersect(prims[idx], o, sd, sinv, kNear, sbest, th)) {
          sbest = th.t;
          sbi = idx;
          sh = th;
        }
      float sc[3] = {0.02f, 0.02f, 0.02f};
      if (sbi >= 0) shade(prims[sbi], sh, sd, sbest, 2 * view.fx, light, sc);
      for (int ch = 0; ch < 3; ++ch) c[ch] += 0.25f * sc[ch];
    }
}

// Ground truth of one pixel: depth, person id, and which people it shows (visible) or would
// show without the others in front (unoccluded), for the body and for the face.
void SceneRenderer::recordTruth(const std::vector<Primitive>& prims, int u, int v, int bi,
                                float best, const Hit& bh, uint64_t seen, uint64_t face_seen,
                                int people, RenderOutput& out) {
  out.depth.at<float>(v, u) = bi >= 0 ? best : 0.f;
  int pid = bi >= 0 ? prims[bi].person : -1;
  out.ids.at<uint8_t>(v, u) = static_cast<uint8_t>(pid >= 0 && pid < 255 ? pid + 1 : 0);
  if (pid >= 0 && pid < people) {
    ++out.visible[pid];
    if (face_seen & (1ULL << pid) && prims[bi].part == Part::Head && onFace(prims[bi], bh))
      ++out.face_visible[pid];
  }
  for (int q = 0; q < people && seen; ++q) {
    if (seen & (1ULL << q)) ++out.unoccluded[q];
    if (face_seen & (1ULL << q)) ++out.face_unoccluded[q];
  }
}

void SceneRenderer::render(const std::vector<Primitive>& prims, const RenderView& view,
                           const RenderLight& light, int people, bool truth, float noise,
                           uint64_t noise_seed, RenderOutput& out) {
  prepare(view, people, truth, out);
  const int W = view.width, H = view.height;
  cull(prims, view);
  const float o[3] = {view.origin.x(), view.origin.y(), view.origin.z()};
  const size_t noise_off = static_cast<size_t>(noise_seed % kNoiseTable);
  const float* nt = noise_table_.data();
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::vector<int>& list = tiles_[ty * tiles_x_ + tx];
      const int ue = std::min(W, (tx + 1) * kTile), ve = std::min(H, (ty + 1) * kTile);
      for (int v = ty * kTile; v < ve; ++v) {
        uint8_t* row = out.bgr.ptr<uint8_t>(v);
        for (int u = tx * kTile; u < ue; ++u) {
          const Eigen::Vector3f dv = col_dirs_[u] + row_dirs_[v];
          const float d[3] = {dv.x(), dv.y(), dv.z()};
          const float inv_d[3] = {1.f / d[0], 1.f / d[1], 1.f / d[2]};
          float best = kFar;
          int bi = -1;
          Hit bh, h;
          uint64_t seen = 0, face_seen = 0;
          for (int idx : list) {
            const Primitive& p = prims[idx];
            const bool track = truth && p.person >= 0;
            if (!intersect(p, o, d, inv_d, kNear, track ? kFar : best, h)) continue;
            if (track) {
              seen |= 1ULL << p.person;
              if (p.part == Part::Head && onFace(p, h)) face_seen |= 1ULL << p.person;
            }
            if (h.t < best) {
              best = h.t;
              bi = idx;
              bh = h;
            }
          }
          float c[3] = {0.02f, 0.02f, 0.02f};
          if (bi >= 0 && prims[bi].part == Part::Head && 2 * prims[bi].hy * view.fx < 30.f * best)
            subsampled(prims, list, o, dv, view, light, c);
          else if (bi >= 0)
            shade(prims[bi], bh, d, best, view.fx, light, c);
          const size_t k = (static_cast<size_t>(v) * W + u) * 3;
          for (int ch = 0; ch < 3; ++ch) {
            const float val = c[ch] * 255.f + noise * nt[(noise_off + k + ch) & (kNoiseTable - 1)];
            row[u * 3 + ch] = static_cast<uint8_t>(std::clamp(val + 0.5f, 0.f, 255.f));
          }
          if (truth) recordTruth(prims, u, v, bi, best, bh, seen, face_seen, people, out);
        }
      }
    }
  }
}

}  // namespace heed::robot::sim
