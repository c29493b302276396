// SimWorld's camera: renders the left (or colour) view with ground truth, the right view of
// the stereo pair, or the depth image of RGB-D mode.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>

#include "robot/sim/person_script.h"
#include "robot/sim/scene_builder.h"
#include "robot/sim/scene_renderer.h"
#include "robot/sim/sim_world.h"
#include "robot/sim/world_state.h"

namespace heed::robot::sim {

namespace {
constexpr double kPi = std::numbers::pi;

core::PinholeIntrinsics intrinsicsOf(const CameraSpec& c) {
  core::PinholeIntrinsics k;
  k.width = c.width;
  k.height = c.height;
  k.fx = k.fy = 0.5 * c.width / std::tan(0.5 * c.hfov);
  k.cx = 0.5 * (c.width - 1);
  k.cy = 0.5 * (c.height - 1);
  return k;
}

double brightnessAt(const LightSpec& l, double t) {
  double f = 1;
  for (const auto& c : l.changes) {
    if (t >= c.time + c.ramp)
      f *= c.factor;
    else if (t > c.time)
      f *= 1 + (c.factor - 1) * (t - c.time) / c.ramp;
  }
  return f;
}

uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL + (a << 6) + (a >> 2));
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  return x;
}
}  // namespace

// The world state a frame needs, copied under the state lock.
struct FrameSnapshot {
  std::vector<Primitive> prims;
  WorldTruth truth;
  std::vector<PersonState> people;
  uint64_t frame = 0;
};

core::StereoCalibration SimWorld::stereoCalibration(const CameraSpec& camera) {
  core::StereoCalibration s;
  s.left = intrinsicsOf(camera);
  s.baseline = camera.baseline;
  s.doffs = 0;
  return s;
}

core::RgbdCalibration SimWorld::rgbdCalibration(const CameraSpec& camera) {
  core::RgbdCalibration r;
  r.intrinsics = intrinsicsOf(camera);
  r.depth_scale = 0.001;
  return r;
}

namespace {

RenderView renderViewOf(const core::PinholeIntrinsics& k, const Eigen::Isometry3d& cam) {
  RenderView view;
  view.rotation = cam.linear().cast<float>();
  view.origin = cam.translation().cast<float>();
  view.fx = static_cast<float>(k.fx);
  view.fy = static_cast<float>(k.fy);
  view.cx = static_cast<float>(k.cx);
  view.cy = static_cast<float>(k.cy);
  view.width = k.width;
  view.height = k.height;
  return view;
}

RenderLight lightAt(const LightSpec& l, double stamp) {
  RenderLight light;
  light.ambient = static_cast<float>(l.ambient);
  light.directional = static_cast<float>(l.directional);
  const double az = l.azimuth, el = l.elevation;
  light.direction =
      Eigen::Vector3f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  light.brightness = static_cast<float>(brightnessAt(l, stamp));
  return light;
}

// The RGB-D sensor's depth image from the rendered optical depth: nothing beyond depth_max,
// noise growing with the square of the depth, in metres (float) or millimetres (16 bit).
cv::Mat depthImage(const cv::Mat& optical, const CameraSpec& camera, uint64_t seed) {
  cv::Mat noise(optical.rows, optical.cols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat depth(optical.rows, optical.cols, camera.depth_float ? CV_32FC1 : CV_16UC1);
  for (int v = 0; v < optical.rows; ++v) {
    const float* z = optical.ptr<float>(v);
    const float* n = noise.ptr<float>(v);
    for (int u = 0; u < optical.cols; ++u) {
      float d = z[u];
      if (d <= 0.f || d > camera.depth_max)
        d = 0.f;
      else
        d = std::max(0.f, d + static_cast<float>(camera.depth_noise) * d * d * n[u]);
      if (camera.depth_float)
        depth.ptr<float>(v)[u] = d;
      else
        depth.ptr<uint16_t>(v)[u] =
            static_cast<uint16_t>(std::clamp(std::lround(d * 1000.f), 0L, 65535L));
    }
  }
  return depth;
}

// Per person, the box of the pixels that show them (x = column, y = row; empty if none).
std::vector<cv::Rect> personBoxes(const cv::Mat& ids, int people) {
  std::vector<int> x0(people, ids.cols), y0(people, ids.rows), x1(people, -1), y1(people, -1);
  for (int v = 0; v < ids.rows; ++v) {
    const uint8_t* id = ids.ptr<uint8_t>(v);
    for (int u = 0; u < ids.cols; ++u) {
      if (!id[u]) continue;
      const int p = id[u] - 1;
      x0[p] = std::min(x0[p], u);
      x1[p] = std::max(x1[p], u);
      y0[p] = std::min(y0[p], v);
      y1[p] = std::max(y1[p], v);
    }
  }
  std::vector<cv::Rect> boxes(static_cast<size_t>(people));
  for (int i = 0; i < people; ++i)
    if (x1[i] >= 0) boxes[size_t(i)] = cv::Rect(x0[i], y0[i], x1[i] - x0[i] + 1, y1[i] - y0[i] + 1);
  return boxes;
}

// The face's box in the image (the front of the head, forehead to chin); false if a corner
// is behind the camera.
bool faceBox(const PersonState& ps, const BodyDims& b, const Eigen::Isometry3d& to_cam,
             const core::PinholeIntrinsics& k, cv::Rect& box) {
  const Eigen::Vector3d head(ps.pos.x(), ps.pos.y(), b.head_cz);
  const Eigen::Vector3d fwd(std::cos(ps.head_yaw), std::sin(ps.head_yaw), 0);
  const Eigen::Vector3d left_dir(-fwd.y(), fwd.x(), 0);
  const Eigen::Vector3d front = head + fwd * b.head_rx * 0.9;
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  bool ok = true;
  for (double sy : {-1.0, 1.0})
    for (double z : {b.face_top, b.face_chin}) {
      Eigen::Vector3d w = front + left_dir * sy * b.head_ry;
      w.z() = z;
      const Eigen::Vector3d q = to_cam * w;
      if (q.z() < 0.05) {
        ok = false;
        continue;
      }
      const double u = k.fx * q.x() / q.z() + k.cx, vv = k.fy * q.y() / q.z() + k.cy;
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, vv);
      vmax = std::max(vmax, vv);
    }
  if (ok)
    box =
        cv::Rect(cv::Point(static_cast<int>(std::floor(umin)), static_cast<int>(std::floor(vmin))),
                 cv::Point(static_cast<int>(std::ceil(umax)), static_cast<int>(std::ceil(vmax))));
  return ok;
}

// What the camera shows of person i: pixels, box, distance, face size, box and visibility.
// `to_cam` is cam.inverse(), computed once per frame.
PersonView personView(int i, const RenderOutput& left, const cv::Rect& bbox, const PersonState& ps,
                      const PersonSpec& spec, const core::PinholeIntrinsics& k,
                      const Eigen::Isometry3d& cam, const Eigen::Isometry3d& to_cam) {
  PersonView pv;
  pv.id = i;
  pv.visible_pixels = left.visible[i];
  pv.unoccluded_pixels = left.unoccluded[i];
  pv.visible_fraction =
      pv.unoccluded_pixels > 0 ? double(pv.visible_pixels) / pv.unoccluded_pixels : 0.0;
  pv.in_view = pv.visible_pixels > 0;
  pv.bbox = bbox;
  if (!ps.present) return pv;
  const BodyDims b = bodyDims(spec);
  const Eigen::Vector3d head(ps.pos.x(), ps.pos.y(), b.head_cz);
  const Eigen::Vector3d hc = to_cam * head;
  pv.camera_distance = hc.z();
  if (hc.z() <= 0.05) return pv;
  pv.face_size_px = 0.15 * k.fx / hc.z();
  faceBox(ps, b, to_cam, k, pv.face_box);
  const Eigen::Vector3d to_c = cam.translation() - head;
  const double off =
      std::abs(std::remainder(std::atan2(to_c.y(), to_c.x()) - ps.head_yaw, 2 * kPi));
  pv.face_visible = off < kPi / 4 && left.face_unoccluded[i] > 0 &&
                    left.face_visible[i] * 2 >= left.face_unoccluded[i];
  return pv;
}

}  // namespace

core::Result<RenderedFrame> SimWorld::render(const CameraSpec& camera) {
  if (auto st = camera.validate(); !st) return core::makeError("sim camera: " + st.message());
  if (scenario_.people.size() > 64)
    return core::makeError("sim camera: at most 64 people can be rendered");
  FrameSnapshot snap;
  {
    std::lock_guard lock(mutex_);
    snap.prims = state_->builder.scenery();
    for (size_t i = 0; i < state_->scripts.size(); ++i) {
      state_->builder.addPerson(static_cast<int>(i), scenario_.people[i],
                                state_->scripts[i].state(), snap.prims);
      snap.people.push_back(state_->scripts[i].state());
    }
    snap.truth = truthLocked();
    snap.frame = state_->frames++;
  }
  const WorldTruth& wt = snap.truth;
  const core::PinholeIntrinsics k = intrinsicsOf(camera);
  const Eigen::Isometry3d cam =
      core::baseToOdom(wt.robot_pose) * core::cameraToBase(camera.mount, wt.ptu);
  const RenderView view = renderViewOf(k, cam);
  const RenderLight light = lightAt(scenario_.light, wt.stamp);
  const int people = static_cast<int>(scenario_.people.size());

  RenderedFrame rf;
  core::SensorFrame& f = rf.frame;
  f.stamp = wt.stamp;
  f.ptu = wt.ptu;
  f.odom_pose = wt.odom_pose;
  FrameTruth& ft = rf.truth;
  ft.world = wt;
  std::lock_guard lock(render_mutex_);
  RenderOutput left;
  const uint64_t nseed = mix(seed_, snap.frame * 4 + 1);
  renderer_->render(snap.prims, view, light, people, true, static_cast<float>(camera.noise), nseed,
                    left);
  if (!camera.rgbd) {
    RenderOutput right;
    RenderView rv = view;
    rv.origin += view.rotation.col(0) * static_cast<float>(camera.baseline);
    renderer_->render(snap.prims, rv, light, people, false, static_cast<float>(camera.noise),
                      mix(seed_, snap.frame * 4 + 2), right);
    f.kind = core::FrameKind::Stereo;
    f.left = left.bgr;
    f.right = right.bgr;
    f.stereo = stereoCalibration(camera);
  } else {
    f.kind = core::FrameKind::Rgbd;
    f.color = left.bgr;
    f.rgbd = rgbdCalibration(camera);
    f.depth = depthImage(left.depth, camera, mix(seed_, snap.frame * 4 + 3));
  }
  ft.depth = left.depth;
  ft.ids = left.ids;
  const std::vector<cv::Rect> boxes = personBoxes(left.ids, people);
  const Eigen::Isometry3d to_cam = cam.inverse();
  for (int i = 0; i < people; ++i)
    ft.views.push_back(personView(i, left, boxes[size_t(i)], snap.people[size_t(i)],
                                  scenario_.people[size_t(i)], k, cam, to_cam));
  FrameTruth kept = ft;
  kept.depth.release();
  kept.ids.release();
  frame_truths_.push_back(std::move(kept));
  while (frame_truths_.size() > 64) frame_truths_.pop_front();
  return rf;
}

}  // namespace heed::robot::sim
