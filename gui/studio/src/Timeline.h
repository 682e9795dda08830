#pragma once
// Playback clock and its controls: play/pause, frame step, first/last, speed, loop, and a
// read-out of the current frame and time. Knows nothing of what is played: it emits
// frameChanged and the owner renders that frame.

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace stepgraph::studio {

class Timeline : public QWidget {
  Q_OBJECT
 public:
  explicit Timeline(QWidget* parent = nullptr);

  /// Sets what is played. Keeps the current frame when it is still in range.
  void setClip(int frameCount, double frameTimeS);
  int frameCount() const { return frameCount_; }
  int frame() const { return frame_; }
  double frameTimeS() const { return frameTimeS_; }
  bool isPlaying() const { return playing_; }
  double speed() const { return speed_; }
  bool loops() const;

 public slots:
  void setFrame(int frame);
  void play();
  void pause();
  void togglePlay();
  void stepForward();
  void stepBackward();
  void goFirst();
  void goLast();
  /// Plays at the listed speed nearest `speed` (0.25x to 2x), which the speed box shows.
  void setSpeed(double speed);
  /// The next listed speed up (down); stays at the fastest (slowest).
  void faster();
  void slower();
  void setLoop(bool loop);

 signals:
  void frameChanged(int frame);
  void playingChanged(bool playing);

 private:
  void tick();
  void updateReadout();

  int frameCount_ = 0;
  double frameTimeS_ = 1.0 / 60.0;
  int frame_ = 0;
  bool playing_ = false;
  double speed_ = 1.0;
  // Playback follows the wall clock (not the timer count), so a slow render drops frames
  // instead of slowing the motion down.
  QElapsedTimer clock_;
  double clockOriginS_ = 0.0;  ///< motion time at clock_ start
  QTimer timer_;

  QToolButton* playButton_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speedBox_ = nullptr;
  QCheckBox* loopBox_ = nullptr;
  QLabel* readout_ = nullptr;
};

}  // namespace stepgraph::studio
