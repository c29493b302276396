#include "app/console/console_player.h"

#include <algorithm>
#include <cmath>

#include "app/console/snapshot_decoder.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"

namespace heed::app::console {

namespace {

namespace topics = net::topics;

// The streams the console shows. Latest-value streams first; the list streams (every message
// counts) are never skipped.
const std::vector<std::string>& shownTopics() {
  static const std::vector<std::string> kTopics = {
      topics::kPerception, topics::kMaps,          topics::kImage,
      topics::kFaces,      topics::kRobotState,    topics::kStats,
      topics::kEvent,      topics::kCommandNotice, topics::kLog};
  return kTopics;
}

bool listTopic(const std::string& t) {
  return t == topics::kEvent || t == topics::kCommandNotice || t == topics::kLog;
}

std::optional<widgets::PlaybackMarker> markerFor(const net::EventMessage& e, double t) {
  using Kind = widgets::PlaybackMarker::Kind;
  widgets::PlaybackMarker m;
  m.time = t;
  m.label = QString::fromStdString(e.text.empty() ? e.type : e.text);
  if (e.type == "PersonDetected" || e.type == "PersonFound") {
    m.kind = Kind::PersonFound;
  } else if (e.type == "PersonLost") {
    m.kind = Kind::PersonLost;
  } else if (e.type.rfind("Skill", 0) == 0) {
    m.kind = Kind::Skill;
    m.label = QString::fromStdString(e.source + ": " + (e.text.empty() ? e.type : e.text));
  } else if (e.type == "PersonTracked") {
    return std::nullopt;  // every frame of every person: not an event on a timeline
  }
  return m;
}

}  // namespace

ConsolePlayer::ConsolePlayer() = default;
ConsolePlayer::~ConsolePlayer() = default;

void ConsolePlayer::open(const QString& path) {
  close();
  auto r = net::McapReader::open(path.toStdString());
  if (!r) {
    emit failed(tr("Cannot play %1: %2").arg(path, QString::fromStdString(r.message())));
    return;
  }
  reader_ = std::move(*r);
  QStringList present;
  for (const auto& c : reader_->channels()) present << QString::fromStdString(c.topic);
  for (const std::string& t : shownTopics()) {
    if (reader_->channelByTopic(t)) topics_.push_back(t);
  }
  if (topics_.empty()) {
    reader_.reset();
    emit failed(
        tr("%1 holds no telemetry the console shows (its topics: %2)")
            .arg(path, present.isEmpty() ? tr("none") : present.join(QStringLiteral(", "))));
    return;
  }
  PlaybackInfo info;
  info.path = path;
  index(info);
  if (frames_.empty() && times_.empty()) {
    reader_.reset();
    emit failed(tr("%1 holds no readable messages%2")
                    .arg(path, info.warnings.isEmpty()
                                   ? QString()
                                   : QStringLiteral(": ") + info.warnings.front()));
    return;
  }
  if (!timer_) {
    timer_ = new QTimer(this);
    timer_->setInterval(33);
    connect(timer_, &QTimer::timeout, this, &ConsolePlayer::tick);
  }
  emit opened(info);
  seek(0);
}

void ConsolePlayer::index(PlaybackInfo& info) {
  reader_->select({0, ~0ull, topics_});
  std::vector<std::pair<net::EventMessage, std::uint64_t>> events;
  while (auto m = reader_->next()) {
    const auto* c = reader_->channel(m->channel_id);
    if (!c) continue;
    times_[c->topic].push_back(m->log_time);
    if (c->topic == topics::kPerception) frames_.push_back(m->log_time);
    if (c->topic == topics::kEvent) {
      auto e = net::decodeEvent(m->data);
      if (e)
        events.emplace_back(std::move(*e), m->log_time);
      else
        ++malformed_;
    }
  }
  // The timeline is the file's whole time range (streams the console does not show count too:
  // t = 0 is the recording's first message, as any MCAP tool counts it).
  start_ = reader_->startTime();
  end_ = std::max(start_, reader_->endTime());
  for (const auto& [topic, t] : times_) {
    start_ = std::min(start_, t.front());
    end_ = std::max(end_, t.back());
  }
  info.start = 0;
  info.end = toSeconds(end_ - start_);
  info.frames = frames_.size();
  for (const auto& [e, t] : events) {
    if (auto m = markerFor(e, toSeconds(t - start_))) info.markers.push_back(*m);
  }
  for (const auto& w : reader_->warnings()) info.warnings << QString::fromStdString(w);
  if (malformed_) info.warnings << tr("%1 events could not be decoded").arg(malformed_);
}

std::uint64_t ConsolePlayer::toNs(double t) const {
  if (!(t > 0)) return start_;
  const double ns = std::round(t * 1e9);
  return ns >= static_cast<double>(end_ - start_) ? end_ : start_ + static_cast<std::uint64_t>(ns);
}

void ConsolePlayer::seek(double t) {
  if (!reader_) return;
  now_ = toNs(t);
  // The latest value of every stream at this time (lists: only what falls exactly here). A
  // stream that has not begun yet shows its first value: at the very start the image and maps
  // arrive a few ms after the first perception, and a view must not stay blank for that.
  ConsoleSnapshot s;
  for (const std::string& topic : topics_) {
    if (listTopic(topic)) continue;
    const auto& v = times_[topic];
    if (v.empty()) continue;
    auto it = std::upper_bound(v.begin(), v.end(), now_);
    const std::uint64_t at = it == v.begin() ? v.front() : *(it - 1);
    reader_->select({at, at, {topic}});
    std::string payload;
    while (auto m = reader_->next()) payload.assign(m->data);
    if (!payload.empty() && !decodeInto(s, topic, payload)) ++malformed_;
  }
  s.malformed = malformed_;
  rewindTo(now_);
  emit snapshot(s);
  emit position(toSeconds(now_ - start_), playing_);
}

void ConsolePlayer::rewindTo(std::uint64_t t) {
  reader_->select({t + 1, ~0ull, topics_});
  pending_.reset();
}

void ConsolePlayer::step(int direction) {
  if (!reader_ || frames_.empty()) return;
  play(false);
  std::uint64_t to = 0;
  if (direction > 0) {
    auto it = std::upper_bound(frames_.begin(), frames_.end(), now_);
    to = it == frames_.end() ? frames_.back() : *it;
  } else {
    auto it = std::lower_bound(frames_.begin(), frames_.end(), now_);
    to = it == frames_.begin() ? frames_.front() : *(it - 1);
  }
  seek(toSeconds(to - start_) + 1e-10);  // rounding to the ns below must not miss the frame
}

void ConsolePlayer::play(bool on) {
  if (!reader_) return;
  if (on && now_ >= end_) seek(0);  // play again from the start
  playing_ = on;
  if (on) {
    clock_.restart();
    timer_->start();
  } else {
    timer_->stop();
  }
  emit position(toSeconds(now_ - start_), playing_);
}

void ConsolePlayer::setSpeed(double speed) {
  if (speed > 0 && std::isfinite(speed)) speed_ = speed;
}

void ConsolePlayer::setLoop(bool on) { loop_ = on; }

void ConsolePlayer::tick() {
  if (!playing_ || !reader_) return;
  const double elapsed = static_cast<double>(clock_.nsecsElapsed()) * speed_;
  clock_.restart();
  now_ = std::min(end_, now_ + static_cast<std::uint64_t>(elapsed));
  // Everything due up to now: the list streams message by message; of the others only the
  // last one is decoded (at 4× a frame's maps and image are not decoded three times for nothing).
  ConsoleSnapshot s;
  std::map<std::string, std::string> latest;
  while (true) {
    if (!pending_) {
      auto m = reader_->next();
      if (!m) break;
      const auto* c = reader_->channel(m->channel_id);
      pending_ = Pending{c ? c->topic : std::string(), std::string(m->data), m->log_time};
    }
    if (pending_->time > now_) break;
    if (listTopic(pending_->topic)) {
      if (!decodeInto(s, pending_->topic, pending_->payload)) ++malformed_;
    } else {
      latest[pending_->topic] = std::move(pending_->payload);
    }
    pending_.reset();
  }
  for (const auto& [topic, payload] : latest) {
    if (!decodeInto(s, topic, payload)) ++malformed_;
  }
  s.malformed = malformed_;
  if (!s.empty()) emit snapshot(s);
  if (now_ >= end_) {
    if (loop_) {
      seek(0);
      return;
    }
    playing_ = false;
    timer_->stop();
  }
  emit position(toSeconds(now_ - start_), playing_);
}

void ConsolePlayer::close() {
  if (timer_) timer_->stop();
  playing_ = false;
  reader_.reset();
  topics_.clear();
  times_.clear();
  frames_.clear();
  pending_.reset();
  start_ = end_ = now_ = 0;
  malformed_ = 0;
}

}  // namespace heed::app::console
