#pragma once
// Values shared by the net tests: a stereo frame, an RGB-D frame and a full perception result
// with every field set to something distinctive.
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/common/sensor_frame.h"
#include "core/pipeline/perception_result.h"

namespace heed::test {

inline cv::Mat texture(int rows, int cols, int type, int seed) {
  cv::Mat m(rows, cols, type);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, type == CV_32FC1 ? 8 : 255);
  cv::GaussianBlur(m, m, cv::Size(5, 5), 0);
  return m;
}

inline core::SensorFrame stereoFrame(double stamp, int seed = 1) {
  core::SensorFrame f;
  f.kind = core::FrameKind::Stereo;
  f.stamp = stamp;
  f.left = texture(120, 160, CV_8UC3, seed);
  f.right = texture(120, 160, CV_8UC3, seed + 1);
  f.stereo.left = {200.5, 201.5, 80.25, 60.75, 160, 120};
  f.stereo.baseline = 0.12;
  f.stereo.doffs = 1.5;
  f.ptu = {0.25, -0.125};
  f.odom_pose = {1.5, -2.25, 0.5};
  return f;
}

inline core::SensorFrame rgbdFrame(double stamp, bool float_depth) {
  core::SensorFrame f;
  f.kind = core::FrameKind::Rgbd;
  f.stamp = stamp;
  f.color = texture(90, 120, CV_8UC3, 7);
  f.depth = float_depth ? texture(90, 120, CV_32FC1, 8) : cv::Mat(90, 120, CV_16UC1);
  if (!float_depth) cv::randu(f.depth, 0, 65535);
  f.rgbd.intrinsics = {100, 101, 60, 45, 120, 90};
  f.rgbd.depth_scale = 0.001;
  return f;
}

inline core::PerceptionResult perceptionResult(long frame, double stamp, int tracks = 3) {
  core::PerceptionResult r;
  r.frame = frame;
  r.stamp = stamp;
  r.maps.grid.cell = 0.05;
  r.maps.grid.yaw = 0.1;
  r.maps.occupancy = texture(40, 50, CV_32FC1, 3);
  r.maps.height = texture(40, 50, CV_32FC1, 4);
  r.maps.likelihood = texture(40, 50, CV_32FC1, 5) / 8.0;
  for (int i = 0; i < 2; ++i) {
    core::PersonCandidate c;
    c.base = {1.0 + i, -0.5 * i};
    c.odom = {2.0 + i, 0.25};
    c.occupancy_region = 0.3;
    c.height_region = 1.75;
    c.likelihood = 0.8;
    c.distance = 1.2 + i;
    c.bbox = {10, 20, 30, 40};
    c.color.bins = {0.5f, 0.25f, 0.25f};
    c.head_roi = {12, 22, 8, 8};
    c.face = i == 0;
    c.face_rect = {13, 23, 6, 6};
    r.candidates.push_back(c);
  }
  for (int i = 0; i < tracks; ++i) {
    core::Track t;
    t.id = 10 + i;
    t.state = i == 0   ? core::TrackState::Confirmed
              : i == 1 ? core::TrackState::Tentative
                       : core::TrackState::Lost;
    t.x = {1.0 + i + 0.01 * frame, 2.0 - i, 0.3, -0.1};
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) t.P(a, b) = 0.01 * (a + 1) + (a == b ? 0.1 : 0.001 * b);
    t.base = {0.5, 0.25};
    t.color.bins = {0.1f, 0.9f};
    t.matched = i != 2;
    t.face_seen = i == 0;
    t.face_this_frame = i == 0;
    t.first_seen = 1.0;
    t.last_seen = stamp;
    t.candidate_index = i < 2 ? i : -1;
    t.height = 1.7;
    t.bbox = {5, 6, 7, 8};
    t.head_roi = {1, 2, 3, 4};
    t.attention = i == 0 ? 0.75 : -1;
    t.interest = i == 0 ? 0.6 : -1;
    r.tracks.push_back(t);
  }
  core::TrackEvent e;
  e.type = core::TrackEventType::PersonDetected;
  e.track_id = 10;
  e.stamp = stamp;
  e.position = {1, 2};
  e.predicted = {1.1, 2.1};
  e.sigma = 0.2;
  e.matched = true;
  r.events.push_back(e);
  core::InterestReport ir;
  ir.track_id = 10;
  ir.distance = 1.5;
  ir.angle_deg = 12.5;
  ir.attention = 0.75;
  ir.attention_known = true;
  ir.approach = 0.35;
  ir.interest = 0.6;
  core::fuzzy::InputTrace in;
  in.variable = "distance";
  in.value = 1.5;
  in.terms = {{"near", 0.5}, {"far", 0.5}};
  ir.trace.inputs.push_back(in);
  ir.trace.rules.push_back({"if distance is near then interest is high", 0.5});
  core::fuzzy::OutputTrace ot;
  ot.variable = "interest";
  ot.crisp = 0.6;
  ot.clipped = {{"high", 0.5}};
  ot.aggregated = {0.f, 0.25f, 0.5f, 0.5f};
  ir.trace.outputs.push_back(ot);
  r.interest.push_back(ir);
  core::FaceCrop fc;
  fc.track_id = 10;
  fc.candidate_index = 0;
  fc.rect = {13, 23, 24, 24};
  fc.bgr = texture(24, 24, CV_8UC3, 9);
  r.faces.push_back(fc);
  r.timings = {1, 2, 3, 4, 5, 6, 21};
  return r;
}

}  // namespace heed::test
