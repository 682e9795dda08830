#pragma once
// Steps: the unit of the paper's measurement. A step runs from one foot strike to the next.

#include <string>
#include <vector>

namespace stepgraph {

enum class Foot : unsigned char { Left, Right };
inline const char* footName(Foot foot) {
  return foot == Foot::Left ? "left" : "right";
}

/// Per-step action classes (strings in files: stand, walk, jog, run, jump, stairs_up,
/// stairs_down). Manifests may also use other labels (hop, stop); labels are kept as strings.
enum class ActionClass : unsigned char {
  Stand,
  Walk,
  Jog,
  Run,
  Jump,
  StairsUp,
  StairsDown,
  Unknown
};
const char* actionClassName(ActionClass action);
ActionClass actionClassFromName(const std::string& name);  ///< Unknown when not a class name

struct Step {
  int index = 0;           ///< 0-based within the take, before alignment
  Foot foot = Foot::Left;  ///< the foot that strikes at the start of the step
  int startFrame = 0;  ///< strike frame (the onset of motion for a step from rest), analysis frames
  int endFrame = 0;    ///< next strike frame (the arrival at rest for a step to rest); exclusive
  double startS = 0.0;  ///< seconds from the analysed motion's frame 0
  double endS = 0.0;
  double durationS = 0.0;
  double lengthM = 0.0;             ///< horizontal distance between the two strike positions
  double speedMps = 0.0;            ///< mean horizontal root speed: the paper's step velocity
  double strikeSpeedMps = 0.0;      ///< horizontal root speed at the strike frame
  double rootRiseM = 0.0;           ///< vertical root displacement over the step (end - start)
  bool flight = false;              ///< a frame with neither foot in contact occurred
  double doubleSupportRatio = 0.0;  ///< fraction of the step with both feet in contact
  ActionClass actionClass = ActionClass::Unknown;

  // Added by the step detector (StepDetection.h); the fields above are the paper's measures.
  Foot endFoot = Foot::Right;  ///< the foot that strikes at endFrame (== foot for a hop)
  /// A step out of rest: it starts at the onset of motion (the last frame of rest, both feet
  /// still planted), not at a strike; `foot` is the stance foot, the one that does not lift.
  bool fromRest = false;
  /// A step into rest: from the last strike to the first frame of rest (no strike ends it;
  /// `endFoot` is the other foot).
  bool toRest = false;
  bool isRest() const { return fromRest || toRest; }
  bool bilateralStrike = false;  ///< both feet struck together at startFrame (two-footed landing)
  bool bilateralEnd = false;     ///< ... and at endFrame
  double flightS = 0.0;          ///< total time inside the step with neither foot in contact
  double rootApexRiseM = 0.0;    ///< highest root height inside the step minus that at the strike
  double strikeLevelM = 0.0;     ///< support level of the strike contact above the take's floor
  /// Level of the strike's support minus the level the body steps from (the other foot's
  /// current or last contact; in a hop, the same foot's last): + one riser on the way up a
  /// stair, - one on the way down, 0 on the flat.
  double supportRiseM = 0.0;
  /// Root height at endFrame minus that at the previous strike (or one step duration before
  /// startFrame for the first step): the body's rise onto, or drop from, a stair, which going
  /// down starts before the strike.
  double stairRootRiseM = 0.0;
  /// An analyst's contact edit changed this step's boundaries (ContactEdits.h): detection
  /// alone did not produce a step from startFrame to endFrame.
  bool edited = false;
};

}  // namespace stepgraph
