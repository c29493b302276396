#pragma once
// The camera image with what perception made of it: candidate boxes, head ROIs, verified
// faces, each track's id and state and an interest bar. A click on a person emits
// personSelected(track id). Fed plain values on the GUI thread; the image and the perception
// may arrive on different streams, so they have separate setters.
#include <vector>

#include <QImage>
#include <QWidget>

#include "core/pipeline/perception_result.h"

namespace heed::widgets {

class CameraView : public QWidget {
  Q_OBJECT
 public:
  explicit CameraView(QWidget* parent = nullptr);

  const QImage& image() const { return image_; }
  int selectedPerson() const { return selected_; }
  // Widget rectangle the image is drawn into (aspect kept, centred).
  QRectF imageRect() const;
  QPointF toWidget(const QPointF& image_px) const;
  QPointF toImage(const QPointF& widget_px) const;
  // The track under a widget point (-1 if none): the smallest box containing it.
  int personAt(const QPointF& widget_px) const;

  QSize sizeHint() const override { return {640, 480}; }

 public slots:
  void setImage(const cv::Mat& bgr);
  void setQImage(const QImage& image);
  void setPerception(const std::vector<heed::core::PersonCandidate>& candidates,
                     const std::vector<heed::core::Track>& tracks,
                     const std::vector<heed::core::FaceCrop>& faces);
  void setResult(const heed::core::PerceptionResult& result);
  void selectPerson(int track_id);

 signals:
  void personSelected(int track_id);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  void drawCandidates(QPainter& p) const;
  void drawTrack(QPainter& p, const core::Track& t) const;
  QRectF toWidget(const cv::Rect& r) const;

  QImage image_;
  std::vector<core::PersonCandidate> candidates_;
  std::vector<core::Track> tracks_;
  std::vector<core::FaceCrop> faces_;
  int selected_ = -1;
};

}  // namespace heed::widgets
