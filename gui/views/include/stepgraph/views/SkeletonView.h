#pragma once
// 3D playback of one or more motions: bones (cylinders) and joints (spheres) drawn with
// instanced glyphs, a ground grid, feet in contact highlighted (the contact colour on the foot
// joints and a footprint disc at the support level), an optional root trail and a camera that
// follows the characters. Everything shown at a frame is a pure function of that frame
// (positions are precomputed, the camera follows a windowed mean of the root, not a filter
// with memory), so setFrame(n) is exact whatever the previous frame was.
//
// Timeline: frame n of the view is time n * frameTimeS() of the first character; every other
// character shows its frame nearest that time (so a 120 Hz take and a 60 fps synthesis play
// in sync), holding its last frame once it ends.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "stepgraph/analytics/Contacts.h"
#include "stepgraph/analytics/MarkerCloud.h"
#include "stepgraph/analytics/Motion.h"
#include "stepgraph/views/View.h"

class vtkActor;
class vtkPolyData;
class vtkTextActor;

namespace stepgraph::views {

struct CharacterStyle {
  std::string label;                                  ///< empty: the motion's file name
  std::optional<Rgb> colour;                          ///< empty: Theme::seriesColour(index)
  Eigen::Vector3d offsetM = Eigen::Vector3d::Zero();  ///< added to every position (scene, Y up)
};

struct SkeletonViewOptions {
  bool showGrid = true;
  bool showContacts = true;
  bool showTrail = true;
  bool showLabels = true;  ///< character labels and the frame/time caption
  /// A marker character's links between its set's markers (pelvis loop, leg chains).
  bool showMarkerLinks = true;
  bool followRoot = true;      ///< false: a fixed camera framing every character's whole path
  double followWindowS = 0.5;  ///< half-width of the camera's root average
  double azimuthDeg = 30.0;    ///< camera around the up axis, from the side view (3/4 view)
  double elevationDeg = 14.0;
  double distanceM = 0.0;     ///< 0: fit the characters
  double gridSpacingM = 0.5;  ///< minor lines; every other line is major
  /// Character i walks in a lane i * laneSpacingM to the far side of the first character's
  /// path (perpendicular to its travel), on top of its own CharacterStyle::offsetM. 0: off.
  double laneSpacingM = 0.0;
  /// Move every character so that its root starts where the first character's does
  /// (horizontally), sets off in the same direction (turned about the vertical through its
  /// start, the heading taken from where the root first gets 0.5 m from its start) and its
  /// floor matches the first character's: motions captured or synthesised at different places
  /// and headings then play side by side (before lanes and offsets).
  bool alignStarts = false;
};

class SkeletonView : public View {
 public:
  SkeletonView();
  ~SkeletonView() override;
  bool isChart() const override { return false; }

  /// Adds a character; returns its index. Positions are computed once here (metres; a Z-up
  /// motion is turned Y-up). Throws std::invalid_argument for a motion without frames.
  int addCharacter(const Motion& motion, CharacterStyle style = {});
  void clearCharacters();
  int characterCount() const;
  /// Contact flags per frame of that character's motion (from detectSteps/detectContacts).
  /// Throws std::invalid_argument when the flag counts differ from its frame count.
  void setContacts(int character, const FootContacts& contacts);
  /// Draws the character as the markers of a lab capture (MarkerCloud.h): every valid marker a
  /// sphere, the pelvis and foot markers larger (the feet's in the contact colour while in
  /// contact), the links between them as lines, no bones (the marker skeleton is no body; its
  /// pelvis centre, heel and toe points stay, as joints). Invalid samples are not drawn. The
  /// cloud's frames are the character's motion's. Throws std::invalid_argument when they are
  /// not.
  void setMarkers(int character, MarkerCloud cloud);
  /// Markers drawn at the current frame (the cloud's valid ones), and links drawn.
  int markerPointCount(int character) const;
  int markerLinkCount(int character) const;
  /// Scene position of marker glyph `index` among those drawn at the current frame.
  Eigen::Vector3d drawnMarkerM(int character, int index) const;
  void setOptions(const SkeletonViewOptions& options);
  const SkeletonViewOptions& options() const { return options_; }

  /// Timeline frame (clamped to [0, frameCount() - 1]).
  void setFrame(int frame);
  int frame() const { return frame_; }
  int frameCount() const;
  double frameTimeS() const;
  /// The frame of a character shown at a timeline frame.
  int characterFrame(int character, int timelineFrame) const;

  /// World (scene) position of a joint of a character at the current frame, offset included.
  Eigen::Vector3d jointPositionM(int character, int joint) const;
  /// Whether a foot is drawn in contact at the current frame.
  bool footInContact(int character, Foot foot) const;
  /// Camera focal point at the current frame (deterministic in the frame).
  Eigen::Vector3d focalPointM() const;
  /// Height of the ground grid (lowest character floor).
  double groundHeightM() const { return groundM_; }

 protected:
  void rebuild() override;

 private:
  struct Character;
  void updateFrame();
  void updateMarkers(Character& c, int frame, const Rgb& colour, bool leftDown, bool rightDown);
  void updateCamera();
  void buildGround();
  Eigen::Vector3d smoothedRoot(int character, int timelineFrame) const;

  std::vector<Character> characters_;
  SkeletonViewOptions options_;
  int frame_ = 0;
  double groundM_ = 0.0;
  Eigen::Vector3d sideDirection_ = Eigen::Vector3d::UnitZ();
  vtkSmartPointer<vtkActor> gridMinor_, gridMajor_, groundPlane_;
  vtkSmartPointer<vtkTextActor> caption_;
};

}  // namespace stepgraph::views
