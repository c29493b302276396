#pragma once
// The plan-view map view of the console: occupancy, height and likelihood maps (one at a time
// or side by side), each with its colormap and colour bar, under the metric grid, the robot,
// the camera's field of view, candidates and tracks (2σ ellipses, trails, predictions). All
// panels share one view: zoom (wheel) and pan (drag) in one moves all. Fed plain values on
// the GUI thread; it keeps each track's trail itself from the tracks it is given.
#include <array>

#include <QWidget>

#include "core/pipeline/perception_result.h"
#include "widgets/map_layer.h"
#include "widgets/plan_view_canvas.h"
#include "widgets/plan_view_scene.h"

class QCheckBox;
class QComboBox;
class QLabel;

namespace heed::widgets {

class MapPanel;

enum class MapDisplay { Occupancy, Height, Likelihood, SideBySide };

class PlanViewMapView : public QWidget {
  Q_OBJECT
 public:
  explicit PlanViewMapView(QWidget* parent = nullptr);

  MapPanel* panel(MapKind kind) const { return panels_[static_cast<size_t>(kind)]; }
  MapDisplay display() const;
  const PlanViewScene& scene() const { return scene_; }
  int trailLength() const { return trail_length_; }
  void setTrailLength(int points) { trail_length_ = points; }

 public slots:
  void setDisplay(heed::widgets::MapDisplay display);
  void setMaps(const heed::core::PlanViewMaps& maps);
  // Tracks in odom with their base_link positions; extends their trails, forgets the trails of
  // tracks no longer listed.
  void setTracks(const std::vector<heed::core::Track>& tracks);
  void setCandidates(const std::vector<heed::core::PersonCandidate>& candidates);
  void setRobotPose(const heed::core::Pose2D& pose);
  void setRobotRadius(double metres);
  void setCameraFov(const heed::widgets::CameraFov& fov);
  // One frame: maps, candidates and tracks (the pose the frame was taken at).
  void setPerception(const heed::core::PerceptionResult& result, const heed::core::Pose2D& pose);
  void selectPerson(int track_id);
  void setLayers(const heed::widgets::PlanViewLayers& layers);
  void fitToMap();

 signals:
  void hovered(const QString& readout);
  void personSelected(int track_id);

 private:
  void shareView(PlanViewCanvas* source, double pixels_per_metre, const Eigen::Vector2d& centre);
  void refresh();

  std::array<MapPanel*, 3> panels_{};
  QComboBox* display_;
  QLabel* status_;
  PlanViewScene scene_;
  PlanViewLayers layers_;
  std::vector<std::pair<QCheckBox*, bool PlanViewLayers::*>> toggles_;
  int trail_length_ = 150;  // points per track (~10 s at 15 Hz)
};

}  // namespace heed::widgets
