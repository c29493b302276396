#pragma once
// The console's telemetry side, on its own thread: a TelemetrySubscriber whose callback
// decodes each message (on the subscriber's thread) into a mailbox holding the latest value
// per stream; a timer on the worker's thread hands the mailbox to the GUI at ≤ 30 Hz as one
// ConsoleSnapshot (queued signal). The GUI never waits on it and never takes its lock.
// While recording, every payload also goes, as it arrived, to a SessionRecorder (whose own
// thread writes the MCAP file; a full queue drops and counts rather than waiting).
#include <QObject>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>

#include "app/console/console_snapshot.h"
#include "net/record/session_recorder.h"
#include "net/transport/telemetry_subscriber.h"

namespace heed::app::console {

// What the console's recording is doing, for the window's status.
struct RecordingStatus {
  bool on = false;
  QString path;
  std::uint64_t written = 0, dropped = 0, bytes = 0;
  QString error;  // why it could not start, or what failed while writing
};

class TelemetryWorker : public QObject {
  Q_OBJECT

 public:
  explicit TelemetryWorker(net::TelemetrySubscriberOptions options);
  ~TelemetryWorker() override;
  // Clock offset (robot − console, s) from the command link, for end-to-end latency.
  void setClockOffset(double seconds) { offset_ = seconds; }

 public slots:
  void start();  // on the worker thread
  void stop();
  void startRecording(const QString& path);  // replaces a recording in progress
  void stopRecording();

 signals:
  void snapshot(const heed::app::console::ConsoleSnapshot& s);
  void failed(const QString& message);
  void recording(const heed::app::console::RecordingStatus& status);

 private:
  void take(const net::TelemetryMessage& m);
  void flush();
  void reportRecording();  // under mu_, while recording
  net::TelemetrySubscriberOptions options_;
  std::unique_ptr<net::TelemetrySubscriber> sub_;
  QTimer* timer_ = nullptr;
  std::mutex mu_;  // mailbox (subscriber thread ↔ worker thread only)
  ConsoleSnapshot box_;
  std::atomic<double> offset_{0};
  std::unique_ptr<net::SessionRecorder> recorder_;  // under mu_ (take() writes to it)
  QString recording_path_;
  int flushes_ = 0;
  std::uint32_t shown_protocol_ = 0;  // what the GUI was last told (under mu_)
  std::uint64_t shown_malformed_ = 0;
};

}  // namespace heed::app::console

Q_DECLARE_METATYPE(heed::app::console::RecordingStatus)
