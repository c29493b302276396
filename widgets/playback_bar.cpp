#include "widgets/playback_bar.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QStyle>
#include <QToolButton>
#include <QToolTip>

namespace heed::widgets {

namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1, 2, 4};
constexpr int kDefaultSpeedIndex = 2;
constexpr int kTrackMargin = 9;   // px each side of the groove: room for the knob and its halo
constexpr int kTrackHeight = 28;  // px, the least that stays easy to hit
constexpr int kMarkerHitPx = 4;   // px either side of a tick that still shows its tooltip
constexpr int kMaxTipLines = 12;  // markers listed in one tooltip before "… and N more"
constexpr int kSourceMaxChars = 40;

// Vertical layout of the track: ticks above the groove, the whole centred in the track's
// height (22 px from the top of the ticks to the bottom of the knob).
struct TrackGeometry {
  int tick_top, tick_height = 10, groove_top, groove_height = 6, knob_radius = 5;
  explicit TrackGeometry(int height) : tick_top((height - 22) / 2), groove_top(tick_top + 13) {}
  int grooveCentre() const { return groove_top + groove_height / 2; }
};

// Indexed by PlaybackMarker::Kind. Saturated enough for a light and a dark window alike.
constexpr QRgb kMarkerColors[] = {qRgb(46, 170, 60), qRgb(230, 90, 40), qRgb(60, 125, 220),
                                  qRgb(145, 145, 145)};
const char* const kKindNames[] = {QT_TRANSLATE_NOOP("heed::widgets::PlaybackBar", "person found"),
                                  QT_TRANSLATE_NOOP("heed::widgets::PlaybackBar", "person lost"),
                                  QT_TRANSLATE_NOOP("heed::widgets::PlaybackBar", "skill"),
                                  QT_TRANSLATE_NOOP("heed::widgets::PlaybackBar", "event")};

std::size_t kindIndex(PlaybackMarker::Kind kind) {
  return std::min(static_cast<std::size_t>(kind), std::size(kMarkerColors) - 1);
}

QColor mix(const QColor& a, const QColor& b, float f) {
  const auto m = [f](float x, float y) { return x + (y - x) * f; };
  return QColor::fromRgbF(m(a.redF(), b.redF()), m(a.greenF(), b.greenF()),
                          m(a.blueF(), b.blueF()));
}

// The buttons take no focus: the bar holds it, so Space always means play/pause and never
// "press the button that happens to have focus".
QToolButton* mediaButton(QWidget* parent, const QString& tip) {
  auto* b = new QToolButton(parent);
  b->setFocusPolicy(Qt::NoFocus);
  b->setToolTip(tip);
  return b;
}

// The style's media icon in the button text colour: the pixmaps are dark whatever the
// palette, and all but vanish on a dark one.
void setMediaIcon(QToolButton* b, QStyle::StandardPixmap which, const QString& glyph) {
  const QIcon standard = b->style()->standardIcon(which, nullptr, b);
  QIcon icon;
  for (const auto& [mode, group] : {std::pair{QIcon::Normal, QPalette::Active},
                                    std::pair{QIcon::Disabled, QPalette::Disabled}}) {
    QPixmap pm = standard.pixmap(b->iconSize(), b->devicePixelRatioF());
    if (pm.isNull()) break;
    QPainter p(&pm);
    p.setCompositionMode(QPainter::CompositionMode_SourceIn);
    p.fillRect(pm.rect(), b->palette().color(group, QPalette::ButtonText));
    p.end();
    icon.addPixmap(pm, mode);
  }
  b->setIcon(icon);
  b->setText(glyph);  // shown only when the style has no icon; also the accessible name
}
}  // namespace

// The recording's file name, elided in the middle (the date and extension stay readable)
// when the bar is narrow; the full name is its tooltip. It takes its share of the width by
// stretch, never more than the name needs, so a narrow bar shortens the name, not the track.
class PlaybackSourceLabel : public QWidget {
 public:
  explicit PlaybackSourceLabel(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  }
  void setFullText(const QString& text) {
    text_ = text;
    setToolTip(text);
    fitWidth();
    update();
  }
  const QString& fullText() const { return text_; }
  QSize sizeHint() const override { return {maximumWidth(), fontMetrics().height()}; }

 protected:
  void changeEvent(QEvent* e) override {
    if (e->type() == QEvent::FontChange) fitWidth();
    QWidget::changeEvent(e);
  }
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const QString shown = fontMetrics().elidedText(text_, Qt::ElideMiddle, width());
    style()->drawItemText(&p, rect(), Qt::AlignLeft | Qt::AlignVCenter, palette(), isEnabled(),
                          shown, QPalette::WindowText);
  }

 private:
  void fitWidth() {
    const QFontMetrics fm = fontMetrics();
    const int full = fm.horizontalAdvance(text_) + 1;
    setMinimumWidth(std::min(full, fm.averageCharWidth() * 6));
    setMaximumWidth(std::min(full, fm.averageCharWidth() * kSourceMaxChars));
  }
  QString text_;
};

// The timeline: groove, played part, the recording's events as ticks above the groove, and
// the playhead. Press and drag seek; hovering a tick shows what happened there.
class PlaybackTrack : public QWidget {
 public:
  explicit PlaybackTrack(PlaybackBar* bar) : QWidget(bar), bar_(bar) {
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  }
  QSize sizeHint() const override { return {240, kTrackHeight}; }
  QSize minimumSizeHint() const override { return {60, kTrackHeight}; }

 protected:
  bool event(QEvent* e) override {
    if (e->type() == QEvent::ToolTip) {
      const auto* help = static_cast<QHelpEvent*>(e);
      if (!showMarkerTip(help->pos(), help->globalPos())) e->ignore();
      return true;
    }
    return QWidget::event(e);
  }
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override {
    if (e->button() != Qt::LeftButton) return QWidget::mousePressEvent(e);
    bar_->setFocus(Qt::MouseFocusReason);
    QToolTip::hideText();
    bar_->setDragging(true);
    last_t_ = std::numeric_limits<double>::quiet_NaN();
    seekAt(e->position().toPoint().x());
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (bar_->dragging_ && (e->buttons() & Qt::LeftButton))
      seekAt(e->position().toPoint().x());
    else if (!e->buttons())
      showMarkerTip(e->position().toPoint(), e->globalPosition().toPoint());
  }
  void mouseReleaseEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton) bar_->setDragging(false);
  }
  void changeEvent(QEvent* e) override {
    if (e->type() == QEvent::EnabledChange && !isEnabled()) bar_->setDragging(false);
    QWidget::changeEvent(e);
  }

 private:
  void seekAt(int x) {
    const double t = bar_->timeForX(x);
    if (t == last_t_) return;  // dragging past an end, or straight up and down
    last_t_ = t;
    bar_->seekTo(t);
  }
  bool showMarkerTip(const QPoint& pos, const QPoint& global) {
    const QString tip = bar_->markerToolTip(pos.x());
    if (tip.isEmpty()) {
      if (tip_shown_) QToolTip::hideText();
      tip_shown_ = false;
      return false;
    }
    QToolTip::showText(global, tip, this,
                       QRect(pos.x() - kMarkerHitPx, 0, 2 * kMarkerHitPx + 1, height()));
    tip_shown_ = true;
    return true;
  }

  PlaybackBar* bar_;
  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  bool tip_shown_ = false;
};

void PlaybackTrack::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QPalette& pal = palette();
  const TrackGeometry g(height());
  const int left = kTrackMargin;
  const int right = width() - kTrackMargin;
  const QRectF groove(left, g.groove_top, std::max(0, right - left), g.groove_height);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(mix(pal.color(QPalette::Window), pal.color(QPalette::WindowText), 0.25f));
  p.drawRoundedRect(groove, 3, 3);
  if (!bar_->hasRange()) return;

  const int x = bar_->xForTime(bar_->position());
  p.setPen(Qt::NoPen);
  p.setBrush(pal.color(QPalette::Highlight));
  p.drawRoundedRect(QRectF(left, g.groove_top, x - left, g.groove_height), 3, 3);

  // Ticks are whole pixels, 3 wide, so a one-off event stays visible and crisp.
  p.setRenderHint(QPainter::Antialiasing, false);
  for (const PlaybackMarker& m : bar_->markers()) {
    if (m.time < bar_->rangeStart() || m.time > bar_->rangeEnd()) continue;
    p.fillRect(QRect(bar_->xForTime(m.time) - 1, g.tick_top, 3, g.tick_height),
               QColor(kMarkerColors[kindIndex(m.kind)]));
  }

  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(pal.color(QPalette::WindowText), 2));
  p.drawLine(QPointF(x, g.tick_top - 1), QPointF(x, g.groove_top + g.groove_height + 1));
  const QPointF knob(x, g.grooveCentre());
  if (bar_->hasFocus()) {  // a halo on the knob: the keys go to the bar
    QColor halo = pal.color(QPalette::Highlight);
    halo.setAlphaF(0.35f);
    p.setPen(Qt::NoPen);
    p.setBrush(halo);
    p.drawEllipse(knob, g.knob_radius + 3, g.knob_radius + 3);
  }
  p.setPen(QPen(pal.color(QPalette::Window), 1.5));
  p.setBrush(pal.color(QPalette::Highlight));
  p.drawEllipse(knob, g.knob_radius, g.knob_radius);
}

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  previous_ = mediaButton(this, tr("Previous frame (Left)"));
  play_ = mediaButton(this, tr("Play (Space)"));
  next_ = mediaButton(this, tr("Next frame (Right)"));
  time_ = new QLabel(this);
  time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);  // the digits stay put as they count
  track_ = new PlaybackTrack(this);
  speed_box_ = new QComboBox(this);
  for (double s : kSpeeds) speed_box_->addItem(tr("%1×").arg(s), s);
  speed_box_->setCurrentIndex(kDefaultSpeedIndex);
  speed_box_->setFocusPolicy(Qt::NoFocus);
  speed_box_->setToolTip(tr("Playback speed"));
  loop_box_ = new QCheckBox(tr("Loop"), this);
  loop_box_->setFocusPolicy(Qt::NoFocus);
  loop_box_->setToolTip(tr("Start again from the beginning at the end of the recording"));
  source_ = new PlaybackSourceLabel(this);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(6);
  layout->addWidget(previous_);
  layout->addWidget(play_);
  layout->addWidget(next_);
  layout->addWidget(time_);
  layout->addWidget(track_, 3);
  layout->addWidget(speed_box_);
  layout->addWidget(loop_box_);
  layout->addWidget(source_, 1);

  connect(previous_, &QToolButton::clicked, this, [this] { emit stepRequested(-1); });
  connect(next_, &QToolButton::clicked, this, [this] { emit stepRequested(+1); });
  connect(play_, &QToolButton::clicked, this, [this] { emit playToggled(!playing_); });
  connect(speed_box_, &QComboBox::currentIndexChanged, this, [this](int i) {
    if (i < 0) return;
    speed_ = speed_box_->itemData(i).toDouble();
    emit speedChanged(speed_);
  });
  connect(loop_box_, &QCheckBox::toggled, this, [this](bool on) {
    loop_ = on;
    emit loopToggled(on);
  });
  refreshIcons();
  showPosition();
  updateEnabled();
}

QAbstractButton* PlaybackBar::playButton() const { return play_; }
QAbstractButton* PlaybackBar::previousButton() const { return previous_; }
QAbstractButton* PlaybackBar::nextButton() const { return next_; }
QWidget* PlaybackBar::track() const { return track_; }
QAbstractButton* PlaybackBar::loopBox() const { return loop_box_; }
QString PlaybackBar::timeText() const { return time_->text(); }
QString PlaybackBar::sourceText() const { return source_->fullText(); }

void PlaybackBar::setSource(const QString& name) { source_->setFullText(name); }

void PlaybackBar::setRange(double start_s, double end_s) {
  const bool finite = std::isfinite(start_s) && std::isfinite(end_s);
  start_ = finite ? start_s : 0;
  end_ = finite ? end_s : 0;
  if (hasRange()) position_ = std::clamp(position_, start_, end_);
  showPosition();
  updateEnabled();
}

void PlaybackBar::setMarkers(std::vector<PlaybackMarker> markers) {
  std::erase_if(markers, [](const PlaybackMarker& m) { return !std::isfinite(m.time); });
  std::stable_sort(
      markers.begin(), markers.end(),
      [](const PlaybackMarker& a, const PlaybackMarker& b) { return a.time < b.time; });
  markers_ = std::move(markers);
  track_->update();
}

void PlaybackBar::setPosition(double t) {
  if (dragging_ || !std::isfinite(t)) return;  // the operator's drag wins over the player
  position_ = hasRange() ? std::clamp(t, start_, end_) : t;
  showPosition();
}

void PlaybackBar::setPlaying(bool playing) {
  playing_ = playing;
  refreshIcons();
}

void PlaybackBar::seekTo(double t) {
  if (!hasRange()) return;
  position_ = std::clamp(t, start_, end_);
  showPosition();
  emit seekRequested(position_);
}

int PlaybackBar::xForTime(double t) const {
  const int span = std::max(1, track_->width() - 2 * kTrackMargin);
  if (!hasRange() || !std::isfinite(t)) return kTrackMargin;
  const double f = std::clamp((t - start_) / (end_ - start_), 0.0, 1.0);
  return kTrackMargin + static_cast<int>(std::lround(f * span));
}

double PlaybackBar::timeForX(int x) const {
  if (!hasRange()) return start_;
  const int span = std::max(1, track_->width() - 2 * kTrackMargin);
  const double f = std::clamp(static_cast<double>(x - kTrackMargin) / span, 0.0, 1.0);
  return start_ + f * (end_ - start_);
}

QString PlaybackBar::markerToolTip(int x) const {
  if (!hasRange()) return {};
  QStringList lines;
  int more = 0;
  for (const PlaybackMarker& m : markers_) {
    const bool near = std::abs(xForTime(m.time) - x) <= kMarkerHitPx;
    if (m.time < start_ || m.time > end_ || !near) continue;
    if (lines.size() == kMaxTipLines) {
      ++more;
      continue;
    }
    lines << tr("%1 — %2").arg(formatTime(m.time),
                               m.label.isEmpty() ? tr(kKindNames[kindIndex(m.kind)]) : m.label);
  }
  if (more > 0) lines << tr("… and %n more", nullptr, more);
  return lines.join(QLatin1Char('\n'));
}

QString PlaybackBar::formatTime(double t) const { return tr("%1 s").arg(t - start_, 0, 'f', 1); }

void PlaybackBar::showPosition() {
  track_->update();
  if (!hasRange()) {
    time_->setText(tr("no recording"));
    time_->setMinimumWidth(0);
    return;
  }
  const QString total = formatTime(end_);
  time_->setText(tr("%1 / %2").arg(formatTime(position_), total));
  // As wide as the longest it gets, so the track does not shift while playing.
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(tr("%1 / %2").arg(total, total)) +
                         2);
}

void PlaybackBar::updateEnabled() {
  const bool on = hasRange();
  setFocusPolicy(on ? Qt::StrongFocus : Qt::NoFocus);
  for (QWidget* w :
       std::initializer_list<QWidget*>{previous_, play_, next_, track_, speed_box_, loop_box_})
    w->setEnabled(on);
}

void PlaybackBar::refreshIcons() {
  setMediaIcon(previous_, QStyle::SP_MediaSkipBackward, QStringLiteral("⏮"));
  setMediaIcon(next_, QStyle::SP_MediaSkipForward, QStringLiteral("⏭"));
  setMediaIcon(play_, playing_ ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay,
               playing_ ? QStringLiteral("⏸") : QStringLiteral("▶"));
  play_->setToolTip(playing_ ? tr("Pause (Space)") : tr("Play (Space)"));
}

void PlaybackBar::hideEvent(QHideEvent* event) {
  dragging_ = false;
  QWidget::hideEvent(event);
}

void PlaybackBar::keyPressEvent(QKeyEvent* event) {
  const int key = event->key();
  const bool plain =
      (event->modifiers() & ~Qt::KeyboardModifiers(Qt::KeypadModifier)) == Qt::NoModifier;
  const bool ours = key == Qt::Key_Space || key == Qt::Key_Left || key == Qt::Key_Right ||
                    key == Qt::Key_Home || key == Qt::Key_End;
  if (!hasRange() || !plain || !ours) return QWidget::keyPressEvent(event);
  if (key == Qt::Key_Space && !event->isAutoRepeat()) emit playToggled(!playing_);
  if (key == Qt::Key_Left || key == Qt::Key_Right) emit stepRequested(key == Qt::Key_Left ? -1 : 1);
  if (key == Qt::Key_Home || key == Qt::Key_End) seekTo(key == Qt::Key_Home ? start_ : end_);
  event->accept();  // Space held down repeats nothing: play/pause must not flicker
}

bool PlaybackBar::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::FocusIn:
    case QEvent::FocusOut:
      track_->update();  // the knob's halo shows where the keys go
      break;
    case QEvent::StyleChange:
    case QEvent::PaletteChange:
      refreshIcons();
      break;
    case QEvent::FontChange:
      showPosition();
      break;
    default:
      break;
  }
  return QWidget::event(event);
}

}  // namespace heed::widgets
