#pragma once
// SceneRenderer: per-pixel ray caster of a list of primitives (planes, boxes, vertical
// elliptic cylinders, ellipsoids) with per-frame screen-tile culling, mip-mapped bilinear
// textures, ambient + directional light, sensor noise, and the ground-truth buffers (depth,
// person ids, per-person visible / unoccluded / face pixel counts). Not thread-safe: one
// render at a time (SimWorld serialises them).
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "robot/sim/primitive.h"
#include "robot/sim/scenario.h"
#include "robot/sim/texture.h"

namespace heed::robot::sim {

struct RenderMaterial {
  Eigen::Vector3f bgr{0.7f, 0.7f, 0.7f}, bgr2{0.2f, 0.2f, 0.2f};
  Pattern pattern = Pattern::Plain;
  float pattern_scale = 0.08f;
  int texture = -1;            // index into the renderer's textures
  float texels_per_m = 256.f;  // texture density
  float contrast = 1.f;        // 1 = texture as is, smaller = subtle (cloth weave)
  // A band of another colour at the bottom of the part (shoes, hands, trousers under a shirt).
  Eigen::Vector3f band_bgr{0, 0, 0};
  float band_height = 0;  // m from the bottom of the primitive
  // Heads: face photo on the front, hair on the back and top, skin elsewhere.
  bool head = false;
  int face_texture = -1;
  bool face_flip = false;
  Eigen::Vector3f tint{1, 1, 1}, hair_bgr{0.1f, 0.1f, 0.1f}, skin_bgr{0.5f, 0.6f, 0.8f};
};

struct RenderView {
  Eigen::Matrix3f rotation;  // camera optical frame → world
  Eigen::Vector3f origin;    // optical centre in world
  float fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

struct RenderLight {
  float ambient = 0.55f, directional = 0.5f;
  Eigen::Vector3f direction{0, 0, 1};  // towards the light, unit
  float brightness = 1.f;
};

struct RenderOutput {
  cv::Mat bgr;    // CV_8UC3
  cv::Mat depth;  // CV_32FC1 optical depth (m), 0 = nothing hit (only if truth requested)
  cv::Mat ids;    // CV_8UC1 0 = scenery, 1 + person (only if truth requested)
  std::vector<int> visible, unoccluded, face_visible, face_unoccluded;  // per person
};

class SceneRenderer {
 public:
  int addTexture(Texture t);
  int addMaterial(const RenderMaterial& m);
  const Texture& texture(int i) const { return textures_[i]; }
  RenderMaterial& material(int i) { return materials_[i]; }

  // Renders; noise (grey levels sigma) is drawn from a table at an offset given by noise_seed.
  void render(const std::vector<Primitive>& prims, const RenderView& view, const RenderLight& light,
              int people, bool truth, float noise, uint64_t noise_seed, RenderOutput& out);

 private:
  void shade(const Primitive& p, const struct Hit& h, const float d[3], float t, float fx,
             const RenderLight& light, float out[3]) const;
  void headBase(const RenderMaterial& m, const Primitive& p, const struct Hit& h, float footprint,
                float base[3], bool& photo) const;
  void surfaceBase(const RenderMaterial& m, const Primitive& p, const struct Hit& h, float wz,
                   float footprint, float base[3]) const;
  void prepare(const RenderView& view, int people, bool truth, RenderOutput& out);
  void subsampled(const std::vector<Primitive>& prims, const std::vector<int>& list,
                  const float o[3], const Eigen::Vector3f& dv, const RenderView& view,
                  const RenderLight& light, float c[3]) const;
  static void recordTruth(const std::vector<Primitive>& prims, int u, int v, int bi, float best,
                          const struct Hit& bh, uint64_t seen, uint64_t face_seen, int people,
                          RenderOutput& out);
  void cull(const std::vector<Primitive>& prims, const RenderView& view);

  std::vector<Texture> textures_;
  std::vector<RenderMaterial> materials_;
  std::vector<float> noise_table_;
  // Per-frame tile lists.
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::vector<int>> tiles_;
  std::vector<Eigen::Vector3f> col_dirs_, row_dirs_;
};

}  // namespace heed::robot::sim
