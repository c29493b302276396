#include "widgets/plan_view_map_view.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "widgets/map_panel.h"

namespace heed::widgets {

namespace {
constexpr double kTrailStep = 0.03;  // m: a new trail point once the person moved this far
}

double horizontalFov(double fx, int width) {
  return fx > 0 && width > 0 ? 2.0 * std::atan(width / (2.0 * fx)) : 0.0;
}

PlanViewMapView::PlanViewMapView(QWidget* parent)
    : QWidget(parent), display_(new QComboBox(this)), status_(new QLabel(this)) {
  display_->addItems({tr("Occupancy"), tr("Height"), tr("Likelihood"), tr("All side by side")});
  display_->setCurrentIndex(static_cast<int>(MapDisplay::Likelihood));
  auto* fit = new QPushButton(tr("Fit"), this);
  fit->setToolTip(tr("Show the whole map (also: middle click)"));

  auto* top = new QHBoxLayout;
  top->setContentsMargins(0, 0, 0, 0);
  top->addWidget(new QLabel(tr("Map:"), this));
  top->addWidget(display_);
  PlanViewLayers defaults;
  struct Toggle {
    const char* text;
    bool PlanViewLayers::*member;
  };
  for (const Toggle& t : {Toggle{QT_TR_NOOP("grid"), &PlanViewLayers::grid},
                          Toggle{QT_TR_NOOP("field of view"), &PlanViewLayers::fov},
                          Toggle{QT_TR_NOOP("candidates"), &PlanViewLayers::candidates},
                          Toggle{QT_TR_NOOP("tracks"), &PlanViewLayers::tracks}}) {
    auto* box = new QCheckBox(tr(t.text), this);
    box->setChecked(defaults.*t.member);
    toggles_.emplace_back(box, t.member);
    connect(box, &QCheckBox::toggled, this, [this, member = t.member](bool on) {
      PlanViewLayers layers = layers_;
      layers.*member = on;
      setLayers(layers);
    });
    top->addWidget(box);
  }
  top->addStretch(1);
  top->addWidget(fit);

  auto* maps = new QHBoxLayout;
  maps->setContentsMargins(0, 0, 0, 0);
  for (MapKind k : {MapKind::Occupancy, MapKind::Height, MapKind::Likelihood}) {
    auto* panel = new MapPanel(k, this);
    panels_[static_cast<size_t>(k)] = panel;
    panel->canvas()->setScene(&scene_);
    maps->addWidget(panel, 1);
    PlanViewCanvas* canvas = panel->canvas();
    connect(canvas, &PlanViewCanvas::viewChanged, this,
            [this, canvas](double s, const Eigen::Vector2d& c) { shareView(canvas, s, c); });
    connect(canvas, &PlanViewCanvas::personSelected, this, [this](int id) {
      selectPerson(id);
      emit personSelected(id);
    });
    connect(canvas, &PlanViewCanvas::hovered, this, [this](const QString& text) {
      status_->setText(text);
      emit hovered(text);
    });
  }
  status_->setText(tr("Wheel: zoom · drag: pan · middle click: fit · click a person to select · "
                      "ellipses: 2σ of the position · dashed: where the person will be in %1 s")
                       .arg(scene_.prediction_horizon, 0, 'f', 1));
  status_->setWordWrap(true);  // the help text must not set the view's minimum width
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(top);
  layout->addLayout(maps, 1);
  layout->addWidget(status_);

  connect(display_, &QComboBox::currentIndexChanged, this,
          [this](int i) { setDisplay(static_cast<MapDisplay>(i)); });
  connect(fit, &QPushButton::clicked, this, &PlanViewMapView::fitToMap);
  setDisplay(MapDisplay::Likelihood);
}

MapDisplay PlanViewMapView::display() const {
  return static_cast<MapDisplay>(display_->currentIndex());
}

void PlanViewMapView::setDisplay(MapDisplay display) {
  if (display_->currentIndex() != static_cast<int>(display)) {
    display_->setCurrentIndex(static_cast<int>(display));  // comes back here
    return;
  }
  for (MapKind k : {MapKind::Occupancy, MapKind::Height, MapKind::Likelihood}) {
    const bool shown =
        display == MapDisplay::SideBySide || static_cast<int>(display) == static_cast<int>(k);
    panel(k)->setVisible(shown);
  }
}

void PlanViewMapView::setMaps(const core::PlanViewMaps& maps) {
  for (MapPanel* p : panels_) p->setMaps(maps);
}

void PlanViewMapView::setTracks(const std::vector<core::Track>& tracks) {
  scene_.tracks = tracks;
  for (auto it = scene_.trails.begin(); it != scene_.trails.end();) {
    const bool listed = std::any_of(tracks.begin(), tracks.end(),
                                    [&](const core::Track& t) { return t.id == it->first; });
    it = listed ? std::next(it) : scene_.trails.erase(it);
  }
  for (const auto& t : tracks) {
    auto& trail = scene_.trails[t.id];
    const Eigen::Vector2d at = t.x.head<2>();
    if (!trail.empty() && (trail.back() - at).norm() < kTrailStep) continue;
    trail.push_back(at);
    if (static_cast<int>(trail.size()) > trail_length_)
      trail.erase(trail.begin(), trail.end() - trail_length_);
  }
  refresh();
}

void PlanViewMapView::setCandidates(const std::vector<core::PersonCandidate>& candidates) {
  scene_.candidates = candidates;
  refresh();
}

void PlanViewMapView::setRobotPose(const core::Pose2D& pose) {
  scene_.robot_pose = pose;
  refresh();
}

void PlanViewMapView::setRobotRadius(double metres) {
  scene_.robot_radius = metres;
  refresh();
}

void PlanViewMapView::setCameraFov(const CameraFov& fov) {
  scene_.fov = fov;
  refresh();
}

void PlanViewMapView::setPerception(const core::PerceptionResult& result,
                                    const core::Pose2D& pose) {
  scene_.robot_pose = pose;
  scene_.candidates = result.candidates;
  setMaps(result.maps);
  setTracks(result.tracks);
}

void PlanViewMapView::selectPerson(int track_id) {
  scene_.selected_track = track_id;
  refresh();
}

void PlanViewMapView::setLayers(const PlanViewLayers& layers) {
  layers_ = layers;
  for (auto& [box, member] : toggles_) {
    const QSignalBlocker block(box);
    box->setChecked(layers.*member);
  }
  for (MapPanel* p : panels_) p->canvas()->setLayers(layers);
}

void PlanViewMapView::fitToMap() {
  for (MapPanel* p : panels_) p->canvas()->fitToMap();
}

void PlanViewMapView::shareView(PlanViewCanvas* source, double pixels_per_metre,
                                const Eigen::Vector2d& centre) {
  for (MapPanel* p : panels_)
    if (p->canvas() != source) p->canvas()->setView(pixels_per_metre, centre);
}

void PlanViewMapView::refresh() {
  for (MapPanel* p : panels_) p->canvas()->update();
}

}  // namespace heed::widgets
