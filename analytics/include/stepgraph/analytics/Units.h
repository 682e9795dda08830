#pragma once
// Unit detection from skeleton height. The model is in metres; files are not.

#include <string>

namespace stepgraph {

struct UnitGuess {
  double unitScaleM = 1.0;  ///< metres per file unit
  std::string name;         ///< "cmu", "cm", "m", "inch", "mm"
  double heightM = 0.0;     ///< rest-pose height in metres under this guess
};

/// CMU's unit is 1/0.45 inch = 0.05644 m. A human is 1.2-2.2 m tall; pick the unit that makes
/// `heightInFileUnits` closest to a plausible 1.7 m (in log space).
UnitGuess guessUnit(double heightInFileUnits);

constexpr double kCmuUnitM = 0.0254 / 0.45;

}  // namespace stepgraph
