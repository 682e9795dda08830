#include "Timeline.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <iterator>

namespace stepgraph::studio {

namespace {
// The speeds the box lists. Every way of changing the speed (box, [ and ] keys, saved
// setting, setSpeed) lands on one of them, so the box always shows the speed played.
constexpr double kSpeeds[] = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0};
constexpr int kSpeedCount = static_cast<int>(std::size(kSpeeds));

int nearestSpeedIndex(double speed) {
  int best = 0;
  for (int i = 1; i < kSpeedCount; ++i) {
    if (std::abs(kSpeeds[i] - speed) < std::abs(kSpeeds[best] - speed)) best = i;
  }
  return best;
}
}  // namespace

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
  // Two rows: the frame slider alone across the whole width (beside the buttons, the speed and
  // the read-out it was about 15 px wide in a 1024 px window), the controls under it.
  auto* rows = new QVBoxLayout(this);
  rows->setContentsMargins(4, 2, 4, 2);
  rows->setSpacing(0);
  slider_ = new QSlider(Qt::Horizontal, this);
  rows->addWidget(slider_);
  auto* layout = new QHBoxLayout();
  layout->setSpacing(2);  // tool buttons side by side; the row must fit a 1024 px window
  rows->addLayout(layout);

  auto makeButton = [this, layout](QStyle::StandardPixmap icon, const QString& tip) {
    auto* button = new QToolButton(this);
    button->setIcon(style()->standardIcon(icon));
    button->setToolTip(tip);
    button->setAutoRaise(true);
    layout->addWidget(button);
    return button;
  };
  auto* first = makeButton(QStyle::SP_MediaSkipBackward, tr("First frame (Home)"));
  auto* back = makeButton(QStyle::SP_MediaSeekBackward, tr("Previous frame (Left)"));
  playButton_ = makeButton(QStyle::SP_MediaPlay, tr("Play / pause (Space)"));
  playButton_->setObjectName("playButton");
  auto* forward = makeButton(QStyle::SP_MediaSeekForward, tr("Next frame (Right)"));
  auto* last = makeButton(QStyle::SP_MediaSkipForward, tr("Last frame (End)"));
  connect(first, &QToolButton::clicked, this, &Timeline::goFirst);
  connect(back, &QToolButton::clicked, this, &Timeline::stepBackward);
  connect(playButton_, &QToolButton::clicked, this, &Timeline::togglePlay);
  connect(forward, &QToolButton::clicked, this, &Timeline::stepForward);
  connect(last, &QToolButton::clicked, this, &Timeline::goLast);

  slider_->setObjectName("frameSlider");
  slider_->setRange(0, 0);
  // Arrow keys belong to the window-wide frame-step shortcuts.
  slider_->setFocusPolicy(Qt::NoFocus);
  slider_->setMinimumWidth(160);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (value != frame_) {
      pause();
      setFrame(value);
    }
  });

  speedBox_ = new QComboBox(this);
  speedBox_->setObjectName("speedBox");
  speedBox_->setToolTip(tr("Playback speed"));
  for (double s : kSpeeds) speedBox_->addItem(QString::number(s) + QStringLiteral("x"), s);
  speedBox_->setCurrentIndex(3);
  layout->addWidget(speedBox_);
  connect(speedBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int index) { setSpeed(speedBox_->itemData(index).toDouble()); });

  loopBox_ = new QCheckBox(tr("Loop"), this);
  loopBox_->setObjectName("loopBox");
  loopBox_->setChecked(true);
  layout->addWidget(loopBox_);

  readout_ = new QLabel(this);
  readout_->setObjectName("frameReadout");
  // Compact, so that the timeline fits a 1024 px window beside the two docks.
  readout_->setMinimumWidth(
      readout_->fontMetrics().horizontalAdvance(QStringLiteral("0000 / 0000 \u00b7 00.000 s")));

  layout->addWidget(readout_);
  layout->addStretch(1);

  timer_.setInterval(15);
  connect(&timer_, &QTimer::timeout, this, &Timeline::tick);
  updateReadout();
}

void Timeline::setClip(int frameCount, double frameTimeS) {
  frameCount_ = std::max(0, frameCount);
  frameTimeS_ = frameTimeS > 0.0 ? frameTimeS : 1.0 / 60.0;
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, std::max(0, frameCount_ - 1));
  }
  if (frameCount_ == 0) pause();
  const int clamped = std::clamp(frame_, 0, std::max(0, frameCount_ - 1));
  frame_ = -1;  // force the emit: the clip changed even if the index did not
  setFrame(clamped);
}

bool Timeline::loops() const {
  return loopBox_->isChecked();
}

void Timeline::setFrame(int frame) {
  frame = std::clamp(frame, 0, std::max(0, frameCount_ - 1));
  if (frame == frame_) return;
  frame_ = frame;
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }
  if (playing_) {
    clock_.restart();
    clockOriginS_ = frame_ * frameTimeS_;
  }
  updateReadout();
  emit frameChanged(frame_);
}

void Timeline::play() {
  if (playing_ || frameCount_ < 2) return;
  if (frame_ >= frameCount_ - 1) setFrame(0);  // play from the start after reaching the end
  playing_ = true;
  clock_.start();
  clockOriginS_ = frame_ * frameTimeS_;
  timer_.start();
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
  emit playingChanged(true);
}

void Timeline::pause() {
  if (!playing_) return;
  playing_ = false;
  timer_.stop();
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  emit playingChanged(false);
}

void Timeline::togglePlay() {
  playing_ ? pause() : play();
}

void Timeline::stepForward() {
  pause();
  setFrame(frame_ + 1);
}

void Timeline::stepBackward() {
  pause();
  setFrame(frame_ - 1);
}

void Timeline::goFirst() {
  setFrame(0);
}

void Timeline::goLast() {
  setFrame(frameCount_ - 1);
}

void Timeline::setSpeed(double speed) {
  const int index = nearestSpeedIndex(speed);
  if (playing_) {  // re-anchor the clock so the motion does not jump
    clockOriginS_ += clock_.restart() * 1e-3 * speed_;
  }
  speed_ = kSpeeds[index];
  if (index != speedBox_->currentIndex()) {
    const QSignalBlocker block(speedBox_);
    speedBox_->setCurrentIndex(index);
  }
}

void Timeline::faster() {
  setSpeed(kSpeeds[std::min(nearestSpeedIndex(speed_) + 1, kSpeedCount - 1)]);
}

void Timeline::slower() {
  setSpeed(kSpeeds[std::max(nearestSpeedIndex(speed_) - 1, 0)]);
}

void Timeline::setLoop(bool loop) {
  loopBox_->setChecked(loop);
}

void Timeline::tick() {
  if (!playing_ || frameCount_ < 2) return;
  const double durationS = (frameCount_ - 1) * frameTimeS_;
  double timeS = clockOriginS_ + clock_.elapsed() * 1e-3 * speed_;
  int next = 0;
  if (timeS > durationS) {
    if (!loops()) {
      setFrame(frameCount_ - 1);
      pause();
      return;
    }
    timeS = std::fmod(timeS, durationS + frameTimeS_);
    clock_.restart();
    clockOriginS_ = timeS;
  }
  next = std::clamp(static_cast<int>(std::floor(timeS / frameTimeS_ + 1e-9)), 0, frameCount_ - 1);
  if (next == frame_) return;
  // Bypass setFrame's clock re-anchoring: this move comes from the clock itself.
  frame_ = next;
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(frame_);
  }
  updateReadout();
  emit frameChanged(frame_);
}

void Timeline::updateReadout() {
  if (frameCount_ == 0) {
    readout_->setText(tr("no take selected"));
    return;
  }
  readout_->setText(tr("%1 / %2 \u00b7 %3 s")
                        .arg(frame_)
                        .arg(frameCount_ - 1)
                        .arg(frame_ * frameTimeS_, 0, 'f', 3));
  // The studio plays the analysed motion: frames count at its rate (60 fps by default), not at
  // the file's (which `stepgraph render skeleton --frame` counts at).
  readout_->setToolTip(tr("frame %1 of 0-%2 at %3 fps (the analysed motion), %4 s")
                           .arg(frame_)
                           .arg(frameCount_ - 1)
                           .arg(1.0 / frameTimeS_, 0, 'f', 0)
                           .arg(frame_ * frameTimeS_, 0, 'f', 3));
}

}  // namespace stepgraph::studio
