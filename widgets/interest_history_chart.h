#pragma once
// Interest over time, one line per person (Qt Charts), the selected person drawn bold and the
// others thin; the last `window` seconds are shown and older samples dropped. GUI thread only.
#include <map>

#include <QChartView>

class QLineSeries;
class QValueAxis;

namespace heed::widgets {

class InterestHistoryChart : public QChartView {
  Q_OBJECT
 public:
  explicit InterestHistoryChart(QWidget* parent = nullptr);

  void setWindow(double seconds) { window_ = seconds; }
  // One sample (stamp in s, interest ∈ [0, 1]); stamps are expected to grow.
  void addSample(int track_id, double stamp, double interest);
  void removePerson(int track_id);
  void selectPerson(int track_id);
  int seriesCount() const { return static_cast<int>(series_.size()); }
  QLineSeries* series(int track_id) const;

 private:
  void restyle();

  std::map<int, QLineSeries*> series_;
  QValueAxis* time_;
  QValueAxis* interest_;
  double window_ = 60.0;
  double latest_ = 0;
  int selected_ = -1;
};

}  // namespace heed::widgets
