#pragma once
// A UVC stereo camera as most cheap stereo cameras deliver it: one video device whose frames
// hold the left and right images side by side, read through cv::VideoCapture (V4L2 on
// Linux; a video file of side-by-side frames works the same way), split, and rectified with
// a calibration file:
// - an OpenCV FileStorage file (.yml / .yaml / .xml) as cv::stereoCalibrate produces it:
//   K1, D1, K2, D2, R, T (T in metres), image_width, image_height — rectified here with
//   cv::stereoRectify (alpha 0) and remapped every frame;
// - a Middlebury calib.txt (cam0, baseline in mm, width, height): the pair is taken as
//   rectified already.
// A device that cannot be opened, or frames of another size than the calibration says, is an
// error naming the device and what to check. Threading: grab() from one thread at a time.
#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "core/common/result.h"
#include "robot/hw/stereo_camera.h"

namespace heed::robot {

struct StereoRectification {
  core::StereoCalibration calibration;  // of the rectified left image
  cv::Mat map1l, map2l, map1r, map2r;   // empty: the pair is rectified already
  int width = 0, height = 0;            // of ONE image (the device's frame is 2·width wide)
};

// Reads either calibration format (by extension).
core::Result<StereoRectification> readStereoCalibrationFile(const std::string& path);

class UvcStereoCamera final : public StereoCamera {
 public:
  // `device`: a number (the V4L2 index), a /dev/videoN path or a video file.
  static core::Result<std::unique_ptr<UvcStereoCamera>> open(const std::string& device,
                                                             const std::string& calibration_file,
                                                             const core::CameraMount& mount);
  core::Result<core::SensorFrame> grab() override;
  core::StereoCalibration calibration() const override { return rect_.calibration; }
  core::CameraMount mount() const override { return mount_; }
  std::string name() const override { return "stereo camera " + device_; }

 private:
  UvcStereoCamera() = default;
  std::string device_;
  StereoRectification rect_;
  core::CameraMount mount_;
  cv::VideoCapture cap_;
  cv::Mat raw_;
  double t0_ = -1;
};

}  // namespace heed::robot
