#pragma once
// A tracked person (core/README.md §7): Kalman state in odom, colour model, lifecycle, and what the
// later stages (attention, interest) attach to it. Plain value, copied into results.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/color/color_model.h"

namespace heed::core {

enum class TrackState {
  Tentative,  // candidate without a verified face yet
  Confirmed,  // a face was verified once: a person
  Lost,       // unmatched, being predicted
};
const char* toString(TrackState s);

struct Track {
  int id = 0;
  TrackState state = TrackState::Tentative;
  Eigen::Vector4d x{0, 0, 0, 0};                    // (x, y, vx, vy) in odom, m and m/s
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();  // covariance
  Eigen::Vector2d base{0, 0};                       // position in base_link this frame
  ColorModel color;
  bool matched = false;    // matched a candidate this frame (else predicted)
  bool face_seen = false;  // ever verified a face
  bool face_this_frame = false;
  double first_seen = 0, last_seen = 0;  // s
  Eigen::Vector2d last_position{0, 0};   // odom, last matched candidate (m)
  int candidate_index = -1;              // index into the frame's candidates if matched
  double height = 0;                     // m, last matched HR
  cv::Rect bbox;                         // last image box (px)
  cv::Rect head_roi;                     // last head ROI (px)
  double attention = -1;                 // FaceAttention ∈ [0,1]; < 0 = no evidence yet
  double interest = -1;                  // crisp interest ∈ [0,1]; < 0 = not evaluated
  // m/s, the person's own speed toward the robot: the Kalman velocity along the line from
  // the person to the robot (+ = coming nearer, − = leaving; the robot's motion is not in it).
  double approach = 0;
  double sigma() const;  // largest position standard deviation (m)
};

enum class TrackEventType { PersonDetected, PersonTracked, PersonLost };
const char* toString(TrackEventType t);

struct TrackEvent {
  TrackEventType type = TrackEventType::PersonTracked;
  int track_id = 0;
  double stamp = 0;
  Eigen::Vector2d position{0, 0};   // odom
  Eigen::Vector2d predicted{0, 0};  // odom, prediction before the update
  double sigma = 0;                 // m
  bool matched = false;
};

}  // namespace heed::core
