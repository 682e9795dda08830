#pragma once
// The 3D view: skeleton playback (views::SkeletonView in a QVTKOpenGLNativeWidget) with its
// timeline and, for a take, the contact track where its contacts are checked and edited. The first
// character drives the timeline and the step read-out; further characters (the nearest real take
// beside a synthesis) play in sync by time, moved to start where the first one starts, on its
// heading, each in its own lane beside it (SkeletonViewOptions:: alignStarts, laneSpacingM).

#include <QWidget>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ContactTrackContent.h"
#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/analytics/Steps.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SkeletonView.h"

class QCheckBox;
class QLabel;
class QStackedWidget;

namespace stepgraph::studio {

class ContactTrack;
class Timeline;
class VtkHost;

struct PlaybackCharacter {
  std::shared_ptr<const Motion> motion;
  std::optional<FootContacts> contacts;
  std::vector<Step> steps;               ///< for the read-out (first character only)
  std::vector<std::string> stepActions;  ///< per step: the phase it belongs to (may be empty)
  QString label;
  /// The contact track under the view (first character only): a take's contacts, editable;
  /// nullopt for a synthesis.
  std::optional<ContactTrackContent> track;
  /// Drawn shifted (scene, Y up), after the start alignment and the lane.
  Eigen::Vector3d offsetM = Eigen::Vector3d::Zero();
  /// A marker take's markers (drawn as points instead of bones); null for a skeleton.
  std::shared_ptr<const MarkerCloud> markers;
};

class PlaybackPanel : public QWidget {
  Q_OBJECT
 public:
  /// Side offset between characters: a body width and a stride's swing apart.
  static constexpr double kLaneSpacingM = 1.0;

  explicit PlaybackPanel(QWidget* parent = nullptr);
  ~PlaybackPanel() override;

  /// Replaces what is shown; keeps the frame when `keepFrame` and it is still in range.
  void setCharacters(std::vector<PlaybackCharacter> characters, bool keepFrame = false);
  void clear();
  bool hasCharacters() const { return !characters_.empty(); }
  const std::vector<PlaybackCharacter>& characters() const { return characters_; }

  Timeline* timeline() const { return timeline_; }
  ContactTrack* contactTrack() const { return track_; }
  views::SkeletonView& view() const { return *view_; }
  VtkHost* host() const { return host_; }

  /// Seeks to the first frame of a step of the first character.
  void seekToStep(int stepIndex);
  /// Seeks to the first character's next lab event after the current frame (forward) or the
  /// previous one before it; false (nothing moves) when there is none.
  bool seekToEvent(bool forward);
  /// Whether the first character has lab events to step through.
  bool hasEvents() const;
  /// Links between a marker take's markers (View > Marker Links).
  void setMarkerLinks(bool on);
  bool markerLinks() const { return view_->options().showMarkerLinks; }
  /// Index of the first character's step at the current frame, -1 outside every step.
  int currentStep() const;
  void setFollowRoot(bool follow);
  bool followRoot() const;
  /// PNG of the current frame as shown (through views::exportPng at the widget's size).
  /// At `sizePx` (pixels), or at the view's size on screen when none is given.
  void exportFramePng(const std::filesystem::path& path,
                      std::optional<views::ImageSize> sizePx = std::nullopt);
  /// The view's size on screen, in device pixels (the default export size).
  views::ImageSize viewSizePx() const;

 signals:
  void frameChanged(int frame);
  /// The camera mode changed, whoever changed it (the check box, setFollowRoot).
  void followRootChanged(bool follow);

 private:
  void showFrame(int frame);
  void applyOptions();
  /// Runs a change of the view; with a free camera the user's camera survives it.
  void keepingFreeCamera(const std::function<void()>& change);

  std::unique_ptr<views::SkeletonView> view_;
  std::vector<PlaybackCharacter> characters_;
  QStackedWidget* stack_ = nullptr;
  VtkHost* host_ = nullptr;
  Timeline* timeline_ = nullptr;
  ContactTrack* track_ = nullptr;
  QCheckBox* follow_ = nullptr;
  QCheckBox* contacts_ = nullptr;
  QCheckBox* trail_ = nullptr;
  QCheckBox* labels_ = nullptr;
  QLabel* stepLabel_ = nullptr;
  int lastStep_ = -2;
  bool freeCameraReady_ = false;  ///< free camera: the user's camera is kept across frames
};

}  // namespace stepgraph::studio
