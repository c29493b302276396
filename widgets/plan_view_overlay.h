#pragma once
// Drawing of the plan view's vector layers (metric grid, field of view, robot, candidates,
// tracks) with a painter in screen coordinates and a base_link → screen transform. Free
// functions shared by every map panel. GUI thread only (QPainter).
#include <QPainter>
#include <QTransform>

#include "widgets/plan_view_scene.h"

namespace heed::widgets::overlay {

// Grid lines every metre of base_link (every 5 m when 1 m would be closer than ~12 px),
// labelled along the left and bottom edges of `area` (screen).
void drawMetricGrid(QPainter& p, const QTransform& to_screen, const QRectF& area);
void drawFov(QPainter& p, const QTransform& to_screen, const CameraFov& fov);
void drawRobot(QPainter& p, const QTransform& to_screen, double radius);
void drawCandidates(QPainter& p, const QTransform& to_screen,
                    const std::vector<core::PersonCandidate>& candidates);
// Trails, 2σ covariance ellipses, predicted positions, markers and id labels.
void drawTracks(QPainter& p, const QTransform& to_screen, const PlanViewScene& scene);

// The 2σ ellipse of a 2×2 covariance: semi-axes (m) and the major axis' angle (rad).
struct Ellipse {
  double major = 0, minor = 0, angle = 0;
};
Ellipse sigmaEllipse(const Eigen::Matrix2d& covariance, double sigmas = 2.0);

}  // namespace heed::widgets::overlay
