#pragma once
// Which markers of a lab's marker set stand for the pelvis and the feet. Labs name their
// markers differently (Plug-in Gait's LHEE is Qualisys' L_FCC, OpenSim's LCAL, BTS' "l heel"),
// so a marker take is read through a *role table*: per role (pelvis, each heel, each toe) the
// markers that give it. Presets cover the common sets and are chosen by the labels a file has;
// a user names the markers of any other set in the config (markers.* keys, MarkerSetNames).
//
// A role is given by alternatives tried in order; an alternative is one or more markers whose
// mean position is the role's point (the pelvis centre from ASIS and PSIS, a toe point between
// the first and fifth metatarsal heads). Names compare as MarkerTake::findPoint compares them:
// without the subject prefix, case and blanks ignored.

#include <stdexcept>
#include <string>
#include <vector>

#include "stepgraph/analytics/MarkerTake.h"

namespace stepgraph {

/// The user's names for the roles (config keys markers.pelvis, markers.left_heel, ...). Empty =
/// from the preset the labels choose. `pelvis` is a comma-separated list whose mean is the
/// pelvis centre ("LASI,RASI,SACR").
struct MarkerSetNames {
  std::string pelvis, leftHeel, leftToe, rightHeel, rightToe;
  /// Marker gaps (invalid samples) up to this long are bridged by linear interpolation; longer
  /// ones are bridged too, so that the take stays continuous, but reported, and the gait steps
  /// whose strides touch them are partial. A marker hidden for 0.1 s moves at most a few
  /// centimetres along a smooth path in walking; over longer gaps a swinging foot's path is
  /// no longer a straight line.
  double maxGapS = 0.1;
  bool any() const {
    return !pelvis.empty() || !leftHeel.empty() || !leftToe.empty() || !rightHeel.empty() ||
           !rightToe.empty();
  }
};

/// One role: alternatives in order, each the markers whose mean is the point.
using MarkerRole = std::vector<std::vector<std::string>>;

struct MarkerPreset {
  std::string name;  ///< "Plug-in Gait", "CMU", "Qualisys", "OpenSim", "BTS"
  MarkerRole pelvis, leftHeel, leftToe, rightHeel, rightToe;
};

/// The shipped presets, in the order they are tried.
const std::vector<MarkerPreset>& markerPresets();

/// The roles resolved in one take: per role the marker indices whose mean is its point.
struct ResolvedMarkerSet {
  std::string preset;  ///< the preset's name, or "config" when the user named every role
  std::vector<int> pelvis, leftHeel, leftToe, rightHeel, rightToe;
  /// "pelvis LASI+RASI+LPSI+RPSI, left heel LHEE, ..." (names without subject prefixes).
  std::string describe(const MarkerTake& take) const;
};

/// Thrown when no preset fits and the user named no (or not every) role: what() says which
/// role is missing and lists the marker labels found, and how to name them in the config.
class MarkerSetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The roles of `take`: those the user named (each must exist), the rest from the first preset
/// whose every remaining role resolves among the take's markers (model outputs are never
/// chosen). Throws MarkerSetError.
ResolvedMarkerSet resolveMarkerSet(const MarkerTake& take, const MarkerSetNames& names = {});

}  // namespace stepgraph
