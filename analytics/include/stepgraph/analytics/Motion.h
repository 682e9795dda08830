#pragma once
// A motion: a skeleton plus, per frame and joint, a local translation and a local rotation.
// Storing a translation for every joint (not only the root) keeps files with 6-channel joints
// (Bandai Namco, some game exports) exact; joints without position channels simply repeat their
// rest offset. Units: metres and seconds.
//
// Storage: rotations and the translations of the joints below the root in 32-bit floats, the
// root's translation in doubles (docs/method.md, "How motion is stored"). A float keeps 24 bits:
// a unit quaternion to 6e-8 (0.0000034 degrees), a bone offset of 0.5 m to 0.03 um, far below
// any capture's noise. The root travels: 2 hours of walking at 1.4 m/s put it 10 km from the
// origin, where a float's step is 1 mm (a tenth of a frame's travel at 120 Hz), so its
// translation stays a double (24 bytes a frame). Accessors return doubles; the arithmetic is
// unchanged. A frame of 100 joints takes 2,824 bytes instead of 5,600. Axes: the source file's,
// turned so that its up axis is +Y (loaders detect or are told the file's up axis,
// MotionSource::fileUp, and turn it with an exact signed permutation, UpAxis.h; writers turn it
// back).

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "stepgraph/analytics/Skeleton.h"

namespace stepgraph {

struct MarkerSource;  // MarkerMotion.h

/// Something suspicious found on load (synthetic T-pose, root teleport). Never dropped
/// silently: while in the loaded frames it is a warning; once its frames are skipped (by
/// --skip-frames, or by loadDataset without skip_frames) a note names it as handled.
struct Anomaly {
  enum class Kind { TPoseFrame, RootTeleport };
  Kind kind;
  int frame = 0;  ///< 0-based index in the file
  std::string message;
};

enum class Axis : unsigned char { X = 0, Y = 1, Z = 2 };

/// A signed axis: which way is up in a file (+Y for most BVH files, +Z for Blender, MakeHuman
/// and many video-to-BVH tools, -Y for some camera-frame outputs).
struct UpDirection {
  Axis axis = Axis::Y;
  bool negative = false;
  bool operator==(const UpDirection& o) const { return axis == o.axis && negative == o.negative; }
  bool operator!=(const UpDirection& o) const { return !(*this == o); }
};

/// Where a motion came from and how it was interpreted.
struct MotionSource {
  std::string path;                   ///< file as given by the user
  std::string format;                 ///< "bvh", "asf/amc", "synthetic", ...
  double unitScaleM = 1.0;            ///< metres per file unit
  std::string unitsGuess;             ///< "cmu", "cm", "m", "inch", "mm" or "override"
  int fileFrameOffset = 0;            ///< frames skipped at the start (file index of frame 0)
  int fileFrameCount = 0;             ///< frames in the file, before skipping
  std::vector<std::string> warnings;  ///< what still needs a look (anomalies in kept frames, ...)
  /// What loading did about the file ("file frame 0 skipped: synthetic T-pose at frame 0").
  std::vector<std::string> notes;
  std::vector<Anomaly> anomalies;  ///< every anomaly of the file, skipped frames included
  /// The file's up axis: the model holds the file turned so that it is +Y (toModelAxes), and
  /// writers turn it back (toFileAxes).
  UpDirection fileUp;
  /// How fileUp was chosen: "detected" (from the data, detectUpAxis), "given" (--up, a
  /// manifest's up column), "assumed" (+Y: the data did not tell), or empty (not a file).
  std::string upChoice;
  /// A marker take's preset, events and gaps (MarkerMotion.h); null for a skeleton take. A
  /// marker take's skeleton stands for its root and feet only: it gives no synthesis clips.
  std::shared_ptr<const MarkerSource> markers;
};

class Motion {
 public:
  Motion() = default;
  /// `frameCount` frames at rest: every joint at its rest offset, no rotation.
  Motion(Skeleton skeleton, double frameTimeS, int frameCount);

  const Skeleton& skeleton() const { return skeleton_; }
  Skeleton& skeleton() { return skeleton_; }
  double frameTimeS() const { return frameTimeS_; }
  void setFrameTimeS(double frameTimeS) { frameTimeS_ = frameTimeS; }
  int frameCount() const { return frameCount_; }
  int jointCount() const { return skeleton_.jointCount(); }
  double durationS() const { return frameCount_ > 0 ? (frameCount_ - 1) * frameTimeS_ : 0.0; }

  /// A joint's local translation in metres (joint 0: the root's, parent = world).
  const Eigen::Vector3d localTranslationM(int frame, int joint) const {
    if (joint == 0) return rootTranslations_[static_cast<size_t>(frame)];
    const float* t = &translations_[3 * childIndex(frame, joint)];
    return {t[0], t[1], t[2]};
  }
  const Eigen::Quaterniond localRotation(int frame, int joint) const {
    const float* q = &rotations_[4 * index(frame, joint)];
    return {q[3], q[0], q[1], q[2]};  // stored x, y, z, w (Eigen's order); constructed w first
  }
  void setLocalTranslationM(int frame, int joint, const Eigen::Vector3d& t) {
    if (joint == 0) {
      rootTranslations_[static_cast<size_t>(frame)] = t;
      return;
    }
    float* out = &translations_[3 * childIndex(frame, joint)];
    for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(t[i]);
  }
  void setLocalRotation(int frame, int joint, const Eigen::Quaterniond& q) {
    float* out = &rotations_[4 * index(frame, joint)];
    out[0] = static_cast<float>(q.x());
    out[1] = static_cast<float>(q.y());
    out[2] = static_cast<float>(q.z());
    out[3] = static_cast<float>(q.w());
  }
  /// Root translation (joint 0) in metres, parent = world.
  const Eigen::Vector3d& rootTranslationM(int frame) const {
    return rootTranslations_[static_cast<size_t>(frame)];
  }

  /// Multiplies every frame's translations by `factor` (a unit change): the same values as
  /// setLocalTranslationM(f, j, localTranslationM(f, j) * factor) for each, in one pass.
  void scaleTranslations(double factor);

  /// Room for `frames` frames in all, so that appending them allocates once.
  void reserveFrames(int frames);
  /// Appends one frame: `translations` and `rotations` hold one value per joint. Written once,
  /// with no default fill first (readers build their frames this way).
  void appendFrame(const Eigen::Vector3d* translations, const Eigen::Quaterniond* rotations);
  /// Removes the first `count` frames (records them in source().fileFrameOffset).
  void dropLeadingFrames(int count);
  /// Keeps frames [first, last] inclusive (indices into the current frames).
  void cropFrames(int first, int last);
  /// Appends one frame copied from `other` (same skeleton layout).
  void appendFrameFrom(const Motion& other, int frame);

  /// The bytes the frames take (Limits.h, motionBytes()).
  std::size_t frameBytes() const {
    return rootTranslations_.capacity() * sizeof(Eigen::Vector3d) +
           (translations_.capacity() + rotations_.capacity()) * sizeof(float);
  }

  MotionSource& source() { return source_; }
  const MotionSource& source() const { return source_; }
  Axis upAxis() const { return upAxis_; }
  void setUpAxis(Axis axis) { upAxis_ = axis; }

 private:
  size_t index(int frame, int joint) const {
    return static_cast<size_t>(frame) * static_cast<size_t>(skeleton_.jointCount()) +
           static_cast<size_t>(joint);
  }
  // Joints 1..n-1: the root's translation is stored apart, in doubles.
  size_t childIndex(int frame, int joint) const {
    return static_cast<size_t>(frame) * static_cast<size_t>(skeleton_.jointCount() - 1) +
           static_cast<size_t>(joint - 1);
  }

  Skeleton skeleton_;
  double frameTimeS_ = 1.0 / 120.0;
  int frameCount_ = 0;
  std::vector<Eigen::Vector3d> rootTranslations_;  ///< per frame
  std::vector<float> translations_;                ///< per frame, joints 1..n-1: x, y, z (metres)
  std::vector<float> rotations_;                   ///< per frame and joint: x, y, z, w
  MotionSource source_;
  Axis upAxis_ = Axis::Y;
};

}  // namespace stepgraph
