#pragma once
// How skills pick and follow a person in a perception result: the tracks they may take, the
// most interested one (fuzzy interest, nearest on a tie), and the head point to fixate.
// Pure functions on plain values.
#include <Eigen/Core>

#include "core/pipeline/perception_result.h"
#include "robot/agents/agent_message.h"

namespace heed::robot {

const core::Track* findTrack(const core::PerceptionResult& r, int id);
// The confirmed track nearer than `max_distance` (base_link) with the highest interest;
// among equal interests the nearest. nullptr if none.
const core::Track* mostInterested(const core::PerceptionResult& r, double max_distance);
// Top of the head in odom (x, y, z): the track's measured height, or 1.75 m before it has one.
Eigen::Vector3d headPoint(const core::Track& t);
// A Fixate / Activate message for FixatePoint on the track's head.
AgentMessage fixateMessage(const core::Track& t, double stamp, double min_tilt = -10);

}  // namespace heed::robot
