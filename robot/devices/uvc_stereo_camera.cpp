#include "robot/devices/uvc_stereo_camera.h"
#include "core/common/path_exists.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace heed::robot {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool isNumber(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

core::Result<StereoRectification> readOpenCvCalibration(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) return core::makeError(path + ": cannot be read");
  } catch (const cv::Exception& e) {
    return core::makeError(path + ": not an OpenCV calibration file (" + e.msg + ")");
  }
  cv::Mat k1, d1, k2, d2, r, t;
  int w = 0, h = 0;
  fs["K1"] >> k1;
  fs["D1"] >> d1;
  fs["K2"] >> k2;
  fs["D2"] >> d2;
  fs["R"] >> r;
  fs["T"] >> t;
  fs["image_width"] >> w;
  fs["image_height"] >> h;
  if (k1.size() != cv::Size(3, 3) || k2.size() != cv::Size(3, 3) || r.size() != cv::Size(3, 3) ||
      t.total() != 3)
    return core::makeError(path +
                           ": needs K1, K2 (3x3), D1, D2, R (3x3) and T (3 values, m), as "
                           "cv::stereoCalibrate gives them");
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192)
    return core::makeError(path + ": needs image_width and image_height (of one image, 1..8192)");
  StereoRectification s;
  s.width = w;
  s.height = h;
  cv::Mat r1, r2, p1, p2, q;
  cv::stereoRectify(k1, d1, k2, d2, {w, h}, r, t, r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, 0);
  cv::initUndistortRectifyMap(k1, d1, r1, p1, {w, h}, CV_16SC2, s.map1l, s.map2l);
  cv::initUndistortRectifyMap(k2, d2, r2, p2, {w, h}, CV_16SC2, s.map1r, s.map2r);
  auto& k = s.calibration.left;
  k.fx = p1.at<double>(0, 0);
  k.fy = p1.at<double>(1, 1);
  k.cx = p1.at<double>(0, 2);
  k.cy = p1.at<double>(1, 2);
  k.width = w;
  k.height = h;
  s.calibration.baseline = cv::norm(t);
  if (auto v = s.calibration.validate(); !v) return core::makeError(path + ": " + v.message());
  return s;
}

}  // namespace

core::Result<StereoRectification> readStereoCalibrationFile(const std::string& path) {
  if (!core::pathExists(path))
    return core::makeError("calibration file " + path + " does not exist");
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yml" || ext == ".yaml" || ext == ".xml" || ext == ".json")
    return readOpenCvCalibration(path);
  auto mb = core::loadMiddleburyCalib(path);
  if (!mb) return core::makeError(path + ": " + mb.message());
  StereoRectification s;
  s.calibration = mb->calib;
  s.width = mb->calib.left.width;
  s.height = mb->calib.left.height;
  if (s.width <= 0 || s.height <= 0) return core::makeError(path + ": needs width and height");
  return s;
}

core::Result<std::unique_ptr<UvcStereoCamera>> UvcStereoCamera::open(
    const std::string& device, const std::string& calibration_file,
    const core::CameraMount& mount) {
  const bool is_device = isNumber(device) || device.rfind("/dev/", 0) == 0;
  if (is_device && !isNumber(device) && !core::pathExists(device))
    return core::makeError("stereo camera " + device +
                           ": no such device (is the camera plugged in? "
                           "`ls /dev/video*` lists the video devices)");
  if (!is_device && !core::pathExists(device))
    return core::makeError("stereo camera " + device + ": no such device or video file");
  auto rect = readStereoCalibrationFile(calibration_file);
  if (!rect) return core::makeError("stereo camera " + device + ": " + rect.message());
  if (auto m = mount.validate(); !m)
    return core::makeError("stereo camera " + device + ": mount: " + m.message());
  std::unique_ptr<UvcStereoCamera> c(new UvcStereoCamera());
  c->device_ = device;
  c->rect_ = std::move(*rect);
  c->mount_ = mount;
  try {
    if (isNumber(device))
      c->cap_.open(std::stoi(device), cv::CAP_V4L2);
    else
      c->cap_.open(device, is_device ? cv::CAP_V4L2 : cv::CAP_ANY);
  } catch (const cv::Exception& e) {
    return core::makeError("stereo camera " + device + ": " + e.msg);
  }
  if (!c->cap_.isOpened())
    return core::makeError("stereo camera " + device +
                           ": cannot be opened (in use by another program, or "
                           "not a video device? `v4l2-ctl --list-devices` shows what is there)");
  if (is_device) {
    c->cap_.set(cv::CAP_PROP_FRAME_WIDTH, 2 * c->rect_.width);
    c->cap_.set(cv::CAP_PROP_FRAME_HEIGHT, c->rect_.height);
  }
  return c;
}

core::Result<core::SensorFrame> UvcStereoCamera::grab() {
  if (!cap_.read(raw_) || raw_.empty())
    return core::makeError(name() + ": no frame (unplugged, or the video has ended)");
  if (raw_.cols != 2 * rect_.width || raw_.rows != rect_.height)
    return core::makeError(name() + ": frames are " + std::to_string(raw_.cols) + "x" +
                           std::to_string(raw_.rows) + ", the calibration expects two " +
                           std::to_string(rect_.width) + "x" + std::to_string(rect_.height) +
                           " images side by side");
  core::SensorFrame f;
  f.kind = core::FrameKind::Stereo;
  const cv::Mat left = raw_(cv::Rect(0, 0, rect_.width, rect_.height));
  const cv::Mat right = raw_(cv::Rect(rect_.width, 0, rect_.width, rect_.height));
  if (rect_.map1l.empty()) {
    f.left = left.clone();
    f.right = right.clone();
  } else {
    cv::remap(left, f.left, rect_.map1l, rect_.map2l, cv::INTER_LINEAR);
    cv::remap(right, f.right, rect_.map1r, rect_.map2r, cv::INTER_LINEAR);
  }
  f.stereo = rect_.calibration;
  const double t = now();
  if (t0_ < 0) t0_ = t;
  f.stamp = t - t0_;
  return f;
}

}  // namespace heed::robot
