#pragma once
// Constructed BVH files in the shapes other tools write (docs/compatibility.md): a small
// humanoid walking along its forward axis, written by this generator alone (not by the product's
// writer), in any up axis, unit, rotation order, name style, line end and padding, with the
// oddities some producers add (extra frame rows, keyframe rows, a T-pose frame, keywords in
// another case, 6-channel joints). No third-party file is committed: these are the shapes.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace stepgraph::test {

struct BvhShape {
  /// The file's up axis: "+Y", "+Z", "-Y", "+X", "-X", "-Z".
  std::string up = "+Y";
  double unitsPerMetre = 100.0;  ///< 1 m, 100 cm, 1000 mm, 10 dm, 39.37 inch
  int frames = 120;
  double fps = 60.0;
  double speedMps = 1.2;              ///< along the body's forward axis
  std::string rotationOrder = "ZXY";  ///< every joint's rotation channels, in this order
  bool rootRotationFirst = false;     ///< root CHANNELS rotations before positions
  bool sixChannelJoints = false;      ///< every joint has position channels (Bandai Namco)
  std::string namePrefix;             ///< "mixamorig:", "Bip01 ", "Character1_" ...
  std::string eol = "\n";             ///< "\r\n", "\r"
  std::string indent = "\t";          ///< "  ", "\t", "" (no indentation)
  bool trailingBlanks = false;        ///< blanks at the end of lines, a blank line before MOTION
  /// First frame a T-pose somewhere else (Perception Neuron, CMU conversions): all joints at 0
  /// and the root at the origin.
  bool tposeFirstFrame = false;
  int extraFrameRows = 0;           ///< whole frame rows after the declared frames
  std::vector<int> extraShortRows;  ///< rows of N numbers after the frames (Second Life)
  /// "standard" (HIERARCHY ROOT JOINT End Site OFFSET CHANNELS MOTION Frames: Frame Time:),
  /// "lower", "upper", "mixed" (End site, Offset, ZPosition: every variant in one file).
  std::string keywordCase = "standard";
};

/// The BVH text of the shape.
std::string wildBvh(const BvhShape& shape);

/// Where the generator puts the joints: world positions in the *model's* axes (+Y up, the body
/// walking along +Z, left = +X) and metres, for frame `frame` (0-based, the T-pose frame
/// included when there is one). Joint names without the prefix: Hips, LeftUpLeg, LeftLeg,
/// LeftFoot, RightUpLeg, RightLeg, RightFoot, Spine, Head.
Eigen::Vector3d wildJointPositionM(const BvhShape& shape, const std::string& joint, int frame);

/// The same position in the file's axes and units (what its numbers say).
Eigen::Vector3d wildJointPositionFile(const BvhShape& shape, const std::string& joint, int frame);

/// Standing height of the walker (head end above the soles), metres.
constexpr double kWildHeightM = 1.75;

}  // namespace stepgraph::test
