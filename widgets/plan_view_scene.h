#pragma once
// What the plan-view map view draws besides the maps: the robot, the camera's field of view,
// tracks (with trails and predictions) and candidates, all placed in base_link. Plain value;
// fed by the console on the GUI thread.
#include <map>
#include <vector>

#include <Eigen/Core>

#include "core/candidates/person_candidate.h"
#include "core/geometry/frames.h"
#include "core/tracking/track.h"

namespace heed::widgets {

struct CameraFov {
  Eigen::Vector2d position{0, 0};  // base_link (m)
  double heading = 0;              // rad in base_link (the PTU pan)
  double horizontal = 1.0;         // rad, full horizontal field of view
  double range = 6.0;              // m, how far the wedge is drawn
  bool known = false;
};

struct PlanViewScene {
  core::Pose2D robot_pose;     // odom: turns odom tracks, covariances, trails into base_link
  double robot_radius = 0.25;  // m, footprint
  CameraFov fov;
  std::vector<core::Track> tracks;
  std::vector<core::PersonCandidate> candidates;
  std::map<int, std::vector<Eigen::Vector2d>> trails;  // per track id, odom, oldest first
  double prediction_horizon = 1.0;  // s, how far ahead the predicted position is drawn
  int selected_track = -1;
};

// Horizontal field of view of a pinhole camera (rad).
double horizontalFov(double fx, int width);

}  // namespace heed::widgets
