#pragma once
// Ground truth of the simulated world (what the evaluator scores against). Plain values.
// WorldTruth is the state at one instant; FrameTruth adds what one rendered camera frame
// saw (visibility, face size, image boxes), computed from the renderer's id buffer.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/frames.h"

namespace heed::robot::sim {

struct PersonTruth {
  int id = 0;                      // index in the scenario, stable over the run
  std::string name;                // "P0", "P1", … as in the scenario file
  Eigen::Vector2d pos_odom{0, 0};  // m, floor position (body centre) in odom
  Eigen::Vector2d vel_odom{0, 0};  // m/s in odom
  Eigen::Vector2d pos_base{0, 0};  // m, in the TRUE base_link of the robot
  Eigen::Vector2d vel_base{0, 0};  // m/s, relative to the robot, in base_link
  double distance = 0;             // m, floor distance from the robot centre
  double angle = 0;                // rad, atan2(y, x) in base_link, positive = left
  double height = 0;               // m, top of the head
  double body_yaw = 0;             // rad in odom, where the chest points
  double head_yaw = 0;             // rad in odom, where the face points
  bool looking_at_robot = false;   // the head points within 15° of the robot camera (geometric)
  bool wants_to_interact = false;  // label from the script (may change along the path)
  bool walking = false;            // moving (not paused)
  bool present = true;             // in the world (false before the script's start time)
};

// What one camera frame shows of a person (left image for stereo, colour for RGB-D).
struct PersonView {
  int id = 0;
  int visible_pixels = 0;       // pixels of the id buffer that are this person
  int unoccluded_pixels = 0;    // pixels it would cover inside the image with nothing in front
  double visible_fraction = 0;  // visible / unoccluded (0 when not in the image)
  cv::Rect bbox;                // image box of the visible pixels (empty if none)
  bool in_view = false;         // some part of the person is visible
  bool face_visible = false;    // face turned to the camera (< 45°) and ≥ 50 % of it unoccluded
  double face_size_px = 0;      // projected face width (0.15 m) in pixels; 0 if behind camera
  cv::Rect face_box;            // projected face box (brow to chin), whether occluded or not
  double camera_distance = 0;   // m, optical-axis depth of the head centre
};

struct Collision {
  double stamp = 0;
  std::string what;  // "wall 'north'", "box 'table'", "person 'P1'"
};

struct WorldTruth {
  double stamp = 0;         // s, simulated time
  core::Pose2D robot_pose;  // true pose in odom (the odom frame = world frame)
  core::Pose2D odom_pose;   // what the drifting odometry reports
  double robot_v = 0, robot_omega = 0;
  core::PtuAngles ptu;  // true PTU angles
  std::vector<PersonTruth> people;
  bool colliding = false;             // robot footprint overlaps an obstacle or person now
  int collisions_total = 0;           // collision onsets since the start
  std::vector<Collision> collisions;  // the onsets (first 100), with what was hit
};

struct FrameTruth {
  WorldTruth world;               // at the frame's stamp
  std::vector<PersonView> views;  // one per person, same order as world.people
  cv::Mat depth;                  // CV_32FC1, true optical-axis depth (m) of the left /
                                  // colour image, 0 where nothing was hit
  cv::Mat ids;                    // CV_8UC1, 0 = background, 1 + person id otherwise
};

// The scenario's coordinates are the odom frame as it was at the start (odometry starts at the
// true start pose). A drifting odometry moves its frame away from the world; this maps a world
// point into the frame the robot's own odometry (and so its tracker) uses now.
inline Eigen::Vector2d toDriftingOdom(const WorldTruth& w, const Eigen::Vector2d& p_world) {
  return core::baseToOdom2D(w.odom_pose, core::odomToBase2D(w.robot_pose, p_world));
}

}  // namespace heed::robot::sim
