#pragma once
// Plays an MCAP recording of heed telemetry (one the console recorded, or heed-robot's session
// recording) into the console's views as if it arrived live: the same ConsoleSnapshots, at the
// recorded pace times a speed, paused, stepped frame by frame, looped, or sought. A seek hands
// over the latest value of every stream at that time (perception, maps, image, faces, robot
// state, stats), so no view goes blank. Opening indexes the file once: the time of every
// message per topic, every perception frame (for stepping) and the events as timeline markers
// (person found / lost, skill changes). A damaged or cut file plays up to what is readable and
// its problems are listed; a file that is not MCAP, or holds nothing the console shows, is
// refused with the reason.
// Threading: a QObject for a thread of its own; call its slots by queued invocation.
#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QTimer>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/console/console_snapshot.h"
#include "net/mcap/mcap_reader.h"
#include "widgets/playback_bar.h"

namespace heed::app::console {

struct PlaybackInfo {
  QString path;
  double start = 0, end = 0;  // s, recording time
  std::vector<widgets::PlaybackMarker> markers;
  std::size_t frames = 0;  // perception frames
  QStringList warnings;    // damaged chunks, missing summary, undecodable messages
};

class ConsolePlayer : public QObject {
  Q_OBJECT

 public:
  ConsolePlayer();
  ~ConsolePlayer() override;

 public slots:
  void open(const QString& path);  // opened() or failed()
  void play(bool on);
  void seek(double t);          // s, recording time, clamped to the recording
  void step(int direction);     // pauses; the next (+1) or previous (−1) perception frame
  void setSpeed(double speed);  // > 0
  void setLoop(bool on);
  void close();

 signals:
  void opened(const heed::app::console::PlaybackInfo& info);
  void failed(const QString& message);
  void snapshot(const heed::app::console::ConsoleSnapshot& s);
  void position(double t, bool playing);

 private:
  void index(PlaybackInfo& info);
  void tick();
  void rewindTo(std::uint64_t t_ns);  // sequential reading resumes after t
  std::uint64_t toNs(double t) const;
  double toSeconds(std::uint64_t ns) const { return static_cast<double>(ns) * 1e-9; }

  std::unique_ptr<net::McapReader> reader_;
  std::vector<std::string> topics_;                          // shown topics present in the file
  std::map<std::string, std::vector<std::uint64_t>> times_;  // per topic, log times (ns)
  std::vector<std::uint64_t> frames_;                        // perception log times
  std::uint64_t start_ = 0, end_ = 0, now_ = 0;
  struct Pending {
    std::string topic, payload;
    std::uint64_t time = 0;
  };
  std::optional<Pending> pending_;  // read, not yet due
  bool playing_ = false, loop_ = false;
  double speed_ = 1.0;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  std::uint64_t malformed_ = 0;
};

}  // namespace heed::app::console

Q_DECLARE_METATYPE(heed::app::console::PlaybackInfo)
