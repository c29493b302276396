#pragma once
// The health of the link to the robot: endpoint, up or down, heartbeat round trip, end-to-end
// latency, the robot's per-stream rates and drops, and a warning when the robot speaks
// another protocol version than this console. Fed net's plain link and statistics values on
// the GUI thread.
#include <cstdint>

#include <QWidget>

#include "net/link_status.h"
#include "net/telemetry_messages.h"

class QLabel;
class QTableWidget;

namespace heed::widgets {

class LinkView : public QWidget {
  Q_OBJECT
 public:
  explicit LinkView(QWidget* parent = nullptr);

  QTableWidget* streams() const { return streams_; }
  QString stateText() const;
  QString versionText() const;
  QString latencyText() const;

 public slots:
  void setEndpoint(const QString& endpoint);
  void setLinkStatus(const heed::net::LinkStatus& link);
  void setStats(const heed::net::Stats& stats);
  // Robot publish time → shown here (ms), from the telemetry headers and the clock offset.
  void setEndToEndLatency(double ms);
  void setProtocolVersions(std::uint32_t robot, std::uint32_t console);

 private:
  QLabel* endpoint_;
  QLabel* state_;
  QLabel* rtt_;
  QLabel* latency_;
  QLabel* heartbeats_;
  QLabel* perception_;
  QLabel* version_;
  QTableWidget* streams_;
  double rtt_ms_ = -1;
};

}  // namespace heed::widgets
