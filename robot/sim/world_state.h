#pragma once
// WorldState: the mutable state of a SimWorld (private to robot/sim; guarded by SimWorld's
// state mutex).
#include <random>
#include <string>
#include <vector>

#include "core/geometry/frames.h"
#include "robot/hw/ptu.h"
#include "robot/sim/ground_truth.h"
#include "robot/sim/person_script.h"
#include "robot/sim/scene_builder.h"

namespace heed::robot::sim {

struct WorldState {
  double time = 0;
  std::vector<PersonScript> scripts;
  core::Pose2D pose, odom;
  double v = 0, w = 0, cmd_v = 0, cmd_w = 0, odom_v = 0, odom_w = 0;
  bool hard_brake = false;  // emergency stop: brake at the emergency limits
  double scale_v = 1, scale_w = 1;
  std::mt19937_64 rng;
  core::PtuAngles ptu, ptu_target;
  PtuSpeed ptu_speed;
  bool colliding = false;
  int collisions = 0;
  uint64_t frames = 0;
  SceneBuilder builder;
  std::vector<Collision> collision_log;  // onsets, first 100
};

}  // namespace heed::robot::sim
