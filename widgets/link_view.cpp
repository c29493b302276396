#include "widgets/link_view.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "net/protocol.h"

namespace heed::widgets {

namespace {
QString rate(double bytes_per_s) {
  if (bytes_per_s >= 1e6) return QStringLiteral("%1 MB/s").arg(bytes_per_s / 1e6, 0, 'f', 2);
  if (bytes_per_s >= 1e3) return QStringLiteral("%1 kB/s").arg(bytes_per_s / 1e3, 0, 'f', 1);
  return QStringLiteral("%1 B/s").arg(bytes_per_s, 0, 'f', 0);
}

QTableWidgetItem* cell(const QString& text, bool right = true) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  if (right) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}
}  // namespace

LinkView::LinkView(QWidget* parent)
    : QWidget(parent),
      endpoint_(new QLabel(tr("—"), this)),
      state_(new QLabel(this)),
      rtt_(new QLabel(tr("—"), this)),
      latency_(new QLabel(tr("—"), this)),
      heartbeats_(new QLabel(tr("—"), this)),
      perception_(new QLabel(tr("—"), this)),
      version_(new QLabel(this)),
      streams_(new QTableWidget(0, 7, this)) {
  QFont big = state_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.2);
  state_->setFont(big);
  version_->setWordWrap(true);
  endpoint_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* form = new QFormLayout;
  form->addRow(tr("Robot"), endpoint_);
  form->addRow(tr("Link"), state_);
  form->addRow(tr("Round trip"), rtt_);
  form->addRow(tr("End-to-end latency"), latency_);
  form->addRow(tr("Heartbeats"), heartbeats_);
  form->addRow(tr("Perception"), perception_);
  streams_->setHorizontalHeaderLabels({tr("Stream"), tr("Rate (Hz)"), tr("Bandwidth"), tr("Sent"),
                                       tr("Dropped"), tr("Gaps"), tr("Latency p50 / p95 (ms)")});
  streams_->verticalHeader()->setVisible(false);
  streams_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  streams_->horizontalHeader()->setStretchLastSection(true);
  streams_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(version_);
  layout->addWidget(streams_, 1);
  setLinkStatus({});
  setProtocolVersions(net::kProtocolVersion, net::kProtocolVersion);
}

QString LinkView::stateText() const { return state_->text(); }
QString LinkView::versionText() const { return version_->text(); }
QString LinkView::latencyText() const { return latency_->text(); }

void LinkView::setEndpoint(const QString& endpoint) { endpoint_->setText(endpoint); }

void LinkView::setLinkStatus(const net::LinkStatus& link) {
  state_->setText(link.up ? tr("connected") : tr("down"));
  state_->setStyleSheet(link.up ? QStringLiteral("color: #070") : QStringLiteral("color: #b00"));
  rtt_ms_ = link.rtt_ms;
  rtt_->setText(link.rtt_ms < 0 ? tr("— (no heartbeat answered yet)")
                                : tr("%1 ms").arg(link.rtt_ms, 0, 'f', 1));
  heartbeats_->setText(tr("%1 of %2 answered · %3 reconnects · %4 timeouts")
                           .arg(link.heartbeats_answered)
                           .arg(link.heartbeats_sent)
                           .arg(link.reconnects)
                           .arg(link.timeouts));
}

void LinkView::setEndToEndLatency(double ms) {
  latency_->setText(ms < 0 ? tr("—") : tr("%1 ms").arg(ms, 0, 'f', 1));
}

void LinkView::setStats(const net::Stats& stats) {
  perception_->setText(tr("%1 Hz · %2 ms median · %3 ms p95 · recorder dropped %4 · malformed %5")
                           .arg(stats.perception_rate, 0, 'f', 1)
                           .arg(stats.perception_p50, 0, 'f', 1)
                           .arg(stats.perception_p95, 0, 'f', 1)
                           .arg(stats.recorder_dropped)
                           .arg(stats.malformed));
  streams_->setRowCount(static_cast<int>(stats.streams.size()));
  for (int r = 0; r < static_cast<int>(stats.streams.size()); ++r) {
    const net::StreamStats& s = stats.streams[size_t(r)];
    streams_->setItem(r, 0, cell(QString::fromStdString(s.topic), false));
    streams_->setItem(r, 1, cell(QString::number(s.rate, 'f', 1)));
    streams_->setItem(r, 2, cell(rate(s.bandwidth)));
    streams_->setItem(r, 3, cell(QString::number(s.sent)));
    auto* dropped = cell(QString::number(s.dropped));
    if (s.dropped > 0) dropped->setForeground(QColor(180, 0, 0));
    streams_->setItem(r, 4, dropped);
    auto* gaps = cell(QString::number(s.sequence_gaps));
    if (s.sequence_gaps > 0) gaps->setForeground(QColor(180, 0, 0));
    streams_->setItem(r, 5, gaps);
    streams_->setItem(
        r, 6,
        cell(
            QStringLiteral("%1 / %2").arg(s.latency_p50, 0, 'f', 1).arg(s.latency_p95, 0, 'f', 1)));
  }
}

void LinkView::setProtocolVersions(std::uint32_t robot, std::uint32_t console) {
  if (robot == console) {
    version_->setText(tr("Protocol v%1").arg(console));
    version_->setStyleSheet({});
    return;
  }
  version_->setText(tr("Robot speaks protocol v%1, this console v%2: messages may not decode; "
                       "use a console of the robot's version")
                        .arg(robot)
                        .arg(console));
  version_->setStyleSheet(QStringLiteral("color: white; background: #b00; padding: 4px"));
}

}  // namespace heed::widgets
