#pragma once
// One sensor frame as the pipeline takes it: stereo pair or colour + depth, with the PTU
// angles and robot pose at its timestamp. cv::Mat shares pixels: treat as immutable.
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"

namespace heed::core {

enum class FrameKind { Stereo, Rgbd };

struct SensorFrame {
  FrameKind kind = FrameKind::Stereo;
  double stamp = 0;  // s
  // Stereo: left and right rectified BGR (CV_8UC3) or grey (CV_8UC1).
  cv::Mat left, right;
  StereoCalibration stereo;
  // RGB-D: colour BGR (CV_8UC3) and depth CV_16UC1 (× depth_scale m) or CV_32FC1 (m).
  cv::Mat color, depth;
  RgbdCalibration rgbd;
  PtuAngles ptu;
  Pose2D odom_pose;  // robot pose in odom at stamp
  // When set, the camera pose used instead of mount · pan · tilt (e.g. from a ground-plane
  // fit of a fixed camera); the PTU angles are then still range-checked but not applied.
  bool has_camera_pose = false;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();

  const cv::Mat& image() const { return kind == FrameKind::Stereo ? left : color; }
  const PinholeIntrinsics& intrinsics() const {
    return kind == FrameKind::Stereo ? stereo.left : rgbd.intrinsics;
  }
};

}  // namespace heed::core
