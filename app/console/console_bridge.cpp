#include "app/console/console_bridge.h"

namespace heed::app::console {

ConsoleBridge::ConsoleBridge(const RobotEndpoints& e, QObject* parent)
    : QObject(parent), endpoints_(e) {
  qRegisterMetaType<ConsoleSnapshot>();
  qRegisterMetaType<net::CommandBody>();
  qRegisterMetaType<net::Reply>();
  qRegisterMetaType<net::LinkStatus>();
  qRegisterMetaType<RecordingStatus>();
  net::TelemetrySubscriberOptions so;
  so.endpoint = e.telemetry.toStdString();
  so.security.curve = false;
  so.security.allow_plaintext_on_loopback = true;
  net::CommandClientOptions co;
  co.endpoint = e.commands.toStdString();
  co.security.curve = false;
  co.security.allow_plaintext_on_loopback = true;
  co.timeout = std::chrono::milliseconds(1500);
  co.retries = 2;
  telemetry_ = new TelemetryWorker(so);
  commands_ = new CommandWorker(co);
  telemetry_->moveToThread(&telemetry_thread_);
  commands_->moveToThread(&command_thread_);
  connect(&telemetry_thread_, &QThread::started, telemetry_, &TelemetryWorker::start);
  connect(&command_thread_, &QThread::started, commands_, &CommandWorker::start);
  connect(&telemetry_thread_, &QThread::finished, telemetry_, &QObject::deleteLater);
  connect(&command_thread_, &QThread::finished, commands_, &QObject::deleteLater);
  connect(telemetry_, &TelemetryWorker::snapshot, this, &ConsoleBridge::snapshot);
  connect(telemetry_, &TelemetryWorker::failed, this, &ConsoleBridge::failed);
  connect(telemetry_, &TelemetryWorker::recording, this, &ConsoleBridge::recording);
  connect(commands_, &CommandWorker::replied, this, &ConsoleBridge::replied);
  connect(commands_, &CommandWorker::failed, this, &ConsoleBridge::failed);
  connect(commands_, &CommandWorker::link, this, [this](const net::LinkStatus& s) {
    telemetry_->setClockOffset(s.clock_offset_s);
    emit link(s);
  });
  telemetry_thread_.start();
  command_thread_.start();
}

ConsoleBridge::~ConsoleBridge() {
  // A command waiting for its reply returns at once; the workers are deleted on their own
  // threads as those finish (their destructors stop the subscriber and the timers).
  commands_->shutdownLink();
  telemetry_thread_.quit();
  command_thread_.quit();
  telemetry_thread_.wait();
  command_thread_.wait();
}

void ConsoleBridge::command(const QString& tag, const net::CommandBody& body) {
  QMetaObject::invokeMethod(
      commands_, [w = commands_, tag, body] { w->send(tag, body); }, Qt::QueuedConnection);
}

void ConsoleBridge::startRecording(const QString& path) {
  QMetaObject::invokeMethod(
      telemetry_, [w = telemetry_, path] { w->startRecording(path); }, Qt::QueuedConnection);
}

void ConsoleBridge::stopRecording() {
  QMetaObject::invokeMethod(
      telemetry_, [w = telemetry_] { w->stopRecording(); }, Qt::QueuedConnection);
}

}  // namespace heed::app::console
