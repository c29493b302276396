#include "app/console/telemetry_worker.h"

#include "net/codec/perception_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"

namespace heed::app::console {

namespace {
constexpr std::size_t kKeepEvents = 200;  // per hand-over, in case the GUI stalls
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
}

void TelemetryWorker::take(const net::TelemetryMessage& m) {
  const std::string& t = m.topic;
  std::lock_guard lk(mu_);
  box_.robot_protocol = m.info.protocol_version;
  auto bad = [&] { ++box_.malformed; };
  if (t == net::topics::kPerception) {
    auto r = net::decodePerception(m.payload);
    if (!r) return bad();
    // Sent (robot wall clock, in the header) → received here, with the clocks' offset.
    if (m.info.publish_time > 0)
      box_.end_to_end_ms = (m.receive_time + offset_.load() - m.info.publish_time) * 1e3;
    box_.perception = std::move(*r);
  } else if (t == net::topics::kMaps) {
    auto r = net::decodePlanViewMaps(m.payload);
    if (!r) return bad();
    box_.maps = std::move(*r);
  } else if (t == net::topics::kImage) {
    auto r = net::decodeCameraImage(m.payload);
    if (!r) return bad();
    box_.image = std::move(*r);
  } else if (t == net::topics::kFaces) {
    auto r = net::decodeFaceCrops(m.payload);
    if (!r) return bad();
    box_.faces = std::move(*r);
  } else if (t == net::topics::kRobotState) {
    auto r = net::decodeRobotState(m.payload);
    if (!r) return bad();
    box_.state = std::move(*r);
  } else if (t == net::topics::kStats) {
    auto r = net::decodeStats(m.payload);
    if (!r) return bad();
    box_.stats = std::move(*r);
  } else if (t == net::topics::kEvent) {
    auto r = net::decodeEvent(m.payload);
    if (!r) return bad();
    if (box_.events.size() < kKeepEvents) box_.events.push_back(std::move(*r));
  } else if (t == net::topics::kCommandNotice) {
    auto r = net::decodeCommandNotice(m.payload);
    if (!r) return bad();
    if (box_.notices.size() < kKeepEvents) box_.notices.push_back(std::move(*r));
  } else if (t == net::topics::kLog) {
    auto r = net::decodeLog(m.payload);
    if (!r) return bad();
    if (box_.logs.size() < kKeepEvents) box_.logs.push_back(std::move(*r));
  }
}

void TelemetryWorker::flush() {
  ConsoleSnapshot out;
  {
    std::lock_guard lk(mu_);
    if (box_.empty()) return;
    out = std::move(box_);
    box_ = ConsoleSnapshot{};
    box_.malformed = out.malformed;
    box_.robot_protocol = out.robot_protocol;
  }
  emit snapshot(out);
}

}  // namespace heed::app::console
