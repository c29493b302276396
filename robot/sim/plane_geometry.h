#pragma once
// Plane geometry the scenario checks need: segment against segment, segment against a
// rotated rectangle (a wall's or a box's footprint).
#include <Eigen/Core>

namespace heed::robot::sim {

// Do the segments p→q and a→b cross (touching end points do not count)?
bool segmentsIntersect(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d a, Eigen::Vector2d b);

// Does segment p→q cross the rectangle (centre c, half sizes h, yaw)?
bool segmentHitsRect(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d c, Eigen::Vector2d h,
                     double yaw);

}  // namespace heed::robot::sim
