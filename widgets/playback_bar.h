#pragma once
// The playback timeline of a recording: previous frame, play/pause, next frame, the position
// ("12.3 s / 60.0 s", relative to the recording's start), a track to click or drag to seek
// with the recording's events drawn as coloured ticks, speed, loop and the file's name. It
// only asks (playToggled, seekRequested, stepRequested …); the player answers through
// setPosition and setPlaying, ignored while the operator drags the playhead. Keys while the
// bar has focus: Space play/pause, Left/Right a frame, Home/End the start/end; a window
// shortcut on Space (the emergency stop) wins over the bar's. GUI thread only.
#include <vector>

#include <QString>
#include <QWidget>

class QAbstractButton;
class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace heed::widgets {

struct PlaybackMarker {
  enum class Kind { PersonFound, PersonLost, Skill, Other };
  double time = 0;  // s, recording time
  Kind kind = Kind::Other;
  QString label;  // e.g. "person 3 found", "skill FollowPerson started"
};

class PlaybackTrack;
class PlaybackSourceLabel;

class PlaybackBar : public QWidget {
  Q_OBJECT
 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  void setSource(const QString& name);          // the recording's file name, shown
  void setRange(double start_s, double end_s);  // recording time range, s; end <= start: none
  void setMarkers(std::vector<PlaybackMarker> markers);  // kept in time order
  void setPosition(double t);     // from the player as it plays or after a seek; emits nothing
  void setPlaying(bool playing);  // the player's state; emits nothing

  double position() const { return position_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }  // 0.25, 0.5, 1, 2, 4; default 1
  bool loop() const { return loop_; }      // default false
  const std::vector<PlaybackMarker>& markers() const { return markers_; }
  bool hasRange() const { return end_ > start_; }
  double rangeStart() const { return start_; }
  double rangeEnd() const { return end_; }
  QString timeText() const;    // the position label as shown
  QString sourceText() const;  // the full source name (the label may elide it)
  // The tooltip over the track at x: the markers within a few pixels, one per line with
  // their time; empty when there are none.
  QString markerToolTip(int x) const;

  // For tests: the controls.
  QAbstractButton* playButton() const;
  QAbstractButton* previousButton() const;
  QAbstractButton* nextButton() const;
  QWidget* track() const;  // the timeline area that is clicked/dragged to seek
  QComboBox* speedBox() const { return speed_box_; }
  QAbstractButton* loopBox() const;

  // x pixel in track() coordinates of a time, and back (clamped to the range).
  int xForTime(double t) const;
  double timeForX(int x) const;

 signals:
  void playToggled(bool play);        // the operator pressed play/pause
  void seekRequested(double t);       // clicked/dragged on the track, or Home/End keys
  void stepRequested(int direction);  // -1 previous frame, +1 next frame
  void speedChanged(double speed);
  void loopToggled(bool loop);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  bool event(QEvent* event) override;
  // A drag ends when the bar is hidden (no release will come). Here, not in the track: a
  // track's own hideEvent also runs while the bar is being destroyed, when it is no longer one.
  void hideEvent(QHideEvent* event) override;

 private:
  friend class PlaybackTrack;
  void seekTo(double t);  // the operator's seek: moves the playhead now, emits seekRequested
  void setDragging(bool dragging) { dragging_ = dragging; }
  void refreshIcons();  // the media icons, again after a style or palette change
  void showPosition();  // the time label and the playhead
  void updateEnabled();
  QString formatTime(double t) const;

  QToolButton* previous_ = nullptr;
  QToolButton* play_ = nullptr;
  QToolButton* next_ = nullptr;
  QLabel* time_ = nullptr;
  PlaybackTrack* track_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QCheckBox* loop_box_ = nullptr;
  PlaybackSourceLabel* source_ = nullptr;
  std::vector<PlaybackMarker> markers_;
  double start_ = 0;
  double end_ = 0;
  double position_ = 0;
  double speed_ = 1;
  bool playing_ = false;
  bool loop_ = false;
  bool dragging_ = false;
};

}  // namespace heed::widgets
