#include "stepgraph/analytics/Units.h"

#include <array>
#include <cmath>
#include <limits>

namespace stepgraph {

UnitGuess guessUnit(double heightInFileUnits) {
  struct Candidate {
    const char* name;
    double scaleM;
  };
  static constexpr std::array<Candidate, 5> kCandidates = {
      {{"m", 1.0}, {"cmu", kCmuUnitM}, {"inch", 0.0254}, {"cm", 0.01}, {"mm", 0.001}}};
  constexpr double kTypicalHeightM = 1.7;
  UnitGuess best;
  double bestDistance = std::numeric_limits<double>::max();
  if (!(heightInFileUnits > 0.0)) {
    best.name = "m";
    return best;
  }
  for (const Candidate& c : kCandidates) {
    const double heightM = heightInFileUnits * c.scaleM;
    const double distance = std::abs(std::log(heightM / kTypicalHeightM));
    if (distance < bestDistance) {
      bestDistance = distance;
      best = UnitGuess{c.scaleM, c.name, heightM};
    }
  }
  return best;
}

}  // namespace stepgraph
