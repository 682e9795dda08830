#pragma once
// A marker take: named 3D point tracks with per-sample validity, at one frame rate, as a lab
// records them (C3D and the like), with the events the lab marked and a summary of the analog
// channels recorded beside them. Format-free: io fills it from a file; analytics never sees
// the format.
//
// Units: marker positions are metres (the file's unit converted); model outputs (angles,
// forces, moments, powers the lab's software computed and stored as points) keep their own
// unit, named per point. Axes: those of the file, unconverted ("file axes"): labs differ (most
// are Z-up, BTS is Y-up), and the vertical axis is a property of the data, found from it by the
// vertical-axis detector of the skeleton takes' pipeline when marker takes join it.
//
// Later phases feed contacts from a marker take: the heel and toe markers of each foot stand
// for the ankle and toe joints (track() gives a point's positions per frame, validity()
// where they hold), and the centre of the pelvis markers for the root (meanTrack()). Nothing
// here depends on a skeleton for that.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace stepgraph {

/// What a point holds. Markers are measured positions; the others are model outputs a lab's
/// software stored in the same table (Vicon's Plug-in Gait angles, forces, moments, powers).
enum class PointKind : unsigned char { Marker, Angle, Force, Moment, Power, Scalar, Reaction };
const char* pointKindName(PointKind kind);

struct PointTrack {
  std::string label;        ///< as the file names it, blanks trimmed ("liu:LHEE")
  std::string name;         ///< without the subject prefix ("LHEE")
  std::string subject;      ///< the prefix's subject ("liu"); empty without a prefix
  std::string description;  ///< the file's description, trimmed (often empty)
  PointKind kind = PointKind::Marker;
  std::string fileUnit;  ///< the unit the file gives this point ("mm", "deg", "N"; may be empty)
  /// Markers: metres per file unit (positions are stored in metres). Model outputs: 1 (their
  /// values are kept in fileUnit).
  double unitScale = 1.0;
};

/// Which side an event belongs to.
enum class EventSide : unsigned char { None, Left, Right };
const char* eventSideName(EventSide side);
/// What a gait event marks, read from its label ("Foot Strike", "LHS", "RIC" are strikes;
/// "Foot Off", "LTO" are contact ends).
enum class GaitEventKind : unsigned char { Other, FootStrike, FootOff };
const char* gaitEventKindName(GaitEventKind kind);

/// An event the lab marked.
struct TakeEvent {
  std::string label;    ///< "Foot Strike", "LHS", "RIC"
  std::string context;  ///< "Left", "Right", "General" or empty
  std::string subject;
  std::string description;
  double timeS = 0.0;  ///< as stored (the file's clock)
  /// The frame the time falls on, in the file's frame numbers (see MarkerTake::firstFileFrame).
  int fileFrame = 0;
  EventSide side = EventSide::None;
  GaitEventKind kind = GaitEventKind::Other;
  bool fromHeader = false;  ///< one of the old header events (4-character labels)
};

/// Side and kind from a context and a label: context "Left"/"Right" (case-insensitive), else a
/// leading L/R of a short label ("LHS", "RTO", "L_FS"); "Foot Strike", "Heel Strike", "HS",
/// "FS", "IC" (initial contact) are strikes, "Foot Off", "Toe Off", "TO", "FO" contact ends.
void classifyEvent(TakeEvent& event);

/// One analog channel (force plates, EMG): its name, unit and the conversion from the stored
/// numbers to values in `unit`: value = (raw - offset) * scale * genScale.
struct AnalogChannel {
  std::string label;
  std::string description;
  std::string unit;
  double scale = 1.0;
  double offset = 0.0;
  double genScale = 1.0;
  /// Range of the converted values over the take (NaN when the samples were not read).
  double minValue = 0.0;
  double maxValue = 0.0;
};

struct AnalogSummary {
  double rateHz = 0.0;
  int samplesPerFrame = 0;  ///< analog samples per point frame, per channel
  std::vector<AnalogChannel> channels;
  bool read = false;  ///< samples converted (else the channels are described only)
  /// When read: per channel, every sample in order (frameCount * samplesPerFrame values).
  std::vector<std::vector<float>> samples;
};

/// Where a marker take came from and how it was read.
struct MarkerTakeSource {
  std::string path;
  std::string format;  ///< "c3d"
  /// How the file stores its numbers ("Intel, int16"), for display: format facts as text.
  std::string encoding;
  std::string unitsText;     ///< the point unit as the file gives it ("mm"; empty when missing)
  double unitScaleM = 1.0;   ///< metres per file unit of the markers
  std::string unitsChoice;   ///< "declared", "guessed" (missing or implausible) or "override"
  std::string manufacturer;  ///< company and software, when the file names them
  int declaredFrames = 0;    ///< as the file's header and parameters declare
  std::vector<std::string> warnings;  ///< what needs a look (declared frames the file lacks, ...)
  std::vector<std::string> notes;     ///< how something unusual was read (a repaired offset, ...)
};

class MarkerTake {
 public:
  MarkerTake() = default;
  /// `frames` frames of every point, all invalid until set.
  MarkerTake(std::vector<PointTrack> points, double frameTimeS, int frames, int firstFileFrame);

  int frameCount() const { return frames_; }
  int pointCount() const { return static_cast<int>(points_.size()); }
  double frameTimeS() const { return frameTimeS_; }
  double rateHz() const { return frameTimeS_ > 0.0 ? 1.0 / frameTimeS_ : 0.0; }
  double durationS() const { return frames_ > 0 ? (frames_ - 1) * frameTimeS_ : 0.0; }
  /// The file's number of frame 0 (C3D numbers frames from its header's first frame, often 1,
  /// sometimes 0 or 705).
  int firstFileFrame() const { return firstFileFrame_; }

  const std::vector<PointTrack>& points() const { return points_; }
  const PointTrack& point(int index) const { return points_[static_cast<size_t>(index)]; }

  /// Position (markers: metres, file axes) of `point` at `frame`; meaningful where valid().
  const Eigen::Vector3d& position(int frame, int point) const {
    return positions_[at(frame, point)];
  }
  bool valid(int frame, int point) const { return valid_[at(frame, point)] != 0; }
  /// The fit residual the capture system reported (markers: metres; NaN when none).
  float residual(int frame, int point) const { return residuals_[at(frame, point)]; }
  void setSample(int frame, int point, const Eigen::Vector3d& position, bool valid, float residual);

  /// Index of the point named `name`: its label or its name without the subject prefix,
  /// compared case-insensitively without blanks; markers are preferred over model outputs.
  /// -1 when none.
  int findPoint(std::string_view name) const;
  /// Indices of the markers (PointKind::Marker), in file order.
  std::vector<int> markerIndices() const;
  /// Frames where `point` is valid.
  int validFrameCount(int point) const;
  /// Positions of one point per frame (invalid frames hold whatever the file had: check
  /// validity()).
  std::vector<Eigen::Vector3d> track(int point) const;
  std::vector<unsigned char> validity(int point) const;
  /// Per frame, the mean of the valid ones among `points` (the pelvis centre from ASIS/PSIS);
  /// `valid` is set where at least `minValid` of them are.
  std::vector<Eigen::Vector3d> meanTrack(const std::vector<int>& points,
                                         std::vector<unsigned char>& valid, int minValid) const;

  /// The participants the file names (its subject records and label prefixes), deduplicated,
  /// in file order.
  std::vector<std::string> subjects;
  std::vector<TakeEvent> events;  ///< in time order
  AnalogSummary analog;
  MarkerTakeSource source;

 private:
  size_t at(int frame, int point) const {
    return static_cast<size_t>(frame) * points_.size() + static_cast<size_t>(point);
  }
  std::vector<PointTrack> points_;
  double frameTimeS_ = 0.0;
  int frames_ = 0;
  int firstFileFrame_ = 1;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<unsigned char> valid_;
  std::vector<float> residuals_;
};

/// Bytes of model a take of `frames` x `points` holds (positions, validity, residuals), for the
/// readers' limit checks before allocating.
double markerTakeBytes(double frames, double points);

}  // namespace stepgraph
