#pragma once
// ConsoleBridge: the console's one link to a robot. It runs the TelemetryWorker and the
// CommandWorker on two threads of their own and passes their results to the GUI by queued
// signals; command() queues a command on the command thread. Nothing here blocks the GUI.
// Threading: create, call and destroy on the GUI thread.
#include <QObject>
#include <QThread>

#include "app/console/command_worker.h"
#include "app/console/console_snapshot.h"
#include "app/console/telemetry_worker.h"

namespace heed::app::console {

struct RobotEndpoints {
  QString telemetry = "tcp://127.0.0.1:7701";
  QString commands = "tcp://127.0.0.1:7702";
};

class ConsoleBridge : public QObject {
  Q_OBJECT

 public:
  explicit ConsoleBridge(const RobotEndpoints& endpoints, QObject* parent = nullptr);
  ~ConsoleBridge() override;
  const RobotEndpoints& endpoints() const { return endpoints_; }

 public slots:
  void command(const QString& tag, const heed::net::CommandBody& body);
  // Records every telemetry payload received from now on to an MCAP file (on the console).
  void startRecording(const QString& path);
  void stopRecording();

 signals:
  void snapshot(const heed::app::console::ConsoleSnapshot& s);
  void replied(const QString& tag, const heed::net::Reply& reply);
  void link(const heed::net::LinkStatus& status);
  void failed(const QString& message);
  void recording(const heed::app::console::RecordingStatus& status);

 private:
  RobotEndpoints endpoints_;
  QThread telemetry_thread_, command_thread_;
  TelemetryWorker* telemetry_ = nullptr;
  CommandWorker* commands_ = nullptr;
};

}  // namespace heed::app::console
