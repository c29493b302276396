#include "robot/sim/scene_builder.h"

#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

namespace heed::robot::sim {
namespace {

Eigen::Vector3f bgr(const Eigen::Vector3f& rgb) { return {rgb.z(), rgb.y(), rgb.x()}; }

Primitive makePrim(Shape shape, float cx, float cy, float cz, float yaw, float hx, float hy,
                   float hz, int16_t material, int16_t person = -1, Part part = Part::Static) {
  Primitive p;
  p.shape = shape;
  p.cx = cx;
  p.cy = cy;
  p.cz = cz;
  p.cs = std::cos(yaw);
  p.sn = std::sin(yaw);
  p.hx = hx;
  p.hy = hy;
  p.hz = hz;
  p.material = material;
  p.person = person;
  p.part = part;
  p.finish();
  return p;
}

// A fine random weave: gives plain clothes and hair the small texture real fabric has, so
// that stereo matching finds something on them.
Texture clothTexture() {
  cv::Mat n(256, 256, CV_32FC1);
  cv::RNG rng(7);
  rng.fill(n, cv::RNG::NORMAL, 0.5, 0.25);
  // Blur a 3×3 tiling and keep the middle, so the weave wraps without seams.
  auto wrapBlur = [](const cv::Mat& m, double sigma) {
    cv::Mat big, out;
    cv::repeat(m, 3, 3, big);
    cv::GaussianBlur(big, out, cv::Size(0, 0), sigma, sigma);
    return cv::Mat(out(cv::Rect(m.cols, m.rows, m.cols, m.rows)).clone());
  };
  cv::Mat fine = wrapBlur(n, 1.2), coarse = wrapBlur(n, 6);
  n = 0.5 + 1.6 * (fine - 0.5) + 2.0 * (coarse - 0.5);
  cv::Mat u8;
  n.convertTo(u8, CV_8UC1, 255.0);
  cv::Mat c;
  cv::cvtColor(u8, c, cv::COLOR_GRAY2BGR);
  return Texture::fromImage(c);
}

}  // namespace

BodyDims bodyDims(const PersonSpec& p) {
  BodyDims b;
  b.height = p.height;
  b.s = p.height / 1.75;
  b.w = p.width;
  b.head_rz = 0.12 * b.s;
  b.head_rx = 0.10 * b.s;
  b.head_ry = 0.078 * b.s;
  b.head_cz = p.height - b.head_rz;
  b.face_top = b.head_cz + 0.633 * b.head_rz;
  b.face_chin = b.head_cz - 0.88 * b.head_rz;
  return b;
}

// Textures loaded once per path, and renderer materials made from the scenario's.
class SceneBuilder::Materials {
 public:
  Materials(const Scenario& sc, SceneRenderer& r)
      : sc_(sc), r_(r), cloth_(r.addTexture(clothTexture())) {}
  SceneRenderer& renderer() { return r_; }
  int cloth() const { return cloth_; }

  core::Result<int> texture(const std::string& path) {
    if (path.empty()) return -1;
    if (auto it = textures_.find(path); it != textures_.end()) return it->second;
    auto t = Texture::load(path);
    if (!t) return core::makeError(sc_.file + ": " + t.message());
    const int i = r_.addTexture(std::move(*t));
    textures_[path] = i;
    return i;
  }

  // A material without a texture gets the cloth weave at `contrast_if_none`.
  core::Result<int16_t> material(const Material& m, float contrast_if_none) {
    RenderMaterial rm;
    rm.bgr = bgr(m.color);
    rm.bgr2 = bgr(m.color2);
    rm.pattern = m.pattern;
    rm.pattern_scale = static_cast<float>(m.pattern_scale);
    auto t = texture(m.texture);
    if (!t) return t.error();
    if (*t >= 0) {
      rm.texture = *t;
      rm.texels_per_m = static_cast<float>(r_.texture(*t).width() / m.texture_scale);
      rm.contrast = 1.f;
    } else {
      rm.texture = cloth_;
      rm.texels_per_m = 256.f / 0.25f;
      rm.contrast = contrast_if_none;
    }
    return static_cast<int16_t>(r_.addMaterial(rm));
  }

 private:
  const Scenario& sc_;
  SceneRenderer& r_;
  int cloth_;
  std::map<std::string, int> textures_;
};

// Floor, ceiling and walls.
core::Status SceneBuilder::addRoom(const Scenario& sc, Materials& mk) {
  auto floor = mk.material(sc.floor, 0.5f);
  if (!floor) return floor.error();
  Primitive fp = makePrim(Shape::Plane, 0, 0, 0, 0, 0, 0, 0, *floor);
  fp.up = 1;
  scenery_.push_back(fp);
  scenery_names_.push_back("floor");
  auto ceil = mk.material(sc.ceiling, 0.3f);
  if (!ceil) return ceil.error();
  Primitive cp =
      makePrim(Shape::Plane, 0, 0, static_cast<float>(sc.ceiling_height), 0, 0, 0, 0, *ceil);
  cp.up = -1;
  scenery_.push_back(cp);
  scenery_names_.push_back("ceiling");
  for (const auto& w : sc.walls) {
    auto m = mk.material(w.material, 0.4f);
    if (!m) return m.error();
    const Eigen::Vector2d c = (w.a + w.b) / 2, d = w.b - w.a;
    scenery_.push_back(makePrim(Shape::Box, c.x(), c.y(), w.height / 2, std::atan2(d.y(), d.x()),
                                d.norm() / 2, w.thickness / 2, w.height / 2, *m));
    scenery_names_.push_back("wall '" + w.name + "'");
  }
  return {};
}

// A box, or a coat stand (a long coat and a hat hanging on it: human-sized, but no face).
core::Status SceneBuilder::addBox(const BoxSpec& b, Materials& mk) {
  auto m = mk.material(b.material, 0.4f);
  if (!m) return m.error();
  const float x = b.center.x(), y = b.center.y(), yaw = b.yaw;
  if (b.kind != "coatstand") {
    scenery_.push_back(makePrim(Shape::Box, x, y, b.z0 + b.size.z() / 2, yaw, b.size.x() / 2,
                                b.size.y() / 2, b.size.z() / 2, *m));
    scenery_names_.push_back(b.kind + " '" + b.name + "'");
    return {};
  }
  const float h = b.size.z();
  Material coat = b.material;
  coat.color = {0.25f, 0.28f, 0.3f};
  auto mc = mk.material(coat, 0.6f);
  if (!mc) return mc.error();
  scenery_.push_back(makePrim(Shape::Cylinder, x, y, 0.015f, yaw, 0.22f, 0.22f, 0.015f, *m));
  scenery_.push_back(makePrim(Shape::Cylinder, x, y, h / 2, yaw, 0.025f, 0.025f, h / 2, *m));
  scenery_.push_back(makePrim(Shape::Cylinder, x, y, 0.55f * h, yaw, 0.13f, 0.22f, 0.28f * h, *mc));
  scenery_.push_back(makePrim(Shape::Ellipsoid, x, y, h - 0.06f, yaw, 0.14f, 0.14f, 0.07f, *mc));
  scenery_names_.resize(scenery_.size(), b.kind + " '" + b.name + "'");
  return {};
}

// A person's materials: clothes from the scenario, skin sampled from the face photo.
core::Result<SceneBuilder::PersonMaterials> SceneBuilder::personMaterials(const PersonSpec& p,
                                                                          Materials& mk) {
  SceneRenderer& r = mk.renderer();
  PersonMaterials pm{};
  auto shirt = mk.material(p.shirt, 0.45f);
  auto pants = mk.material(p.pants, 0.45f);
  if (!shirt) return shirt.error();
  if (!pants) return pants.error();
  auto face = mk.texture(p.face);
  if (!face) return face.error();
  // Skin from the middle of the face photo (cheeks and nose), tinted like the face.
  const cv::Mat& f0 = r.texture(*face).level(0);
  const cv::Scalar sk = cv::mean(
      f0(cv::Rect(f0.cols * 3 / 10, f0.rows * 4 / 10, f0.cols * 4 / 10, f0.rows * 2 / 10)));
  const Eigen::Vector3f tint = bgr(p.face_tint);
  const Eigen::Vector3f skin(sk[0] * tint.x(), sk[1] * tint.y(), sk[2] * tint.z());
  RenderMaterial legs = r.material(*pants);
  legs.band_bgr = bgr(p.shoes);
  legs.band_height = 0.08f;
  pm.legs = static_cast<int16_t>(r.addMaterial(legs));
  RenderMaterial torso = r.material(*shirt);
  torso.band_bgr = r.material(*pants).bgr;
  torso.band_height = 0.07f;
  pm.torso = static_cast<int16_t>(r.addMaterial(torso));
  pm.shoulders = *shirt;
  RenderMaterial arms = r.material(*shirt);
  arms.band_bgr = skin;
  arms.band_height = 0.09f;
  pm.arms = static_cast<int16_t>(r.addMaterial(arms));
  RenderMaterial neck;
  neck.bgr = skin * 0.85f;  // in the shadow of the chin
  neck.texture = mk.cloth();
  neck.texels_per_m = 1024.f;
  neck.contrast = 0.08f;
  pm.neck = static_cast<int16_t>(r.addMaterial(neck));
  RenderMaterial head;
  head.head = true;
  head.face_texture = *face;
  head.face_flip = p.face_flip;
  head.tint = tint;
  head.hair_bgr = bgr(p.hair);
  head.skin_bgr = skin;
  head.texture = mk.cloth();
  head.texels_per_m = 2048.f;
  head.contrast = 0.5f;
  pm.head = static_cast<int16_t>(r.addMaterial(head));
  return pm;
}

core::Status SceneBuilder::build(const Scenario& sc, SceneRenderer& r) {
  Materials mk(sc, r);
  scenery_.clear();
  scenery_names_.clear();
  if (auto st = addRoom(sc, mk); !st) return st;
  for (const auto& b : sc.boxes)
    if (auto st = addBox(b, mk); !st) return st;
  people_.clear();
  for (const auto& p : sc.people) {
    auto pm = personMaterials(p, mk);
    if (!pm) return pm.error();
    people_.push_back(*pm);
  }
  return {};
}

void SceneBuilder::addPerson(int id, const PersonSpec& spec, const PersonState& st,
                             std::vector<Primitive>& out) const {
  if (!st.present) return;
  const PersonMaterials& m = people_[id];
  const BodyDims b = bodyDims(spec);
  const float s = b.s, w = b.w, h = spec.height;
  const float yaw = st.body_yaw, c = std::cos(yaw), sn = std::sin(yaw);
  const float x = st.pos.x(), y = st.pos.y();
  const int16_t pid = static_cast<int16_t>(id);
  auto at = [&](float fwd, float left, float& ox, float& oy) {
    ox = x + c * fwd - sn * left;
    oy = y + sn * fwd + c * left;
  };
  const float swing = std::sin(st.phase);
  const float leg_top = 0.48f * h;
  for (int side = -1; side <= 1; side += 2) {
    float lx, ly;
    at(0.13f * s * swing * side, side * 0.09f * s * w, lx, ly);
    out.push_back(makePrim(Shape::Cylinder, lx, ly, leg_top / 2, yaw, 0.075f * s, 0.07f * s * w,
                           leg_top / 2, m.legs, pid, Part::Leg));
  }
  const float t0 = 0.46f * h, t1 = 0.795f * h;
  out.push_back(makePrim(Shape::Cylinder, x, y, (t0 + t1) / 2, yaw, 0.115f * s * w, 0.16f * s * w,
                         (t1 - t0) / 2, m.torso, pid, Part::Torso));
  out.push_back(makePrim(Shape::Ellipsoid, x, y, t1, yaw, 0.115f * s * w, 0.2f * s * w, 0.075f * s,
                         m.shoulders, pid, Part::Shoulders));
  const float a0 = 0.45f * h, a1 = 0.79f * h;
  for (int side = -1; side <= 1; side += 2) {
    float ax, ay;
    at(-0.09f * s * swing * side, side * (0.16f * s * w + 0.047f * s), ax, ay);
    out.push_back(makePrim(Shape::Cylinder, ax, ay, (a0 + a1) / 2, yaw, 0.048f * s, 0.042f * s,
                           (a1 - a0) / 2, m.arms, pid, Part::Arm));
  }
  // The neck ends inside the head, narrower than the jaw so that it never covers the chin.
  const float n1 = static_cast<float>(b.head_cz - 0.75 * b.head_rz);
  out.push_back(makePrim(Shape::Cylinder, x, y, (t1 + n1) / 2, yaw, 0.042f * s, 0.048f * s,
                         (n1 - t1) / 2, m.neck, pid, Part::Neck));
  out.push_back(makePrim(Shape::Ellipsoid, x, y, static_cast<float>(b.head_cz),
                         static_cast<float>(st.head_yaw), static_cast<float>(b.head_rx),
                         static_cast<float>(b.head_ry), static_cast<float>(b.head_rz), m.head, pid,
                         Part::Head));
  out.back().pitch = static_cast<float>(st.head_pitch);
}

}  // namespace heed::robot::sim
