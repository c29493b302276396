#include "app/bench/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "core/common/system_files.h"
#include "core/geometry/frames.h"

namespace heed::app::bench {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWallX = 7.0, kWallY = 4.0, kCeiling = 2.8;

inline std::uint32_t hash3(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  std::uint32_t h = seed * 0x9E3779B1u;
  h ^= static_cast<std::uint32_t>(x) * 0x85EBCA77u;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(y) * 0xC2B2AE3Du;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return h;
}

inline double cellNoise(double u, double v, double scale, std::uint32_t seed) {
  const auto x = static_cast<std::int32_t>(std::floor(u / scale));
  const auto y = static_cast<std::int32_t>(std::floor(v / scale));
  return (hash3(x, y, seed) & 0xFFFF) / 65535.0;
}

// World-anchored multi-scale blocky texture in [0, 1]: fine enough for SGBM at 5 m.
inline double texture(double u, double v, std::uint32_t seed) {
  return 0.5 * cellNoise(u, v, 0.02, seed) + 0.3 * cellNoise(u, v, 0.06, seed + 1) +
         0.2 * cellNoise(u, v, 0.2, seed + 2);
}

struct Column {  // a vertical cylinder part of a person
  double r, z0, z1;
  int part;  // 0 legs, 1 torso, 2 neck, 3 head
};
const Column kBody[] = {
    {0.16, 0.0, 0.86, 0}, {0.22, 0.86, 1.46, 1}, {0.06, 1.46, 1.52, 2}, {0.10, 1.52, 1.76, 3}};

struct Person {
  double x0, y0, vx, vy;
  cv::Vec3d torso, legs;
  std::uint32_t seed;
};

cv::Vec3b shade(const cv::Vec3d& base, double t) {
  const double k = 0.45 + 0.55 * t;
  return cv::Vec3b(cv::saturate_cast<uchar>(base[0] * k), cv::saturate_cast<uchar>(base[1] * k),
                   cv::saturate_cast<uchar>(base[2] * k));
}

cv::Mat loadFaceCrop(const std::string& path) {
  if (path.empty()) return {};
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty()) return {};
  cv::Rect face(img.cols / 4, img.rows / 5, img.cols / 2, img.rows / 2);
  cv::CascadeClassifier cascade;
  // Without the cascade the crop is a fixed box of the photo (the figures then differ).
  if (!cascade.load(core::kHaarFaceCascade.path)) {
    std::cerr << "synthetic scene: face cascade "
              << core::missingFileMessage(core::kHaarFaceCascade)
              << "; the face crop is a fixed box\n";
  } else {
    cv::Mat grey;
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Rect> faces;
    cascade.detectMultiScale(grey, faces, 1.1, 3, 0, cv::Size(40, 40));
    if (!faces.empty())
      face = *std::max_element(
          faces.begin(), faces.end(),
          [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  }
  // Hairline to chin, as on a head 0.24 m tall whose front 0.18 m shows the face.
  const int cx = face.x + face.width / 2, cy = face.y + face.height / 2;
  const int w = static_cast<int>(face.width * 1.05), h = static_cast<int>(face.height * 1.3);
  cv::Rect crop(cx - w / 2, cy - h / 2 + face.height / 20, w, h);
  crop &= cv::Rect(0, 0, img.cols, img.rows);
  return img(crop).clone();
}

class Renderer {
 public:
  Renderer(const SyntheticSceneOptions& o, const core::PinholeIntrinsics& k, cv::Mat face)
      : o_(o), k_(k), face_(std::move(face)) {
    core::CameraMount mount;
    mount.height = o.camera_height;
    cam_ = core::cameraToBase(mount, core::PtuAngles{});
  }

  // Renders one view from the camera shifted by `shift` m along its x axis.
  void render(const std::vector<Person>& people, double t, double shift, cv::Mat& bgr,
              cv::Mat* depth) const {
    bgr.create(k_.height, k_.width, CV_8UC3);
    if (depth) depth->create(k_.height, k_.width, CV_32FC1);
    const Eigen::Matrix3d R = cam_.linear();
    const Eigen::Vector3d O = cam_ * Eigen::Vector3d(shift, 0, 0);
    std::vector<Eigen::Vector2d> pos(people.size());
    for (std::size_t i = 0; i < people.size(); ++i)
      pos[i] = {people[i].x0 + people[i].vx * t, people[i].y0 + people[i].vy * t};
    for (int v = 0; v < k_.height; ++v) {
      auto* row = bgr.ptr<cv::Vec3b>(v);
      float* drow = depth ? depth->ptr<float>(v) : nullptr;
      for (int u = 0; u < k_.width; ++u) {
        const Eigen::Vector3d d = R * Eigen::Vector3d((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy, 1);
        double best = 1e9;
        cv::Vec3b colour(0, 0, 0);
        // Floor and ceiling.
        if (d.z() < 0) {
          const double tt = -O.z() / d.z();
          if (tt < best) {
            best = tt;
            const Eigen::Vector3d p = O + tt * d;
            colour = shade({90, 110, 140}, texture(p.x(), p.y(), 11));
          }
        } else if (d.z() > 0) {
          const double tt = (kCeiling - O.z()) / d.z();
          if (tt < best) {
            best = tt;
            const Eigen::Vector3d p = O + tt * d;
            colour = shade({200, 200, 190}, texture(p.x(), p.y(), 12));
          }
        }
        // Back and side walls.
        if (d.x() > 0) {
          const double tt = (kWallX - O.x()) / d.x();
          if (tt < best) {
            best = tt;
            const Eigen::Vector3d p = O + tt * d;
            colour = shade({150, 170, 180}, texture(p.y(), p.z(), 13));
          }
        }
        if (d.y() != 0) {
          const double wy = d.y() > 0 ? kWallY : -kWallY;
          const double tt = (wy - O.y()) / d.y();
          if (tt > 0 && tt < best) {
            best = tt;
            const Eigen::Vector3d p = O + tt * d;
            colour = shade({120, 150, 160}, texture(p.x(), p.z(), 14));
          }
        }
        // People.
        const double a = d.x() * d.x() + d.y() * d.y();
        for (std::size_t i = 0; i < people.size() && a > 1e-12; ++i) {
          const double ox = O.x() - pos[i].x(), oy = O.y() - pos[i].y();
          const double b = 2 * (ox * d.x() + oy * d.y());
          const double oo = ox * ox + oy * oy;
          for (const Column& c : kBody) {
            const double disc = b * b - 4 * a * (oo - c.r * c.r);
            if (disc < 0) continue;
            const double tt = (-b - std::sqrt(disc)) / (2 * a);
            if (tt <= 0 || tt >= best) continue;
            const double z = O.z() + tt * d.z();
            if (z < c.z0 || z > c.z1) continue;
            best = tt;
            const double hx = O.x() + tt * d.x() - pos[i].x(), hy = O.y() + tt * d.y() - pos[i].y();
            colour = personColour(people[i], pos[i], c, hx, hy, z);
          }
        }
        row[u] = colour;
        if (drow) drow[u] = static_cast<float>(best);
      }
    }
  }

 private:
  cv::Vec3b personColour(const Person& p, const Eigen::Vector2d& at, const Column& c, double hx,
                         double hy, double z) const {
    const double theta = std::atan2(hy, hx);
    const double s = theta * c.r;
    switch (c.part) {
      case 0:
        return shade(p.legs, texture(s, z, p.seed));
      case 1:
        return shade(p.torso, texture(s, z, p.seed + 5));
      case 2:
        return shade({120, 150, 200}, texture(s, z, 21));
      default:
        break;
    }
    // Head: the face looks towards the robot (base origin), hair elsewhere.
    const double to_robot = std::atan2(-at.y(), -at.x());
    double phi = theta - to_robot;
    while (phi > kPi) phi -= 2 * kPi;
    while (phi < -kPi) phi += 2 * kPi;
    constexpr double kHalf = 62.0 * kPi / 180.0;
    if (!face_.empty() && std::fabs(phi) < kHalf && z < c.z1 - 0.01) {
      // Orthographic mapping of the photo onto the front of the head: column from the
      // lateral offset (sin φ), row from the height.
      const double fu = 0.5 - 0.5 * std::sin(phi) / std::sin(kHalf);
      const double fv = (c.z1 - 0.01 - z) / (c.z1 - 0.01 - c.z0);
      const int px = std::clamp(static_cast<int>(fu * face_.cols), 0, face_.cols - 1);
      const int py = std::clamp(static_cast<int>(fv * face_.rows), 0, face_.rows - 1);
      return face_.at<cv::Vec3b>(py, px);
    }
    if (face_.empty() && std::fabs(phi) < kHalf) return shade({120, 150, 205}, texture(s, z, 22));
    return shade({30, 45, 70}, texture(s, z, p.seed + 9));
  }

  SyntheticSceneOptions o_;
  core::PinholeIntrinsics k_;
  cv::Mat face_;
  Eigen::Isometry3d cam_;
};

}  // namespace

std::string SyntheticScene::findFacePhoto() {
  return core::firstExisting({core::kGraceHopperPhoto, core::kAstronautPhoto});
}

std::string SyntheticScene::missingFacePhotoMessage() {
  return "no face photo: " + core::missingFileMessage(core::kGraceHopperPhoto) + ", and " +
         core::missingFileMessage(core::kAstronautPhoto);
}

SyntheticScene SyntheticScene::make(const SyntheticSceneOptions& o) {
  SyntheticScene scene;
  scene.options_ = o;
  core::PinholeIntrinsics k;
  k.width = o.width;
  k.height = o.height;
  k.fx = k.fy = o.width / (2.0 * std::tan(o.hfov_deg * kPi / 360.0));
  k.cx = (o.width - 1) / 2.0;
  k.cy = (o.height - 1) / 2.0;

  // People spread over the field of view, 1.8–5.2 m away, at least 0.8 m apart, each walking
  // slowly across.
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> ux(1.8, 5.2), unit(0.0, 1.0);
  const double half_fov = std::tan(o.hfov_deg * kPi / 360.0) * 0.75;
  std::vector<Person> people;
  for (int tries = 0; static_cast<int>(people.size()) < o.people && tries < 20000; ++tries) {
    const double x = ux(rng);
    const double y = (2 * unit(rng) - 1) * half_fov * x;
    bool ok = true;
    for (const Person& q : people)
      if (std::hypot(q.x0 - x, q.y0 - y) < (tries < 10000 ? 0.8 : 0.55)) ok = false;
    if (!ok) continue;
    Person p;
    p.x0 = x;
    p.y0 = y;
    const double speed = 0.2 + 0.4 * unit(rng);
    p.vx = (unit(rng) - 0.5) * speed;
    p.vy = (y > 0 ? -1 : 1) * speed;
    p.torso = cv::Vec3d(40 + 200 * unit(rng), 40 + 200 * unit(rng), 40 + 200 * unit(rng));
    p.legs = cv::Vec3d(30 + 120 * unit(rng), 30 + 120 * unit(rng), 30 + 120 * unit(rng));
    p.seed = 100 + 17 * static_cast<std::uint32_t>(people.size());
    people.push_back(p);
  }

  Renderer renderer(o, k, loadFaceCrop(o.face_image_path));
  core::StereoCalibration stereo;
  stereo.left = k;
  stereo.baseline = o.baseline;
  stereo.doffs = 0;
  core::RgbdCalibration rgbd;
  rgbd.intrinsics = k;
  rgbd.depth_scale = 1.0;
  const int n = std::max(1, o.frames);
  for (int f = 0; f < n; ++f) {
    const double t = f / o.fps;
    core::SensorFrame frame;
    frame.stamp = t;
    if (o.stereo) {
      frame.kind = core::FrameKind::Stereo;
      frame.stereo = stereo;
      renderer.render(people, t, 0.0, frame.left, nullptr);
      renderer.render(people, t, o.baseline, frame.right, nullptr);
    } else {
      frame.kind = core::FrameKind::Rgbd;
      frame.rgbd = rgbd;
      renderer.render(people, t, 0.0, frame.color, &frame.depth);
    }
    scene.frames_.push_back(frame);
    std::vector<SyntheticPersonTruth> truth;
    for (std::size_t i = 0; i < people.size(); ++i)
      truth.push_back(
          {static_cast<int>(i), people[i].x0 + people[i].vx * t, people[i].y0 + people[i].vy * t});
    scene.truth_.push_back(std::move(truth));
  }
  return scene;
}

namespace {
std::size_t playbackIndex(long i, std::size_t n) {
  if (n <= 1) return 0;
  const long period = 2 * static_cast<long>(n) - 2;
  long j = i % period;
  if (j < 0) j += period;
  return static_cast<std::size_t>(j < static_cast<long>(n) ? j : period - j);
}
}  // namespace

core::SensorFrame SyntheticScene::frame(long i) const {
  core::SensorFrame f = frames_[playbackIndex(i, frames_.size())];
  f.stamp = static_cast<double>(i) / options_.fps;
  return f;
}

const std::vector<SyntheticPersonTruth>& SyntheticScene::truth(long i) const {
  return truth_[playbackIndex(i, truth_.size())];
}

std::size_t SyntheticScene::pixelBytes() const {
  std::size_t bytes = 0;
  for (const auto& f : frames_)
    for (const cv::Mat* m : {&f.left, &f.right, &f.color, &f.depth})
      bytes += m->total() * m->elemSize();
  return bytes;
}

}  // namespace heed::app::bench
