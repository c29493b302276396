#include "widgets/interest_history_chart.h"

#include <algorithm>

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

#include "widgets/track_palette.h"

namespace heed::widgets {

InterestHistoryChart::InterestHistoryChart(QWidget* parent)
    : QChartView(new QChart, parent), time_(new QValueAxis(this)), interest_(new QValueAxis(this)) {
  QChart* c = chart();
  c->legend()->setAlignment(Qt::AlignRight);
  c->setMargins(QMargins(4, 4, 4, 4));
  c->setTitle(tr("Interest over time"));
  time_->setTitleText(tr("time (s)"));
  time_->setLabelFormat(QStringLiteral("%.0f"));
  time_->setRange(-window_, 0);
  interest_->setTitleText(tr("interest"));
  interest_->setRange(0, 1);
  interest_->setTickCount(3);
  interest_->setLabelFormat(QStringLiteral("%.1f"));
  c->addAxis(time_, Qt::AlignBottom);
  c->addAxis(interest_, Qt::AlignLeft);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(160);
}

QLineSeries* InterestHistoryChart::series(int track_id) const {
  const auto it = series_.find(track_id);
  return it == series_.end() ? nullptr : it->second;
}

void InterestHistoryChart::addSample(int track_id, double stamp, double interest) {
  QLineSeries*& s = series_[track_id];
  if (!s) {
    s = new QLineSeries(this);
    s->setName(tr("#%1").arg(track_id));
    chart()->addSeries(s);
    s->attachAxis(time_);
    s->attachAxis(interest_);
    restyle();
  }
  s->append(stamp, interest);
  latest_ = std::max(latest_, stamp);
  // Drop what left the window, in every series, so memory stays bounded.
  for (auto it = series_.begin(); it != series_.end();) {
    QLineSeries* line = it->second;
    int old = 0;
    while (old < line->count() && line->at(old).x() < latest_ - window_) ++old;
    if (old > 0) line->removePoints(0, old);
    if (line->count() == 0) {
      chart()->removeSeries(line);
      delete line;
      it = series_.erase(it);
    } else {
      ++it;
    }
  }
  // From the oldest sample kept (not an empty window before the first one) to now.
  double oldest = latest_;
  for (const auto& [id, line] : series_) oldest = std::min(oldest, line->at(0).x());
  time_->setRange(oldest, std::max(latest_, oldest + 1.0));
  time_->applyNiceNumbers();
}

void InterestHistoryChart::removePerson(int track_id) {
  if (QLineSeries* s = series(track_id)) {
    chart()->removeSeries(s);
    delete s;
    series_.erase(track_id);
  }
}

void InterestHistoryChart::selectPerson(int track_id) {
  selected_ = track_id;
  restyle();
}

void InterestHistoryChart::restyle() {
  for (auto& [id, s] : series_) {
    QColor c = trackColor(id);
    if (selected_ >= 0 && id != selected_) c.setAlpha(110);
    QPen pen(c, id == selected_ ? 3.0 : 1.5);
    s->setPen(pen);
  }
}

}  // namespace heed::widgets
