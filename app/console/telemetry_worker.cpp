#include "app/console/telemetry_worker.h"

#include "app/console/snapshot_decoder.h"
#include "net/protocol.h"

namespace heed::app::console {

namespace {
RecordingStatus statusOf(const net::SessionRecorder& rec, bool on, const QString& path) {
  const auto st = rec.stats();
  RecordingStatus s;
  s.on = on;
  s.path = path;
  s.written = st.written;
  s.dropped = st.dropped;
  s.bytes = st.file_bytes;
  if (st.failed) s.error = QString::fromStdString(st.last_error);
  return s;
}
}  // namespace

TelemetryWorker::TelemetryWorker(net::TelemetrySubscriberOptions options)
    : options_(std::move(options)) {}

TelemetryWorker::~TelemetryWorker() { stop(); }

void TelemetryWorker::start() {
  auto o = options_;
  o.on_message = [this](const net::TelemetryMessage& m) { take(m); };
  auto sub = net::TelemetrySubscriber::create(o);
  if (!sub) {
    emit failed(QString::fromStdString("telemetry: " + sub.message()));
    return;
  }
  sub_ = std::move(*sub);
  timer_ = new QTimer(this);
  timer_->setInterval(33);
  connect(timer_, &QTimer::timeout, this, &TelemetryWorker::flush);
  timer_->start();
}

void TelemetryWorker::stop() {
  if (timer_) timer_->stop();
  sub_.reset();  // joins the subscriber thread: no callback runs after this
  stopRecording();
}

void TelemetryWorker::startRecording(const QString& path) {
  stopRecording();
  auto rec = std::make_unique<net::SessionRecorder>();
  if (auto st = rec->open(path.toStdString()); !st) {
    RecordingStatus s;
    s.path = path;
    s.error = QString::fromStdString("cannot record: " + st.message());
    emit recording(s);
    return;
  }
  recording_path_ = path;
  const RecordingStatus s = statusOf(*rec, true, path);
  {
    std::lock_guard lk(mu_);
    recorder_ = std::move(rec);
  }
  emit recording(s);
}

void TelemetryWorker::stopRecording() {
  std::unique_ptr<net::SessionRecorder> rec;
  {
    std::lock_guard lk(mu_);
    rec = std::move(recorder_);
  }
  if (!rec) return;
  const core::Status closed = rec->close();  // drains the queue and writes the summary
  RecordingStatus s = statusOf(*rec, false, recording_path_);
  if (!closed) s.error = QString::fromStdString(closed.message());
  emit recording(s);
}

void TelemetryWorker::take(const net::TelemetryMessage& m) {
  std::lock_guard lk(mu_);
  box_.robot_protocol = m.info.protocol_version;
  if (recorder_) (void)recorder_->writeRaw(m.topic, m.receive_time, m.payload);
  if (!decodeInto(box_, m.topic, m.payload)) {
    ++box_.malformed;
    return;
  }
  // Sent (robot wall clock, in the header) → received here, with the clocks' offset.
  if (m.topic == net::topics::kPerception && m.info.publish_time > 0)
    box_.end_to_end_ms = (m.receive_time + offset_.load() - m.info.publish_time) * 1e3;
}

void TelemetryWorker::reportRecording() {
  // Queued to the GUI: emitting under the lock waits on nothing.
  emit recording(statusOf(*recorder_, true, recording_path_));
}

void TelemetryWorker::flush() {
  ConsoleSnapshot out;
  {
    std::lock_guard lk(mu_);
    if (recorder_ && ++flushes_ % 15 == 0) reportRecording();  // about twice a second
    // A robot of another protocol version sends nothing this console decodes: its version
    // (and the count of what could not be decoded) must reach the window all the same.
    const bool news = box_.robot_protocol != shown_protocol_ || box_.malformed != shown_malformed_;
    if (box_.empty() && !news) return;
    shown_protocol_ = box_.robot_protocol;
    shown_malformed_ = box_.malformed;
    out = std::move(box_);
    box_ = ConsoleSnapshot{};
    box_.malformed = out.malformed;
    box_.robot_protocol = out.robot_protocol;
  }
  emit snapshot(out);
}

}  // namespace heed::app::console
